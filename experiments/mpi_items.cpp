#include "experiments/mpi_items.hpp"

#include <algorithm>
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
support::Replicas MpiSession::replicas(int jobs) const { return support::local_replicas(jobs); }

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

// `text` of rank 0 on every rank (in pieces below MPI's int count).
void broadcast(std::string& text) {
  unsigned long long size = text.size();
  PMPI_Bcast(&size, 1, MPI_UNSIGNED_LONG_LONG, 0, MPI_COMM_WORLD);
  text.resize(size);
  constexpr unsigned long long piece = 1ull << 30;
  for (unsigned long long at = 0; at < size; at += piece)
    PMPI_Bcast(text.data() + at, static_cast<int>(std::min(piece, size - at)), MPI_CHAR, 0, MPI_COMM_WORLD);
}

// Every rank passes through the same broadcasts in the same order; each one starts with what
// rank 0 is doing, which the other ranks compare with what they are doing.
std::string broadcast_from_root(int rank, const std::string& what, const std::string& bytes) {
  std::string text = rank == 0 ? what + '\n' + bytes : std::string();
  broadcast(text);
  const std::size_t end = text.find('\n');
  if (text.compare(0, end, what) != 0) {
    std::cerr << "footlab: error: rank " << rank << " reached '" << what << "' while rank 0 reached '"
              << text.substr(0, end) << "': the ranks do not run the same program\n";
    PMPI_Abort(MPI_COMM_WORLD, 2);
  }
  return text.substr(end + 1);
}

std::string pack_indices(const std::vector<std::size_t>& indices) {
  std::string text;
  for (std::size_t i : indices) text += std::to_string(i) + ' ';
  return text;
}

std::vector<std::size_t> unpack_indices(const std::string& text) {
  std::vector<std::size_t> indices;
  for (std::size_t at = 0, end; (end = text.find(' ', at)) != std::string::npos; at = end + 1)
    indices.push_back(std::stoull(text.substr(at, end - at)));
  return indices;
}

// Results as "index length bytes" one after the other.
void append_result(std::string& packed, std::size_t index, const std::string& bytes) {
  packed += std::to_string(index) + ' ' + std::to_string(bytes.size()) + ' ' + bytes;
}

void accept_packed(const std::string& packed, const support::ItemAccept& accept) {
  for (std::size_t at = 0; at < packed.size();) {
    const std::size_t a = packed.find(' ', at), b = packed.find(' ', a + 1);
    const std::size_t index = std::stoull(packed.substr(at, a - at)), length = std::stoull(packed.substr(a + 1, b - a - 1));
    accept(index, packed.substr(b + 1, length));
    at = b + 1 + length;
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

support::Replicas MpiSession::replicas(int jobs) const {
  if (ranks_ == 1) return support::local_replicas(jobs);
  support::Replicas r;
  r.root = rank_ == 0;
  r.from_root = [rank = rank_](const std::string& bytes) { return broadcast_from_root(rank, "bytes", bytes); };
  r.share = [rank = rank_, ranks = ranks_](const std::string& label, const std::vector<std::size_t>& todo,
                                           const support::ItemCompute& compute, const support::ItemAccept& accept) {
    const std::vector<std::size_t> items = unpack_indices(broadcast_from_root(rank, "items " + label, pack_indices(todo)));
    std::string packed;
    if (rank == 0) {
      serve(items, [&](std::size_t i, const std::string& bytes) {
        accept(i, bytes);
        append_result(packed, i, bytes);
      }, ranks);
    } else {
      compute_given(compute);
    }
    packed = broadcast_from_root(rank, "results " + label, packed);
    if (rank != 0) accept_packed(packed, accept);
  };
  return r;
}

#endif

}  // namespace footlab::experiments
