footlab_module(planners_wpg DEPENDS footlab_planners_robot footlab_support Eigen3::Eigen PkgConfig::FCL)
