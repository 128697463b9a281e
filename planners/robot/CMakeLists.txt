footlab_module(planners_robot DEPENDS footlab_support Eigen3::Eigen PkgConfig::FCL)
# The robot data file sits beside the sources; default_robot_path() finds it there.
target_compile_definitions(footlab_planners_robot PRIVATE
  FOOTLAB_ROBOT_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
# The IK's atan2 stage over many poses vectorises only if the compiler may evaluate both sides
# of a select and skip errno for sqrt; neither flag changes a floating-point result.
set_source_files_properties(kinematics.cpp PROPERTIES COMPILE_OPTIONS "-fno-trapping-math;-fno-math-errno")
