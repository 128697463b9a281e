#include "planners/feasibility/parameter_space.hpp"

namespace footlab::planners::feasibility {

approx::Box parameter_box() { return {{kXMin, kYMin, kXMin, kYMin}, {kXMax, kYMax, kXMax, kYMax}}; }

}  // namespace footlab::planners::feasibility
