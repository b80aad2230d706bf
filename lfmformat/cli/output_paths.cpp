#include "lfmformat/cli/output_paths.h"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <optional>

namespace lfm::cli {
namespace {

// Who a path is: the file itself when it exists, else its folder plus the name it would get.
struct Identity {
  dev_t device = 0;
  ino_t inode = 0;
  std::string new_name;  // empty: an existing file
  bool operator==(const Identity&) const = default;
};

std::string folderOf(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  if (slash == std::string::npos) return ".";
  return slash == 0 ? "/" : path.substr(0, slash);
}

std::string nameOf(const std::string& path) { return path.substr(path.find_last_of('/') + 1); }

std::optional<Identity> existingIdentity(const std::string& path) {
  struct stat info {};
  if (::stat(path.c_str(), &info) != 0) return std::nullopt;
  return Identity{.device = info.st_dev, .inode = info.st_ino, .new_name = {}};
}

std::string quoted(const NamedPath& named) { return named.role + " '" + named.path + "'"; }

// The folder takes a new file: a temp file like the writer's own is created there and removed.
Status checkFolderTakesFiles(const NamedPath& output, const std::string& folder) {
  struct stat info {};
  if (::stat(folder.c_str(), &info) != 0)
    return ioError(quoted(output) + ": its folder '" + folder + "' does not exist");
  if (!S_ISDIR(info.st_mode)) return ioError(quoted(output) + ": '" + folder + "' is not a folder");
  std::string probe = tempPrefixFor(output.path, ::getpid()) + "XXXXXX";
  const int fd = ::mkstemp(probe.data());
  if (fd < 0) {
    return ioError(quoted(output) + ": cannot create a file in folder '" + folder + "': " + std::strerror(errno));
  }
  ::close(fd);
  ::unlink(probe.c_str());
  return Status::ok();
}

Result<Identity> checkOneOutput(const NamedPath& output) {
  if (output.path.empty() || output.path.back() == '/')
    return ioError(quoted(output) + ": the path does not name a file");
  struct stat info {};
  std::optional<Identity> identity;
  if (::stat(output.path.c_str(), &info) == 0) {
    if (S_ISDIR(info.st_mode)) return ioError(quoted(output) + " is a folder, not a file");
    if (!S_ISREG(info.st_mode)) return ioError(quoted(output) + " is a device, pipe or socket, not a regular file");
    identity = Identity{.device = info.st_dev, .inode = info.st_ino, .new_name = {}};
  }
  const std::string folder = folderOf(output.path);
  LFM_RETURN_IF_ERROR(checkFolderTakesFiles(output, folder));
  if (identity) return *identity;
  std::optional<Identity> folder_identity = existingIdentity(folder);
  if (!folder_identity) return ioError(quoted(output) + ": its folder '" + folder + "' cannot be read");
  folder_identity->new_name = nameOf(output.path);
  return *folder_identity;
}

}  // namespace

Status checkOutputPaths(const std::vector<NamedPath>& outputs, const std::vector<NamedPath>& inputs) {
  std::vector<Identity> output_identities;
  for (size_t i = 0; i < outputs.size(); ++i) {
    LFM_ASSIGN_OR_RETURN(const Identity identity, checkOneOutput(outputs[i]));
    for (size_t j = 0; j < i; ++j) {
      if (output_identities[j] == identity)
        return invalidArgument(quoted(outputs[i]) + " is the same file as " + quoted(outputs[j]));
    }
    output_identities.push_back(identity);
  }
  for (const NamedPath& input : inputs) {
    const std::optional<Identity> identity = existingIdentity(input.path);
    if (!identity) continue;
    for (size_t i = 0; i < outputs.size(); ++i) {
      if (output_identities[i] == *identity)
        return invalidArgument(quoted(outputs[i]) + " is the same file as " + quoted(input) +
                               ": writing it would destroy that input");
    }
  }
  return Status::ok();
}

std::vector<std::string> removeOrphanTempsOf(const std::vector<NamedPath>& outputs) {
  std::vector<std::string> lines;
  for (const NamedPath& output : outputs) {
    if (output.path.empty()) continue;
    for (const std::string& temp : removeOrphanTemps(output.path))
      lines.push_back("removed '" + temp + "', left by an earlier run that was killed while writing " + quoted(output));
  }
  return lines;
}

Result<std::vector<std::string>> prepareOutputPaths(const std::vector<NamedPath>& outputs,
                                                    const std::vector<NamedPath>& inputs) {
  LFM_RETURN_IF_ERROR(checkOutputPaths(outputs, inputs));
  return removeOrphanTempsOf(outputs);
}

const WriteFaultInjection* writeFaultFromEnvironment() {
  static const std::optional<WriteFaultInjection> fault = []() -> std::optional<WriteFaultInjection> {
    const char* text = std::getenv("LFM_TEST_KILL_AT_WRITE_STEP");
    if (text == nullptr || *text == '\0') return std::nullopt;
    char* end = nullptr;
    const long step = std::strtol(text, &end, 10);
    if (*end != '\0' || step < 0 || step > 1'000'000) return std::nullopt;
    return WriteFaultInjection{.fail_at_step = static_cast<int>(step), .crash = true, .kill = true};
  }();
  return fault ? &*fault : nullptr;
}

}  // namespace lfm::cli
