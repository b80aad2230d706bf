// The capture readers' harnesses over their stored inputs (fuzz_stored_inputs.h). Each harness
// defines LLVMFuzzerTestOneInput; tests/CMakeLists.txt renames them apart for this one executable.

#include "fuzz_stored_inputs.h"

extern "C" int fuzzNerfTransforms(const uint8_t* data, size_t size);
extern "C" int fuzzColmapText(const uint8_t* data, size_t size);
extern "C" int fuzzColmapBinary(const uint8_t* data, size_t size);
extern "C" int fuzzMeshLoader(const uint8_t* data, size_t size);

namespace {

TEST(CaptureFuzzRegressions, NerfTransforms) {
  lfm::fuzz::expectEveryStoredInputPasses("nerf_transforms", fuzzNerfTransforms);
}

TEST(CaptureFuzzRegressions, ColmapText) { lfm::fuzz::expectEveryStoredInputPasses("colmap_text", fuzzColmapText); }

TEST(CaptureFuzzRegressions, ColmapBinary) {
  lfm::fuzz::expectEveryStoredInputPasses("colmap_binary", fuzzColmapBinary);
}

TEST(CaptureFuzzRegressions, MeshLoader) { lfm::fuzz::expectEveryStoredInputPasses("mesh_loader", fuzzMeshLoader); }

}  // namespace
