#pragma once
// Crash-safe file replacement. A .lfm file is written in one go and may be large; a power cut, a kill
// or a full disk halfway through must never leave a reader with a torn file, so every writer goes
// through the temp-file + fsync + rename + fsync-folder dance here instead of writing in place.

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>

#include "lfmformat/status.h"

namespace lfm {

// Test hook: makes one numbered step of writeFileAtomically fail, to prove crash safety.
// A test can only trust the guarantee if it has seen every step fail, so steps are numbered and counted.
struct WriteFaultInjection {
  int fail_at_step = -1;  // 0-based step that fails; -1 = none
  bool crash = false;     // true: the process _exit(86)s at that step with no cleanup (a simulated power
                          // cut / kill); false: the step reports an I/O error (a write step first writes
                          // half of its bytes, to leave a torn temp file)
};

// Number of steps writeFileAtomically performs for a payload of byte_count bytes (so tests can sweep every
// step). Steps, in order: create temp file; each write piece (1 MiB at most); fsync file; close; rename;
// open folder; fsync folder.
int atomicWriteStepCount(size_t byte_count);

// Writes bytes to path so that, whatever happens, path afterwards holds either its old contents (or does
// not exist if it did not) or exactly the new bytes, never a mix.
// - The temp file ("<file>.tmp.XXXXXX") lives in the target's folder because rename() is only atomic
//   within one file system.
// - The file is fsynced before the rename, else a crash could make the rename durable before the data
//   and leave an empty or torn target; the folder is fsynced after, else the rename itself may be lost.
// - An existing target keeps its permission bits (a rewrite should not change who may read it); a new
//   one gets 0644. Owner and group are not kept (that would need privileges).
// - A failure reported before the rename leaves the old file; one reported after it (opening or syncing
//   the folder) leaves the new bytes, maybe not yet durable. Either way the temp file is removed and the
//   message names the path, the step and strerror(errno). Only a crash leaves a stale temp file behind.
// - A file system that cannot fsync folders at all (EINVAL) is not an error: nothing more can be done.
// - Concurrent writers to one path cannot mix: each has its own temp file and the last rename wins.
Status writeFileAtomically(const std::string& path, std::span<const uint8_t> bytes,
                           const WriteFaultInjection* fault = nullptr);

}  // namespace lfm
