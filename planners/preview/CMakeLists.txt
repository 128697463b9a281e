# Preview-control walking pattern generator (Kajita et al. 2003): the baseline of Ch. 3's steps.
footlab_module(planners_preview DEPENDS footlab_planners_wpg footlab_planners_robot footlab_support Eigen3::Eigen)
