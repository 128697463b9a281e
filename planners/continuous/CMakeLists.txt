footlab_module(planners_continuous DEPENDS footlab_planners_scene footlab_planners_view footlab_planners_wpg footlab_geometry footlab_support
               PkgConfig::FCL PkgConfig::OMPL PkgConfig::SQLITE3 Threads::Threads)
if(TARGET footlab_planners_continuous)
  target_compile_definitions(footlab_planners_continuous PRIVATE FOOTLAB_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")
endif()
