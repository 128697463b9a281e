# The rigid-body simulation of planned walks (DART 6.12): only dart_world.cpp includes DART.
footlab_module(planners_simulation DEPENDS footlab_planners_discrete footlab_planners_continuous footlab_planners_scene
               footlab_planners_wpg footlab_planners_robot
               footlab_support Eigen3::Eigen)
target_link_libraries(footlab_planners_simulation PRIVATE dart)
