#pragma once
// Independent items over the ranks of an MPI job: rank 0 hands out one item at a time to
// whichever rank asks and accepts each result as it arrives; ranks 1..N-1 compute. With one rank,
// rank 0 computes them itself. Used by `footlab sweep` and the offline builds (`footlab swept
// build`) when started under mpirun; replicas() serves the programs whose ranks all go on with
// the results (`footlab reproduce`, `footlab feasibility build`). Built without MPI, starting an
// MpiSession is refused with one line.
#include <memory>

#include "support/parallel.hpp"

namespace footlab::experiments {

// Whether an MPI launcher started this process (OMPI_COMM_WORLD_SIZE, PMI_SIZE or PMIX_RANK).
bool launched_by_mpi();

// MPI initialised for the lifetime of the object (finalised by the destructor).
class MpiSession {
 public:
  MpiSession();  // InputError naming "mpirun" if this footlab was built without MPI
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;
  int rank() const { return rank_; }
  int ranks() const { return ranks_; }
  bool root() const { return rank_ == 0; }
  // The support::ItemDistributor of this job. A worker whose compute throws sends the error's
  // text to rank 0, which prints it and ends the job with exit code 2. Rank 0 must call it even
  // with nothing to do (an empty todo), so that the workers are released.
  support::ItemDistributor distributor() const;
  // The ranks as copies of one program (support::Replicas): rank 0 is the root; shared items are
  // handed out as by distributor() and every result is then broadcast to every rank. A rank that
  // reaches another set of items than rank 0 (another label) ends the job with exit code 2.
  // With one rank: this process on `jobs` threads.
  support::Replicas replicas(int jobs) const;

 private:
  int rank_ = 0, ranks_ = 1;
};

}  // namespace footlab::experiments
