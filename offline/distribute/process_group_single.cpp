// The build without MPI: one process. A launcher's environment is refused, not ignored.

#include "offline/distribute/launcher_environment.h"
#include "offline/distribute/process_group.h"

namespace lfm {

bool processGroupHasMpi() { return false; }

Result<ProcessGroup*> ProcessGroup::world() {
  static ProcessGroup group;
  if (launchedByMpi())
    return Status(StatusCode::Unsupported,
                  "started by an MPI launcher, but this lfmconvert was built without MPI (LFM_MPI off or "
                  "libopenmpi-dev missing at configure time): every rank would convert and write the same files. "
                  "Run it without mpirun, or rebuild with MPI");
  return &group;
}

Result<std::vector<std::vector<uint8_t>>> ProcessGroup::gatherToRoot(const std::vector<uint8_t>& mine) {
  return std::vector<std::vector<uint8_t>>{mine};
}

void ProcessGroup::abortJob(int) {}

}  // namespace lfm
