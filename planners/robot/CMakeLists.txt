footlab_module(planners_robot DEPENDS footlab_support Eigen3::Eigen PkgConfig::FCL)
# The robot data file sits beside the sources; default_robot_path() finds it there.
target_compile_definitions(footlab_planners_robot PRIVATE
  FOOTLAB_ROBOT_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
# The IK's atan2 stage over many poses vectorises only if the compiler may evaluate both sides
# of a select and skip errno for sqrt; neither flag changes a floating-point result. No
# contraction into FMA, so that the AVX2 clone of that stage computes the same bits as the
# baseline one (target_clones in kinematics.cpp).
set_source_files_properties(kinematics.cpp PROPERTIES COMPILE_OPTIONS "-fno-trapping-math;-fno-math-errno;-ffp-contract=off")
