#pragma once
// What every tool checks of its output paths before it does any work, so that no run destroys an
// input or fails only after the work is done (README, "Guarantees").

#include <string>
#include <vector>

#include "lfmformat/atomic_file.h"
#include "lfmformat/status.h"

namespace lfm::cli {

// A path with what it is on the command line ("--out", "the mesh", "image 3").
struct NamedPath {
  std::string role;
  std::string path;
};

// Checks each output:
// - it names a file: not empty, not ending in '/', not an existing folder and not a device, pipe or
//   socket (renaming over those would replace the node itself) — IoError;
// - its folder exists, is a folder, and takes a new file: found by creating and removing a temp
//   file there, since permission bits tell root nothing and a read-only mount refuses even root —
//   IoError;
// - it is not the same file as any input or as another output, compared by identity (device and
//   inode, links followed) rather than by spelling, so "a/../x", hard links and symlinks are caught
//   too — InvalidArgument.
// Inputs that do not exist are skipped: their loader reports them.
Status checkOutputPaths(const std::vector<NamedPath>& outputs, const std::vector<NamedPath>& inputs);

// Removes the temp files that killed runs left beside the outputs (removeOrphanTemps) and returns one
// line per removal for the tool to print.
std::vector<std::string> removeOrphanTempsOf(const std::vector<NamedPath>& outputs);

// What a tool does with its outputs before any work: checkOutputPaths, then, when they are usable,
// removeOrphanTempsOf. Returns the removal lines to print.
Result<std::vector<std::string>> prepareOutputPaths(const std::vector<NamedPath>& outputs,
                                                    const std::vector<NamedPath>& inputs);

// The test hook behind the hostile-CLI suite's "kill -9 during the write": when the environment
// variable LFM_TEST_KILL_AT_WRITE_STEP holds a step number (atomic_file.h numbers them), the write
// kills its own process with SIGKILL at that step. nullptr when unset or not a number.
const WriteFaultInjection* writeFaultFromEnvironment();

}  // namespace lfm::cli
