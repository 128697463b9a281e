# One Google Benchmark binary per module folder; `make bench` runs them all.
footlab_benchmark(bounds DEPENDS footlab_bounds)
footlab_benchmark(planners/approx DEPENDS footlab_planners_approx)
footlab_benchmark(automata DEPENDS footlab_automata)
footlab_benchmark(geometry DEPENDS footlab_geometry)
footlab_benchmark(reductions DEPENDS footlab_reductions)
footlab_benchmark(planners/wpg DEPENDS footlab_planners_wpg)
footlab_benchmark(planners/preview DEPENDS footlab_planners_preview)
footlab_benchmark(planners/feasibility DEPENDS footlab_planners_feasibility)
footlab_benchmark(planners/discrete DEPENDS footlab_planners_discrete)
footlab_benchmark(planners/continuous DEPENDS footlab_planners_continuous footlab_planners_discrete)
footlab_benchmark(planners/replanning DEPENDS footlab_planners_replanning)
footlab_benchmark(planners/simulation DEPENDS footlab_planners_simulation)
# The sampling and f_sigma of commit 068dd43, the baseline bench_planners_wpg measures the
# current code against (also compared bit for bit by tests/planners/wpg).
if(TARGET bench_planners_wpg)
  target_sources(bench_planners_wpg PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/planners/wpg/baseline/wpg_baseline.cpp)
endif()
