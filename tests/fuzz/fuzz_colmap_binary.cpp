// libFuzzer entry point for the COLMAP binary reader. The input is a 4-byte little-endian length
// L, then L bytes of cameras.bin, then images.bin (L beyond the input takes it all and leaves
// images.bin empty; an input shorter than 4 bytes is cameras.bin alone, images.bin missing). The
// image folder holds view.png (4×3) and small.png (2×2), so that NAME can reach the size checks.
// Every loaded frame must keep camera.h's convention; every error must name the model folder's
// file it is about. Seeds (tests/fuzz/corpus/colmap_binary/) are text seeds converted by
// `colmap model_converter`, so they hold COLMAP's own bytes.

#include <cstdint>
#include <cstdlib>
#include <cstring>

#include "fuzz_scratch_folder.h"
#include "offline/capture/cameras_colmap_binary.h"

namespace {

const std::filesystem::path& colmapFolder() { return lfm::fuzz::colmapFixtureFolder("colmap_binary"); }

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::filesystem::path model = colmapFolder() / "model";
  std::filesystem::remove(model / "images.bin");
  if (size < 4) {
    lfm::fuzz::writeScratchFile(model / "cameras.bin", data, size);
  } else {
    uint32_t cameras_size = 0;
    std::memcpy(&cameras_size, data, 4);
    const size_t rest = size - 4;
    const size_t cameras = cameras_size < rest ? cameras_size : rest;
    lfm::fuzz::writeScratchFile(model / "cameras.bin", data + 4, cameras);
    lfm::fuzz::writeScratchFile(model / "images.bin", data + 4 + cameras, rest - cameras);
  }
  lfm::Result<std::vector<lfm::CaptureFrame>> frames =
      lfm::loadColmapBinary(model.string(), (colmapFolder() / "images").string());
  if (!frames.isOk()) {
    lfm::fuzz::requireNamesFile(frames.status().message(), model.string() + "/");
    return 0;
  }
  if (frames.value().empty()) std::abort();  // an empty image list is an error, not a result
  for (const lfm::CaptureFrame& frame : frames.value()) lfm::fuzz::requireValidFrame(frame);
  return 0;
}
