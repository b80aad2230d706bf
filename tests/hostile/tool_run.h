#pragma once
// Runs one of the project's tools as a separate process in a given folder, with a time limit, and
// snapshots a folder's files, for the hostile-CLI suite: what a run did is judged from outside,
// as a user would see it (exit status, messages, which files changed).

#include <sys/types.h>

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace lfm::hostile {

// Exit codes of the child when it could not become the tool (none of the tools uses them).
inline constexpr int kExitCannotDropPrivileges = 122;
inline constexpr int kExitCannotExec = 123;

struct ToolRun {
  bool exited = false;     // else killed by a signal, or by the time limit
  int exit_code = -1;      // when exited
  int signal = 0;          // when killed by a signal
  bool timed_out = false;  // killed after the time limit: a hang
  std::string err;         // stderr
};

struct RunSettings {
  std::filesystem::path folder;           // the working folder
  std::vector<std::string> environment;   // extra NAME=VALUE
  bool as_nobody = false;                 // drop to uid/gid 65534 (root ignores permission bits)
  double seconds = 300;                   // then SIGKILL, and the run counts as a hang
};

ToolRun runTool(const std::string& tool, const std::vector<std::string>& args, const RunSettings& settings);

// Every file under folder (recursively, links not followed), relative path → contents digest.
using Snapshot = std::map<std::string, std::string>;
Snapshot snapshotFolder(const std::filesystem::path& folder);

// The names under folder that look like our temp files ("*.tmp.*").
std::vector<std::string> tempFilesUnder(const std::filesystem::path& folder);

}  // namespace lfm::hostile
