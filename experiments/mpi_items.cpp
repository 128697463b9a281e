#include "experiments/mpi_items.hpp"

#include <cstdlib>
#include <iostream>
#include <string>

#include "support/error.hpp"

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

MpiSession::MpiSession() {
  throw InputError("mpirun", "this footlab was built without MPI (install libopenmpi-dev and rebuild)");
}
MpiSession::~MpiSession() = default;
support::ItemDistributor MpiSession::distributor() const { return {}; }

#else

namespace {

// Messages: a worker sends `ready` once, then one `result` per item ("index\tbytes"); rank 0
// answers each with `work` (an item's index) or `stop`. A worker whose item fails sends
// `failure` with the error's text.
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

// Rank 0: hands out `todo` and accepts the results as they come.
void serve(const std::vector<std::size_t>& todo, const support::ItemAccept& accept, int ranks) {
  std::size_t next = 0;
  int working = ranks - 1;
  while (working > 0) {
    const Message m = receive_any();
    if (m.tag == failure) {
      std::cerr << "footlab: error: rank " << m.source << ": " << m.text << "\n";
      PMPI_Abort(MPI_COMM_WORLD, 2);
    }
    if (m.tag == result) {
      const auto tab = m.text.find('\t');
      accept(std::stoull(m.text.substr(0, tab)), m.text.substr(tab + 1));
    }
    if (next < todo.size()) {
      send(m.source, work, std::to_string(todo[next++]));
    } else {
      send(m.source, stop, "");
      --working;
    }
  }
}

// Ranks 1..N-1: compute the items they are given, one at a time.
void compute_given(const support::ItemCompute& compute) {
  send(0, ready, "");
  for (;;) {
    const Message m = receive_any();
    if (m.tag == stop) return;
    try {
      send(0, result, m.text + "\t" + compute(std::stoull(m.text)));
    } catch (const std::exception& e) {
      send(0, failure, e.what());
      return;
    }
  }
}

}  // namespace

MpiSession::MpiSession() {
  int initialised = 0;
  PMPI_Initialized(&initialised);
  if (!initialised) PMPI_Init(nullptr, nullptr);
  PMPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  PMPI_Comm_size(MPI_COMM_WORLD, &ranks_);
}

MpiSession::~MpiSession() { PMPI_Finalize(); }

support::ItemDistributor MpiSession::distributor() const {
  return [rank = rank_, ranks = ranks_](const std::vector<std::size_t>& todo, const support::ItemCompute& compute,
                                        const support::ItemAccept& accept) {
    if (ranks == 1) {
      for (std::size_t i : todo) accept(i, compute(i));
      return true;
    }
    if (rank == 0) {
      serve(todo, accept, ranks);
      return true;
    }
    compute_given(compute);
    return false;
  };
}

#endif

}  // namespace footlab::experiments
