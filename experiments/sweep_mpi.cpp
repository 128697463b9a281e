#include "experiments/sweep_mpi.hpp"

#include <cstdint>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <string>

#include "support/error.hpp"
#include "support/progress.hpp"

#ifdef FOOTLAB_HAVE_MPI
// Every call goes through MPI's profiling names (PMPI_*): Ipopt's sequential MUMPS, linked into
// the same binary, defines dummy MPI_Init, MPI_Comm_rank and MPI_Finalize, which would shadow
// OpenMPI's and leave MPI uninitialised.
#include <mpi.h>
#endif

namespace footlab::experiments {

bool launched_by_mpi() {
  return std::getenv("OMPI_COMM_WORLD_SIZE") || std::getenv("PMI_SIZE") || std::getenv("PMIX_RANK");
}

#ifndef FOOTLAB_HAVE_MPI

SweepOutcome run_sweep_mpi(const SweepPlan&, const support::Experiment&, const SweepOptions&, bool&) {
  throw InputError("mpirun", "this footlab was built without MPI (install libopenmpi-dev and rebuild)");
}

#else

namespace {

// Messages: a worker sends `ready` once, then one `result` per run ("index\tseconds\tmetrics");
// rank 0 answers each with `work` (the position of a run in the to-do list) or `stop`. A worker
// whose run fails sends `failure` with the error's text, and rank 0 ends the job with it.
enum Tag : int { ready = 1, result, failure, work, stop };

struct Message {
  int source = 0, tag = 0;
  std::string text;
};

Message receive_any() {
  MPI_Status status;
  PMPI_Probe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &status);
  int count = 0;
  PMPI_Get_count(&status, MPI_CHAR, &count);
  Message m{status.MPI_SOURCE, status.MPI_TAG, std::string(static_cast<std::size_t>(count), '\0')};
  PMPI_Recv(m.text.data(), count, MPI_CHAR, status.MPI_SOURCE, status.MPI_TAG, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
  return m;
}

void send(int to, int tag, const std::string& text) {
  PMPI_Send(text.data(), static_cast<int>(text.size()), MPI_CHAR, to, tag, MPI_COMM_WORLD);
}

// Rank 0: hands out the to-do list and records the results as they come. A run travels as its
// index in the plan, which is the same on every rank (a function of the config alone).
SweepOutcome serve(const SweepPlan& plan, const SweepOptions& options, int ranks) {
  std::unique_ptr<SweepLog> log;
  try {
    log = std::make_unique<SweepLog>(plan, options);
  } catch (const InputError&) {
    for (int r = 1; r < ranks; ++r) send(r, stop, "");
    throw;
  }
  const auto& todo = log->todo();
  support::Progress progress("sweep " + plan.experiment + " on " + std::to_string(ranks - 1) + " ranks", todo.size(),
                             options.progress);
  std::size_t next = 0;
  int working = ranks - 1;
  while (working > 0) {
    const Message m = receive_any();
    if (m.tag == failure) {
      std::cerr << "footlab: error: rank " << m.source << ": " << m.text << "\n";
      PMPI_Abort(MPI_COMM_WORLD, 2);
    }
    if (m.tag == result) {
      const auto tab1 = m.text.find('\t'), tab2 = m.text.find('\t', tab1 + 1);
      const std::size_t index = std::stoull(m.text.substr(0, tab1));
      const double seconds = std::stod(m.text.substr(tab1 + 1, tab2 - tab1 - 1));
      log->record(plan.runs.at(index), support::Json::parse(m.text.substr(tab2 + 1)), seconds);
      progress.advance();
    }
    if (next < todo.size()) {
      send(m.source, work, std::to_string(todo[next++]->index));
    } else {
      send(m.source, stop, "");
      --working;
    }
  }
  progress.finish();
  return log->finish();
}

// Ranks 1..N-1: compute the runs they are given, one at a time.
void compute(const SweepPlan& plan, const support::Experiment& experiment) {
  send(0, ready, "");
  for (;;) {
    const Message m = receive_any();
    if (m.tag == stop) return;
    const std::size_t index = std::stoull(m.text);
    try {
      double seconds = 0;
      const support::Json metrics = run_one(experiment, plan.runs.at(index), seconds);
      send(0, result, std::to_string(index) + "\t" + std::to_string(seconds) + "\t" + metrics.dump());
    } catch (const std::exception& e) {
      send(0, failure, e.what());
      return;
    }
  }
}

}  // namespace

SweepOutcome run_sweep_mpi(const SweepPlan& plan, const support::Experiment& experiment, const SweepOptions& options,
                           bool& is_root) {
  int initialised = 0;
  PMPI_Initialized(&initialised);
  if (!initialised) PMPI_Init(nullptr, nullptr);
  int rank = 0, ranks = 1;
  PMPI_Comm_rank(MPI_COMM_WORLD, &rank);
  PMPI_Comm_size(MPI_COMM_WORLD, &ranks);
  is_root = rank == 0;
  SweepOutcome outcome;
  if (ranks == 1) {
    outcome = run_sweep(plan, experiment, options);
  } else if (rank == 0) {
    try {
      outcome = serve(plan, options, ranks);
    } catch (const InputError&) {
      PMPI_Finalize();
      throw;
    }
  } else {
    compute(plan, experiment);
  }
  PMPI_Finalize();
  return outcome;
}

#endif

}  // namespace footlab::experiments
