footlab_module(planners_discrete DEPENDS footlab_support)
# Swept volumes (§5.1.2): the approximation of planners/approx over the walks of planners/wpg,
# the FCL baselines, and CGAL's implicit surface mesher (swept_mesh.cpp only).
if(TARGET footlab_planners_discrete)
  target_link_libraries(footlab_planners_discrete PUBLIC footlab_planners_approx footlab_planners_wpg
                        footlab_planners_robot PkgConfig::FCL CGAL::CGAL)
endif()
# The planners (§5.2-5.4): scenes, Boost.Geometry's R-tree of obstacle points, nanoflann kd-trees.
if(TARGET footlab_planners_discrete)
  target_link_libraries(footlab_planners_discrete PUBLIC footlab_planners_scene footlab_planners_view)
  target_include_directories(footlab_planners_discrete SYSTEM PRIVATE ${NANOFLANN_INCLUDE})
  # Boost.Geometry includes Boost headers that announce their own deprecation.
  set_source_files_properties(lower_legs.cpp PROPERTIES COMPILE_DEFINITIONS BOOST_ALLOW_DEPRECATED_HEADERS)
endif()
