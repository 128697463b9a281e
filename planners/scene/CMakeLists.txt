footlab_module(planners_scene DEPENDS footlab_planners_wpg footlab_planners_robot footlab_geometry footlab_support
               Eigen3::Eigen PkgConfig::FCL)
