# One Google Benchmark binary per module folder; `make bench` runs them all.
footlab_benchmark(bounds DEPENDS footlab_bounds)
