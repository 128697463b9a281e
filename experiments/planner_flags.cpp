#include "experiments/planner_flags.hpp"

#include "support/error.hpp"

namespace footlab::experiments {

planners::robot::Side parse_side(const std::string& text, const std::string& where) {
  if (text == "left") return planners::robot::Side::left;
  if (text == "right") return planners::robot::Side::right;
  throw InputError(where, "expected left or right, got '" + text + "'");
}

std::size_t check_transition(const planners::discrete::SweptVolumes& v, long long index) {
  if (index < 0 || static_cast<std::size_t>(index) >= v.size())
    throw InputError("--transition", std::to_string(index) + " is not a transition index (0.." + std::to_string(v.size() - 1) + ")");
  return static_cast<std::size_t>(index);
}

}  // namespace footlab::experiments
