#pragma once
// Crash-safe file replacement. A .lfm file is written in one go and may be large; a power cut, a kill
// or a full disk halfway through must never leave a reader with a torn file, so every writer goes
// through the temp-file + fsync + rename + fsync-folder dance here instead of writing in place.
// A run with several outputs (a .lfm and its report) writes them as one OutputBatch, so that a
// failure on any of them leaves every existing output as it was.

#include <sys/types.h>

#include <cstddef>
#include <cstdint>
#include <functional>
#include <span>
#include <string>
#include <vector>

#include "lfmformat/status.h"

namespace lfm {

// Test hook: makes one numbered step of a write fail, to prove crash safety.
// A test can only trust the guarantee if it has seen every step fail, so steps are numbered and counted.
struct WriteFaultInjection {
  int fail_at_step = -1;  // 0-based step that fails; -1 = none
  bool crash = false;     // true: the process _exit(86)s at that step with no cleanup (a simulated power
                          // cut); false: the step reports an I/O error (a write step first writes half of
                          // its bytes, to leave a torn temp file)
  bool kill = false;      // with crash: raise(SIGKILL) instead of _exit, a real `kill -9`
};

// Number of steps writeFileAtomically performs for a payload of byte_count bytes (so tests can sweep every
// step). Steps, in order: create temp file; each write piece (1 MiB at most); fsync file; close; rename;
// open folder; fsync folder. An OutputBatch numbers the steps of all its files in one sequence: every
// file's create … close in the order added, then every file's rename, open folder and fsync folder.
int atomicWriteStepCount(size_t byte_count);

// The outputs of one run, committed together.
// - add() writes a file's bytes to its temp file and fsyncs it; nothing is renamed yet. The temp lives
//   in the target's folder (rename() is only atomic within one file system) and is named
//   "<file>.tmp.<pid>.XXXXXX", so that removeOrphanTemps can tell whose it is.
// - commit() renames every temp over its target, in the order added, then fsyncs their folders (the
//   file is fsynced before the rename, else a crash could make the rename durable before the data; the
//   folder after, else the rename itself may be lost).
// - A failure in add() or before the first rename leaves every target as it was; the destructor removes
//   the temps of a batch that was not committed. Between renames a failure (only a failing disk or a
//   folder swapped in meanwhile can cause one) leaves the earlier targets replaced; the message says
//   which. A failure syncing a folder leaves the new bytes, maybe not yet durable.
// - An existing target keeps its permission bits (a rewrite should not change who may read it); a new
//   one gets 0644. Owner and group are not kept (that would need privileges).
// - Messages name the path, the step and strerror(errno). Only a crash leaves a temp file behind.
// - A file system that cannot fsync folders at all (EINVAL) is not an error: nothing more can be done.
// - Concurrent writers to one path cannot mix: each has its own temp file and the last rename wins.
class OutputBatch {
 public:
  explicit OutputBatch(const WriteFaultInjection* fault = nullptr) : fault_(fault) {}
  ~OutputBatch();
  OutputBatch(const OutputBatch&) = delete;
  OutputBatch& operator=(const OutputBatch&) = delete;

  Status add(const std::string& path, std::span<const uint8_t> bytes);
  Status commit();

 private:
  struct Staged {
    std::string path;
    std::string temp_path;
    bool renamed = false;
  };
  // Runs one numbered step that is a single system call; an injected fault stands in for it failing.
  Status step(const std::string& path, const std::string& what, const std::function<bool()>& call);
  Status writePieces(const Staged& file, int fd, std::span<const uint8_t> bytes);

  const WriteFaultInjection* fault_;
  int step_ = 0;
  std::vector<Staged> staged_;
  bool committed_ = false;
};

// Writes bytes to path so that, whatever happens, path afterwards holds either its old contents (or does
// not exist if it did not) or exactly the new bytes, never a mix: an OutputBatch of one file.
Status writeFileAtomically(const std::string& path, std::span<const uint8_t> bytes,
                           const WriteFaultInjection* fault = nullptr);

// Removes the temp files that writers of `path` left behind when they were killed: "<file>.tmp.<pid>.*"
// in path's folder whose process no longer exists. Temps of a live process (a concurrent run) and temps
// of unknown owners are left alone. Returns the removed paths, for the caller to report.
std::vector<std::string> removeOrphanTemps(const std::string& path);

// The temp name prefix of writes to `path` by process `pid` ("out.lfm.tmp.1234."), for tests.
std::string tempPrefixFor(const std::string& path, pid_t pid);

}  // namespace lfm
