#pragma once
// The processes one conversion runs on: this process alone, or the ranks of an MPI job
// (`mpirun -np N lfmconvert ...`, docs/lfmconvert.md "Distributed conversion"). Every rank runs
// the same command line; the fitting is split between them and gathered on rank 0, which alone
// compresses and writes. Without MPI in the build (LFM_MPI off) the group is always one process.

#include <cstdint>
#include <vector>

#include "lfmformat/status.h"

namespace lfm {

class ProcessGroup {
 public:
  // The job this process belongs to, initialised on first use and finalised at exit. One process
  // unless an MPI launcher started it (its environment says so); then MPI is initialised. A
  // launcher with a build that has no MPI is Unsupported: every rank would write the
  // same files at once.
  static Result<ProcessGroup*> world();

  int rank() const { return rank_; }
  int size() const { return size_; }
  bool root() const { return rank_ == 0; }
  // Ranks on this machine (sharing its cores), this one included.
  int localSize() const { return local_size_; }

  // Rank 0 receives every rank's bytes in rank order (its own first); the others get an empty
  // list. Collective: every rank must call it, in the same order as every other collective.
  Result<std::vector<std::vector<uint8_t>>> gatherToRoot(const std::vector<uint8_t>& mine);

  // Ends the whole job with this exit code (an error on one rank would otherwise leave the others
  // waiting in a collective). Returns only when the group is one process.
  void abortJob(int exit_code);

 private:
  ProcessGroup() = default;
  int rank_ = 0, size_ = 1, local_size_ = 1;
};

// Whether this build can run on MPI (the LFM_MPI CMake option found it).
bool processGroupHasMpi();

}  // namespace lfm
