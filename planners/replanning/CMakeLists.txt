# The replanner of §5.4: scenarios, the executor's loop and the asynchronous repair of a plan.
footlab_module(planners_replanning DEPENDS footlab_planners_discrete footlab_planners_scene footlab_planners_wpg footlab_planners_view
               footlab_support)
