# One Google Benchmark binary per module folder; `make bench` runs them all.
footlab_benchmark(bounds DEPENDS footlab_bounds)
footlab_benchmark(planners/approx DEPENDS footlab_planners_approx)
footlab_benchmark(automata DEPENDS footlab_automata)
footlab_benchmark(geometry DEPENDS footlab_geometry)
footlab_benchmark(reductions DEPENDS footlab_reductions)
footlab_benchmark(planners/wpg DEPENDS footlab_planners_wpg)
footlab_benchmark(planners/discrete DEPENDS footlab_planners_discrete)
footlab_benchmark(planners/continuous DEPENDS footlab_planners_continuous)
