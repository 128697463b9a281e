#pragma once
// The Python side of planners/wpg shared by python/wpg.cpp and python/planners.cpp.
#include <vector>

#include "planners/wpg/sampling.hpp"
#include "python/convert.hpp"

namespace footlab::python {

// TRAJ.json's fields (`doc`) and TRAJ.csv's columns (t, com_x, ..., q11) as NumPy arrays, in one
// dict: the columns come from the rows the CSV writer writes (planners/wpg/trajectory_io.hpp),
// in the frame whose pose is `frame`.
py::dict trajectory_dict(const planners::robot::Robot& robot, const std::vector<planners::wpg::Sample>& samples,
                         const support::Json& doc, const planners::wpg::Placement& frame = {});

// The robot file of `robot` (a path; None: the default robot of the CLI's --robot).
planners::robot::Robot load_robot(py::handle robot);

}  // namespace footlab::python
