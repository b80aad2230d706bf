#include "lfmformat/atomic_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <functional>
#include <utility>

namespace lfm {

static constexpr size_t kMaxPieceBytes = size_t{1} << 20;  // bounds a single write() call
static constexpr int kCrashExitCode = 86;
static constexpr int kStepsBesidesWrites = 6;  // create, fsync, close, rename, open folder, fsync folder

// State of one writeFileAtomically call, so that every failure path can clean up the same way.
struct AtomicWrite {
  const std::string& path;
  const WriteFaultInjection* fault;
  int step = 0;
  std::string temp_path;
  int fd = -1;
  int folder_fd = -1;
  bool temp_exists = false;
};

static size_t pieceCount(size_t byte_count) { return (byte_count + kMaxPieceBytes - 1) / kMaxPieceBytes; }

int atomicWriteStepCount(size_t byte_count) { return static_cast<int>(pieceCount(byte_count)) + kStepsBesidesWrites; }

static std::string folderOf(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  if (slash == std::string::npos) return ".";
  return slash == 0 ? "/" : path.substr(0, slash);
}

static bool isFaultStep(const AtomicWrite& w) { return w.fault != nullptr && w.fault->fail_at_step == w.step; }

// A crash must skip all cleanup (no destructors, no unlink), like a power cut would.
static void fireFault(const AtomicWrite& w) {
  if (w.fault->crash) _exit(kCrashExitCode);
  errno = EIO;
}

static Status fail(AtomicWrite& w, const std::string& what) {
  const int saved_errno = errno;  // close() and unlink() below may overwrite it
  if (w.fd >= 0) ::close(w.fd);
  if (w.folder_fd >= 0) ::close(w.folder_fd);
  if (w.temp_exists) ::unlink(w.temp_path.c_str());
  return ioError("cannot write '" + w.path + "': step " + std::to_string(w.step) + " (" + what +
                 ") failed: " + std::strerror(saved_errno));
}

// Runs one step that is a single system call; an injected fault stands in for that call failing.
static Status runStep(AtomicWrite& w, const std::string& what, const std::function<bool()>& call) {
  if (isFaultStep(w)) {
    fireFault(w);
    return fail(w, what);
  }
  if (!call()) return fail(w, what);
  ++w.step;
  return Status::ok();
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

static bool createTemp(AtomicWrite& w) {
  w.fd = ::mkstemp(w.temp_path.data());
  if (w.fd < 0) return false;
  w.temp_exists = true;
  struct stat target_stat {};
  const bool target_exists = ::stat(w.path.c_str(), &target_stat) == 0;
  return ::fchmod(w.fd, target_exists ? (target_stat.st_mode & 07777) : 0644) == 0;
}

static Status writePieces(AtomicWrite& w, std::span<const uint8_t> bytes) {
  const size_t count = pieceCount(bytes.size());
  for (size_t i = 0; i < count; ++i) {
    const size_t offset = i * kMaxPieceBytes;
    const auto piece = bytes.subspan(offset, std::min(kMaxPieceBytes, bytes.size() - offset));
    const std::string what =
        "write piece " + std::to_string(i + 1) + " of " + std::to_string(count) + " to '" + w.temp_path + "'";
    if (isFaultStep(w)) {
      (void)writeAll(w.fd, piece.first(piece.size() / 2));  // leave a torn temp file behind
      fireFault(w);
      return fail(w, what);
    }
    if (!writeAll(w.fd, piece)) return fail(w, what);
    ++w.step;
  }
  return Status::ok();
}

Status writeFileAtomically(const std::string& path, std::span<const uint8_t> bytes, const WriteFaultInjection* fault) {
  if (path.empty() || path.back() == '/') {
    return invalidArgument("cannot write '" + path + "': the path does not name a file");
  }
  AtomicWrite w{.path = path, .fault = fault, .temp_path = path + ".tmp.XXXXXX"};
  LFM_RETURN_IF_ERROR(runStep(w, "create temp file '" + w.temp_path + "'", [&] { return createTemp(w); }));
  LFM_RETURN_IF_ERROR(writePieces(w, bytes));
  LFM_RETURN_IF_ERROR(runStep(w, "fsync '" + w.temp_path + "'", [&] { return fsyncRetrying(w.fd); }));
  LFM_RETURN_IF_ERROR(runStep(w, "close '" + w.temp_path + "'", [&] {
    const int fd = std::exchange(w.fd, -1);
    return ::close(fd) == 0 || errno == EINTR;  // on Linux the fd is gone even on EINTR; data is synced
  }));
  LFM_RETURN_IF_ERROR(runStep(w, "rename '" + w.temp_path + "' over it", [&] {
    if (::rename(w.temp_path.c_str(), path.c_str()) != 0) return false;
    w.temp_exists = false;
    return true;
  }));
  const std::string folder = folderOf(path);
  LFM_RETURN_IF_ERROR(runStep(w, "open folder '" + folder + "'", [&] {
    w.folder_fd = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    return w.folder_fd >= 0;
  }));
  LFM_RETURN_IF_ERROR(runStep(w, "fsync folder '" + folder + "'", [&] {
    return fsyncRetrying(w.folder_fd) || errno == EINVAL;  // EINVAL: this file system cannot sync folders
  }));
  ::close(w.folder_fd);
  return Status::ok();
}

}  // namespace lfm
