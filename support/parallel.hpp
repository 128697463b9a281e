#pragma once
// A parallel loop whose result does not depend on the number of threads: each index is one
// task, tasks write only their own slot, and the first exception (lowest index) is rethrown.
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace footlab::support {

// Runs body(i) for i in [0, count) on `jobs` threads (jobs <= 1: on the calling thread).
void parallel_for(std::size_t count, int jobs, const std::function<void(std::size_t)>& body);

// The default thread count: the hardware's, at least 1.
int hardware_jobs();

// Independent items whose results travel as bytes, for work that may leave this process (the
// ranks of an MPI job, experiments/mpi_items.hpp): a distributor has compute(i) run for every i
// of `todo` somewhere and calls accept(i, bytes) here, on one thread at a time. It returns
// whether this process holds the results (false on the ranks that only computed).
using ItemCompute = std::function<std::string(std::size_t)>;
using ItemAccept = std::function<void(std::size_t, const std::string&)>;
using ItemDistributor =
    std::function<bool(const std::vector<std::size_t>& todo, const ItemCompute& compute, const ItemAccept& accept)>;

// The distributor of this process: compute on `jobs` threads (parallel_for), accept under a lock.
ItemDistributor thread_distributor(int jobs);

// The copies of one program that run side by side and go on with the same data: the ranks of
// `footlab reproduce` or `footlab feasibility build` under mpirun (experiments/mpi_items.hpp),
// or this process alone. Each copy runs everything; the expensive independent items are shared.
struct Replicas {
  // Computes compute(i) for every i of the root's `todo` somewhere, then calls accept(i, bytes)
  // for each of them on every copy, one call at a time (the `todo` of the other copies is
  // ignored). `label` names the set: every copy must reach the same labels in the same order.
  std::function<void(const std::string& label, const std::vector<std::size_t>& todo, const ItemCompute& compute,
                     const ItemAccept& accept)>
      share;
  // The root's `bytes`, returned on every copy.
  std::function<std::string(const std::string& bytes)> from_root;
  bool root = true;  // the copy that writes the outputs
};

// This process alone: shared items computed on `jobs` threads.
Replicas local_replicas(int jobs);

}  // namespace footlab::support
