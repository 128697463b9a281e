footlab_module(planners_wpg DEPENDS footlab_planners_robot footlab_support Eigen3::Eigen PkgConfig::FCL)
# The batch evaluation of the time functions (HalfStep::at_each and what it calls, Sequence::at
# over many times) vectorises its loops over samples only if the compiler may evaluate both
# sides of a select; neither flag changes a floating-point result, and no contraction into FMA
# (as planners/robot/kinematics.cpp).
set_source_files_properties(profile.cpp lipm.cpp half_step.cpp sequence.cpp PROPERTIES COMPILE_OPTIONS
                            "-fno-trapping-math;-fno-math-errno;-ffp-contract=off")
