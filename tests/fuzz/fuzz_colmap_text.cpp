// libFuzzer entry point for the COLMAP text reader. The input is cameras.txt, then a line "%%",
// then images.txt (without that line, images.txt is missing); points3D.txt is not read by the
// loader, so it has no part. The image folder holds view.png (4×3) and small.png (2×2), so that
// NAME can reach the size checks. Every loaded frame must keep camera.h's convention; every
// error must name the model folder's file it is about.

#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "fuzz_scratch_folder.h"
#include "offline/capture/cameras_colmap.h"

namespace {

constexpr std::string_view kSeparator = "\n%%\n";

const std::filesystem::path& colmapFolder() { return lfm::fuzz::colmapFixtureFolder("colmap_text"); }

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::filesystem::path model = colmapFolder() / "model";
  const std::string_view input(reinterpret_cast<const char*>(data), size);
  const size_t split = input.find(kSeparator);
  const std::string_view cameras = input.substr(0, split);
  lfm::fuzz::writeScratchFile(model / "cameras.txt", data, cameras.size());
  std::filesystem::remove(model / "images.txt");
  if (split != std::string_view::npos) {
    const size_t images_start = split + kSeparator.size();
    lfm::fuzz::writeScratchFile(model / "images.txt", data + images_start, size - images_start);
  }
  lfm::Result<std::vector<lfm::CaptureFrame>> frames =
      lfm::loadColmapText(model.string(), (colmapFolder() / "images").string());
  if (!frames.isOk()) {
    lfm::fuzz::requireNamesFile(frames.status().message(), model.string() + "/");
    return 0;
  }
  if (frames.value().empty()) std::abort();  // an empty image list is an error, not a result
  for (const lfm::CaptureFrame& frame : frames.value()) lfm::fuzz::requireValidFrame(frame);
  return 0;
}
