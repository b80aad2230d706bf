#include "fuzz_scratch_folder.h"

#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <string_view>

#include "offline/capture/image.h"

namespace lfm::fuzz {
namespace {

constexpr std::string_view kFolderPrefix = "lfm-fuzz-";

// A crash skips the removal at exit: folders of processes that no longer exist go at the next start.
void removeFoldersOfEndedProcesses(const std::filesystem::path& parent) {
  std::error_code error;
  for (const auto& entry : std::filesystem::directory_iterator(parent, error)) {
    const std::string name = entry.path().filename().string();
    if (!name.starts_with(kFolderPrefix)) continue;
    const char* digits = name.c_str() + kFolderPrefix.size();
    char* end = nullptr;
    const long pid = std::strtol(digits, &end, 10);
    if (end == digits || *end != '\0' || pid <= 0) continue;
    if (::kill(pid_t(pid), 0) != 0 && errno == ESRCH) std::filesystem::remove_all(entry.path(), error);
  }
}

std::filesystem::path makeProcessFolder() {
  const char* tmp = std::getenv("TMPDIR");
  const std::filesystem::path parent = tmp && *tmp ? tmp : "/tmp";
  removeFoldersOfEndedProcesses(parent);
  const std::filesystem::path folder = parent / (std::string(kFolderPrefix) + std::to_string(::getpid()));
  std::filesystem::remove_all(folder);
  std::filesystem::create_directories(folder);
  return folder;
}

const std::filesystem::path& processFolder() {
  static const std::filesystem::path folder = makeProcessFolder();
  return folder;
}

void removeProcessFolder() {
  std::error_code error;
  std::filesystem::remove_all(processFolder(), error);
}

bool hasImageOfSize(const std::string& path, uint32_t width, uint32_t height) {
  Result<ImageSize> size = readImageSize(path);
  return size.isOk() && size.value().width == width && size.value().height == height;
}

}  // namespace

std::filesystem::path scratchFolder(const std::string& name) {
  const std::filesystem::path& root = processFolder();
  // Registered after root exists, so it runs before root's destructor.
  static const bool removal_registered = std::atexit(removeProcessFolder) == 0;
  (void)removal_registered;
  const std::filesystem::path folder = root / name;
  std::filesystem::remove_all(folder);
  std::filesystem::create_directories(folder);
  return folder;
}

void writeScratchFile(const std::filesystem::path& path, const uint8_t* data, size_t size) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), std::streamsize(size));
  if (!out) std::abort();
}

const std::filesystem::path& colmapFixtureFolder(const std::string& name) {
  static std::map<std::string, std::filesystem::path> folders;  // one per harness a binary links
  auto [it, made] = folders.try_emplace(name);
  if (made) {
    it->second = scratchFolder(name);
    writeFixturePng(it->second / "images" / "view.png", 4, 3);
    writeFixturePng(it->second / "images" / "small.png", 2, 2);
    std::filesystem::create_directories(it->second / "model");
  }
  return it->second;
}

void writeFixturePng(const std::filesystem::path& path, uint32_t width, uint32_t height) {
  std::filesystem::create_directories(path.parent_path());
  Image image;
  image.width = width;
  image.height = height;
  image.rgba.assign(size_t(width) * height * 4, 0.5f);
  if (!writePngSrgb(path.string(), image).isOk()) std::abort();
}

void requireValidFrame(const CaptureFrame& frame) {
  const CameraIntrinsics& k = frame.camera.intrinsics;
  if (!checkIntrinsics(k, "").isOk() || !checkRotation(frame.camera.rotation, "").isOk()) std::abort();
  for (double p : frame.camera.position)
    if (!std::isfinite(p)) std::abort();
  if (!hasImageOfSize(frame.image_path, k.width, k.height)) std::abort();
  if (!frame.mask_path.empty() && !hasImageOfSize(frame.mask_path, k.width, k.height)) std::abort();
}

void requireNamesFile(const std::string& message, const std::string& path) {
  if (message.find(path) == std::string::npos) std::abort();
}

}  // namespace lfm::fuzz
