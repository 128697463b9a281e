#pragma once
// Sweeps across the ranks of an MPI job (`mpirun -np N footlab sweep CONFIG --out DIR`): rank 0
// plans, skips the finished runs, hands out one run at a time to whichever rank asks, and appends
// each result to runs.jsonl as a one-process sweep does (so --resume, shards and merge work
// unchanged, and summary.csv is byte-identical); ranks 1..N-1 compute. With one rank it is
// run_sweep. Built without MPI, a launch by mpirun is refused with one line.
#include "experiments/mpi_items.hpp"
#include "experiments/sweep.hpp"

namespace footlab::experiments {

// Runs the sweep over MPI_COMM_WORLD; `is_root` tells the caller whether to print the outcome.
SweepOutcome run_sweep_mpi(const SweepPlan& plan, const support::Experiment& experiment, const SweepOptions& options,
                           bool& is_root);

}  // namespace footlab::experiments
