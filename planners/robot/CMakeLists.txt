footlab_module(planners_robot DEPENDS footlab_support Eigen3::Eigen PkgConfig::FCL)
# The robot data file sits beside the sources; default_robot_path() finds it there.
target_compile_definitions(footlab_planners_robot PRIVATE
  FOOTLAB_ROBOT_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
