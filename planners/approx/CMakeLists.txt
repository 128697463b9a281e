# Adaptive sign approximation (Ch. 3, §3.3) and its compiled evaluator.
footlab_module(planners_approx DEPENDS footlab_support Eigen3::Eigen PkgConfig::MUPARSER)
