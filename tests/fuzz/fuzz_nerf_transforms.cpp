// libFuzzer entry point for the transforms.json reader. The input is the JSON file; beside it lie
// view.png (4×3) and small.png (2×2), so that frames can name a real image (or mask, or one of the
// wrong size) and reach the intrinsics and pose checks. Every loaded frame must keep camera.h's
// convention; every error must name the file.

#include <cstdint>
#include <cstdlib>

#include "fuzz_scratch_folder.h"
#include "offline/capture/cameras_nerf.h"

namespace {

std::filesystem::path makeNerfFolder() {
  const std::filesystem::path folder = lfm::fuzz::scratchFolder("nerf_transforms");
  lfm::fuzz::writeFixturePng(folder / "view.png", 4, 3);
  lfm::fuzz::writeFixturePng(folder / "small.png", 2, 2);
  return folder;
}

const std::filesystem::path& nerfFolder() {
  static const std::filesystem::path folder = makeNerfFolder();
  return folder;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string json_path = (nerfFolder() / "transforms.json").string();
  lfm::fuzz::writeScratchFile(json_path, data, size);
  lfm::Result<std::vector<lfm::CaptureFrame>> frames = lfm::loadNerfTransforms(json_path);
  if (!frames.isOk()) {
    lfm::fuzz::requireNamesFile(frames.status().message(), json_path);
    return 0;
  }
  if (frames.value().empty()) std::abort();  // an empty frame list is an error, not a result
  for (const lfm::CaptureFrame& frame : frames.value()) lfm::fuzz::requireValidFrame(frame);
  return 0;
}
