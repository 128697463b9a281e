# Step feasibility regions of Ch. 3 (§3.4-3.5): isolated steps, their f_sigma, its sign
# approximated over the 4-parameter space, the linear region, the gamepad experiment.
footlab_module(planners_feasibility DEPENDS footlab_planners_preview footlab_planners_approx footlab_planners_wpg footlab_support)
