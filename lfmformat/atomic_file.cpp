#include "lfmformat/atomic_file.h"

#include <dirent.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <utility>

namespace lfm {

static constexpr size_t kMaxPieceBytes = size_t{1} << 20;  // bounds a single write() call
static constexpr int kCrashExitCode = 86;
static constexpr int kStepsBesidesWrites = 6;  // create, fsync, close, rename, open folder, fsync folder

static size_t pieceCount(size_t byte_count) { return (byte_count + kMaxPieceBytes - 1) / kMaxPieceBytes; }

int atomicWriteStepCount(size_t byte_count) { return static_cast<int>(pieceCount(byte_count)) + kStepsBesidesWrites; }

static std::string folderOf(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  if (slash == std::string::npos) return ".";
  return slash == 0 ? "/" : path.substr(0, slash);
}

static std::string fileNameOf(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

std::string tempPrefixFor(const std::string& path, pid_t pid) {
  return path + ".tmp." + std::to_string(pid) + ".";
}

static bool writeAll(int fd, std::span<const uint8_t> bytes) {
  while (!bytes.empty()) {
    const ssize_t written = ::write(fd, bytes.data(), bytes.size());
    if (written < 0 && errno == EINTR) continue;
    if (written < 0) return false;
    if (written == 0) {  // no progress and no reason given; do not spin
      errno = EIO;
      return false;
    }
    bytes = bytes.subspan(static_cast<size_t>(written));
  }
  return true;
}

static bool fsyncRetrying(int fd) {
  int result = 0;
  do {
    result = ::fsync(fd);
  } while (result != 0 && errno == EINTR);
  return result == 0;
}

// A crash must skip all cleanup (no destructors, no unlink), like a power cut or a kill would.
static void fireFault(const WriteFaultInjection& fault) {
  if (fault.crash && fault.kill) ::raise(SIGKILL);
  if (fault.crash) _exit(kCrashExitCode);
  errno = EIO;
}

static Status failure(const std::string& path, int step, const std::string& what, int saved_errno) {
  return ioError("cannot write '" + path + "': step " + std::to_string(step) + " (" + what +
                 ") failed: " + std::strerror(saved_errno));
}

Status OutputBatch::step(const std::string& path, const std::string& what, const std::function<bool()>& call) {
  const bool injected = fault_ != nullptr && fault_->fail_at_step == step_;
  if (injected) fireFault(*fault_);
  if (injected || !call()) return failure(path, step_, what, errno);
  ++step_;
  return Status::ok();
}

Status OutputBatch::writePieces(const Staged& file, int fd, std::span<const uint8_t> bytes) {
  const size_t count = pieceCount(bytes.size());
  for (size_t i = 0; i < count; ++i) {
    const size_t offset = i * kMaxPieceBytes;
    const auto piece = bytes.subspan(offset, std::min(kMaxPieceBytes, bytes.size() - offset));
    const std::string what =
        "write piece " + std::to_string(i + 1) + " of " + std::to_string(count) + " to '" + file.temp_path + "'";
    if (fault_ != nullptr && fault_->fail_at_step == step_) {
      (void)writeAll(fd, piece.first(piece.size() / 2));  // leave a torn temp file behind
      fireFault(*fault_);
      return failure(file.path, step_, what, errno);
    }
    if (!writeAll(fd, piece)) return failure(file.path, step_, what, errno);
    ++step_;
  }
  return Status::ok();
}

Status OutputBatch::add(const std::string& path, std::span<const uint8_t> bytes) {
  if (path.empty() || path.back() == '/') {
    return invalidArgument("cannot write '" + path + "': the path does not name a file");
  }
  if (committed_) return invalidArgument("cannot write '" + path + "': the batch was already committed");
  Staged file{.path = path, .temp_path = tempPrefixFor(path, ::getpid()) + "XXXXXX"};
  int fd = -1;
  // The temp joins the batch as soon as it exists, so that the destructor removes it on any failure.
  Status status = step(path, "create temp file '" + file.temp_path + "'", [&] {
    fd = ::mkstemp(file.temp_path.data());
    if (fd < 0) return false;
    staged_.push_back(file);
    struct stat target_stat {};
    const bool target_exists = ::stat(path.c_str(), &target_stat) == 0;
    return ::fchmod(fd, target_exists ? (target_stat.st_mode & 07777) : 0644) == 0;
  });
  if (status.isOk()) status = writePieces(file, fd, bytes);
  if (status.isOk()) status = step(path, "fsync '" + file.temp_path + "'", [&] { return fsyncRetrying(fd); });
  if (status.isOk()) {
    status = step(path, "close '" + file.temp_path + "'", [&] {
      return ::close(std::exchange(fd, -1)) == 0 || errno == EINTR;  // on Linux the fd is gone even on EINTR
    });
  }
  if (fd >= 0) ::close(fd);
  return status;
}

Status OutputBatch::commit() {
  committed_ = true;
  for (Staged& file : staged_) {
    LFM_RETURN_IF_ERROR(step(file.path, "rename '" + file.temp_path + "' over it", [&] {
      if (::rename(file.temp_path.c_str(), file.path.c_str()) != 0) return false;
      file.renamed = true;
      return true;
    }));
  }
  for (const Staged& file : staged_) {
    const std::string folder = folderOf(file.path);
    int folder_fd = -1;
    Status status = step(file.path, "open folder '" + folder + "'", [&] {
      folder_fd = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
      return folder_fd >= 0;
    });
    if (status.isOk()) {
      status = step(file.path, "fsync folder '" + folder + "'", [&] {
        return fsyncRetrying(folder_fd) || errno == EINVAL;  // EINVAL: this file system cannot sync folders
      });
    }
    if (folder_fd >= 0) ::close(folder_fd);
    LFM_RETURN_IF_ERROR(status);
  }
  return Status::ok();
}

OutputBatch::~OutputBatch() {
  for (const Staged& file : staged_) {
    if (!file.renamed) ::unlink(file.temp_path.c_str());
  }
}

Status writeFileAtomically(const std::string& path, std::span<const uint8_t> bytes, const WriteFaultInjection* fault) {
  OutputBatch batch(fault);
  LFM_RETURN_IF_ERROR(batch.add(path, bytes));
  return batch.commit();
}

// "1234.ab12Cd" → 1234; anything else (another naming, a foreign file) → 0.
static pid_t ownerFromSuffix(const std::string& suffix) {
  const size_t dot = suffix.find('.');
  if (dot == 0 || dot == std::string::npos || dot > 9 || suffix.size() - dot - 1 != 6) return 0;
  pid_t pid = 0;
  for (size_t i = 0; i < dot; ++i) {
    if (suffix[i] < '0' || suffix[i] > '9') return 0;
    pid = pid * 10 + (suffix[i] - '0');
  }
  return pid;
}

static bool processExists(pid_t pid) { return ::kill(pid, 0) == 0 || errno != ESRCH; }  // EPERM: alive

std::vector<std::string> removeOrphanTemps(const std::string& path) {
  std::vector<std::string> removed;
  const std::string folder = folderOf(path);
  const std::string prefix = fileNameOf(path) + ".tmp.";
  DIR* dir = ::opendir(folder.c_str());
  if (dir == nullptr) return removed;
  while (const dirent* entry = ::readdir(dir)) {
    const std::string name = entry->d_name;
    if (name.size() <= prefix.size() || name.compare(0, prefix.size(), prefix) != 0) continue;
    const pid_t owner = ownerFromSuffix(name.substr(prefix.size()));
    if (owner <= 0 || processExists(owner)) continue;
    const std::string temp = path.substr(0, path.size() - fileNameOf(path).size()) + name;
    struct stat temp_stat {};
    if (::lstat(temp.c_str(), &temp_stat) != 0 || !S_ISREG(temp_stat.st_mode)) continue;  // only our plain files
    if (::unlink(temp.c_str()) == 0) removed.push_back(temp);
  }
  ::closedir(dir);
  std::sort(removed.begin(), removed.end());
  return removed;
}

}  // namespace lfm
