footlab_module(planners_discrete DEPENDS footlab_support)
# Swept volumes (§5.1.2): the approximation of planners/approx over the walks of planners/wpg,
# the FCL baselines, and CGAL's implicit surface mesher (swept_mesh.cpp only).
if(TARGET footlab_planners_discrete)
  target_link_libraries(footlab_planners_discrete PUBLIC footlab_planners_approx footlab_planners_wpg
                        footlab_planners_robot PkgConfig::FCL CGAL::CGAL)
endif()
