# Every footstep planner of footlab on the same scenes (discrete and continuous side by side),
# with OMPL's benchmark log written for the planners that do not run through OMPL.
footlab_module(planners_compare DEPENDS footlab_planners_discrete footlab_planners_continuous footlab_support)
