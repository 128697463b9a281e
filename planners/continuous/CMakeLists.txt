footlab_module(planners_continuous DEPENDS footlab_planners_wpg footlab_geometry footlab_support
               PkgConfig::FCL PkgConfig::OMPL Threads::Threads)
