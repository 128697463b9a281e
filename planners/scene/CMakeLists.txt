footlab_module(planners_scene DEPENDS footlab_planners_wpg footlab_planners_robot footlab_geometry footlab_support
               Eigen3::Eigen PkgConfig::FCL)
# The reconstructed setups of Ch. 5 that claims and benchmarks read (example_path()).
target_compile_definitions(footlab_planners_scene PRIVATE FOOTLAB_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")
