#!/usr/bin/env python3
"""footlab.approx's evaluate on an (N, d) array against the C++ query loop, per point.

Usage: PYTHONPATH=build/python python3 bench/python/approx_eval.py APPROX.bin [N]

The baseline is the plain C++ loop over the same points (Approximation._loop_cpu_seconds: a
std::vector copy of the array, then one evaluate() per row, in thread CPU time); the binding's
call is timed in thread CPU time too (time.thread_time), NumPy array in, NumPy array out. Both
run in this process, 5 interleaved rounds, the best round of each kept (a shared machine's slow
spell then decides neither). docs/benchmarks.md records the numbers."""
import sys
import time

import numpy as np
import footlab


def main():
    path = sys.argv[1]
    n = int(sys.argv[2]) if len(sys.argv) > 2 else 1_000_000
    a = footlab.approx.load(path)
    rng = np.random.default_rng(1)
    points = rng.uniform(-1, 1, size=(n, a.dimension))
    a.evaluate(points[:1000])  # warm the caches of the tree
    binding, loop = [], []
    for _ in range(5):
        t0 = time.thread_time()
        values = a.evaluate(points)
        binding.append(time.thread_time() - t0)
        loop.append(a._loop_cpu_seconds(points))
    assert values.shape == (n,)
    b, c = min(binding) / n * 1e9, min(loop) / n * 1e9
    print(f"N = {n}, d = {a.dimension}, {a.leaves} leaves: binding {b:.1f} ns/point, C++ loop {c:.1f} ns/point, "
          f"ratio {b / c:.2f}")


if __name__ == "__main__":
    main()
