// Golden images (issue 6): a few fixed views of scenes built in code, rendered on lavapipe and
// compared with PNGs committed in tests/renderer/golden/. They catch any change of the rendered
// result, which the reference comparisons (bounded by tolerances for rasteriser vs ray tracer)
// would let through if it stayed small.
//
// Bless: scripts/bless_goldens.sh, which runs these tests with LFM_BLESS_GOLDENS=1: each writes
// its PNG into the source tree instead of comparing. On a mismatch a test writes
// <name>.actual.png and <name>.diff.png (|difference| × 32) into its working directory (the build's
// tests/ folder under ctest) and prints their paths.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <string>

#include "offline/capture/image.h"
#include "renderer/render_test_scenes.h"
#include "renderer/vulkan_test_env.h"

namespace lfm::render_testing {
namespace {

using renderer::RenderMode;

constexpr uint32_t kWidth = 128, kHeight = 96;

// Tolerance. The goldens are blessed on lavapipe and compared on lavapipe, where rendering is
// deterministic: the same build gives identical bytes. Another Mesa or LLVM version may round
// differently in a few places (the sampler's sub-texel weights, fp16 blending, the sRGB encode),
// each worth a fraction of a step, which can move a value across a rounding boundary: ≤ 1 step,
// rarely 2 where two such differences meet. So every channel may differ by ≤ 2 steps, and at
// most 0.1 % of the pixels (12 of 128 × 96) by more than 1. A real change of the result (a
// half-texel shift, a missing or doubled corner, a wrong term or exposure) moves thousands of
// pixels by several steps. Coverage (alpha) is held to the same bound, so a pixel that changes
// from covered to empty fails: Vulkan fixes the rasterisation rules and the position is
// `precise`, so coverage does not drift between driver versions.
constexpr int kMaxStepDifference = 2;
constexpr double kMaxFractionOverOneStep = 0.001;

struct GoldenCase {
  const char* name;  // file tests/renderer/golden/<name>.png
  std::function<Result<LfmFile>()> scene;
  RenderMode mode = RenderMode::MultiPass;
  uint32_t terms = 0;
  std::array<double, 3> eye;
  renderer::Bc1Upload bc1 = renderer::Bc1Upload::DecodeToRgba8;  // the CPU's decode: device-independent
  bool fused_direct = false;  // Fused mode: whether the file must take the direct-binding path
  // Term LOD on, with the eye moved this many times as far (focal length kept, so the grid is
  // small): the default limits, the size one scaled from 1024 × 768 to this frame, and the test
  // checks that some segment is drawn with fewer terms. 0: LOD off.
  double term_lod_distance = 0;
};

void PrintTo(const GoldenCase& c, std::ostream* os) { *os << c.name; }

Result<LfmFile> wavyGrid() { return makeWavyGrid(); }

// BC1 tiles must be multiples of 4 texels: S + 2g = 8, N + 2g = 12.
Result<LfmFile> bc1WavyGrid() {
  WavyGridOptions options;
  options.surface_resolution = 6;
  options.view_resolution = 10;
  return toBc1Atlases(makeWavyGrid(options));
}

// One atlas per term and kind: the fused mode's direct-binding path (renderer/direct_atlases.h). Its
// golden was blessed byte-identical to fused_three_terms (same maps and eye, other atlas packing).
Result<LfmFile> wavyGridOneAtlasPerTermAndKind() {
  WavyGridOptions options;
  options.max_atlas_size = 1024;
  return makeWavyGrid(options);
}

// Term LOD (renderer/term_lod.h): the grid's last term at 1/100 of its strength, a fraction of a
// level per pixel, which a distant view drops.
Result<LfmFile> wavyGridWithAWeakLastTerm() { return withWeakLastTerm(makeWavyGrid(), 0.01f); }

// The grid three times as far as multipass_diffuse_only's eye, all three terms, LOD on: the
// segments with the weak term drop it (segments_reduced, checked below), which moves pixels by
// less than a level, so the image is near the full render; the golden (same tolerance as the
// others) catches any change of the LOD frame itself, such as the fused pass's per-segment term
// counts dropping a strong term or the term passes skipping a segment they should draw.
GoldenCase termLodCase(const char* name, RenderMode mode) {
  GoldenCase c{name, wavyGridWithAWeakLastTerm, mode, 3, {2.5, 1.0, 3.0}};
  c.term_lod_distance = 3.0;
  return c;
}

const GoldenCase kCases[] = {
    {"multipass_diffuse_only", wavyGrid, RenderMode::MultiPass, 0, {2.5, 1.0, 3.0}},
    {"multipass_three_terms", wavyGrid, RenderMode::MultiPass, 3, {-2.8, -1.5, 2.2}},
    {"fused_three_terms", wavyGrid, RenderMode::Fused, 3, {0.5, 3.2, 1.4}},
    {"bc1_multipass_three_terms", bc1WavyGrid, RenderMode::MultiPass, 3, {2.5, 1.0, 3.0}},
    {"fused_direct_three_terms",
     wavyGridOneAtlasPerTermAndKind,
     RenderMode::Fused,
     3,
     {0.5, 3.2, 1.4},
     renderer::Bc1Upload::DecodeToRgba8,
     true},
    termLodCase("multipass_term_lod_distant", RenderMode::MultiPass),
    termLodCase("fused_term_lod_distant", RenderMode::Fused),
};

std::string goldenPath(const GoldenCase& c) {
  return std::string(LFM_TEST_DATA_DIR) + "/renderer/golden/" + c.name + ".png";
}

bool blessing() {
  const char* v = std::getenv("LFM_BLESS_GOLDENS");
  return v != nullptr && std::string(v) == "1";
}

// offline/image.h keeps linear float; these convert exactly to and from the sRGB bytes the
// renderer outputs (writePngSrgb re-encodes and rounds, so each byte survives the round trip).
Image imageFromSrgbBytes(const std::vector<uint8_t>& rgba, uint32_t width, uint32_t height) {
  Image image;
  image.width = width;
  image.height = height;
  image.rgba.resize(rgba.size());
  for (size_t i = 0; i < rgba.size(); ++i)
    image.rgba[i] = i % 4 == 3 ? float(rgba[i]) / 255.0f : srgbToLinear(float(rgba[i]) / 255.0f);
  return image;
}

std::vector<uint8_t> srgbBytesFromImage(const Image& image) {
  std::vector<uint8_t> out(image.rgba.size());
  for (size_t i = 0; i < out.size(); ++i) {
    const float v = i % 4 == 3 ? image.rgba[i] : linearToSrgb(image.rgba[i]);
    out[i] = uint8_t(std::clamp(std::lround(v * 255.0f), 0L, 255L));
  }
  return out;
}

struct ImageDifference {
  int max_steps = 0;
  uint32_t pixels_over_one_step = 0;
};

ImageDifference difference(const std::vector<uint8_t>& a, const std::vector<uint8_t>& b) {
  ImageDifference d;
  for (size_t p = 0; p + 3 < a.size(); p += 4) {
    int pixel = 0;
    for (size_t c = 0; c < 4; ++c) pixel = std::max(pixel, std::abs(int(a[p + c]) - int(b[p + c])));
    d.max_steps = std::max(d.max_steps, pixel);
    d.pixels_over_one_step += pixel > 1;
  }
  return d;
}

// Writes <name>.actual.png and <name>.diff.png (|difference| × 32, opaque) into the working
// directory and reports their paths.
void writeFailureImages(const GoldenCase& c, const std::vector<uint8_t>& actual, const std::vector<uint8_t>& golden) {
  std::vector<uint8_t> diff(actual.size());
  for (size_t i = 0; i < diff.size(); ++i)
    diff[i] = i % 4 == 3 ? 255 : uint8_t(std::min(255, 32 * std::abs(int(actual[i]) - int(golden[i]))));
  const std::pair<const char*, const std::vector<uint8_t>*> images[] = {{"actual", &actual}, {"diff", &diff}};
  for (const auto& [suffix, bytes] : images) {
    const std::string path = std::string(c.name) + "." + suffix + ".png";
    const Status written = writePngSrgb(path, imageFromSrgbBytes(*bytes, kWidth, kHeight));
    ADD_FAILURE() << (written.isOk() ? "wrote " : "could not write ") << std::filesystem::absolute(path).string()
                  << (written.isOk() ? "" : ": " + written.toString());
  }
}

class GoldenTest : public VulkanTest, public ::testing::WithParamInterface<GoldenCase> {
 protected:
  // The goldens are lavapipe's images: on other devices the test skips (renderer_ stays null).
  void createLavapipeRenderer() {
    renderer::RendererOptions options;
    options.instance.validation = true;
    options.instance.messages = &messages_;
    options.device.name = "llvmpipe";
    auto created = renderer::Renderer::create(options);
    if (!created.isOk() && created.status().code() == StatusCode::NoDevice) return;
    ASSERT_TRUE(created.isOk()) << created.status().toString();
    renderer_ = std::move(created).value();
  }
};

TEST_P(GoldenTest, MatchesGoldenImage) {
  const GoldenCase& c = GetParam();
  createLavapipeRenderer();
  if (!renderer_) GTEST_SKIP() << "the goldens are blessed on lavapipe (llvmpipe), which is not installed";
  if (c.mode == RenderMode::Fused && !renderer_->device().capabilities.fused_mode) GTEST_SKIP() << "no fused mode";
  Result<LfmFile> file = c.scene();
  ASSERT_TRUE(file.isOk()) << file.status().toString();
  renderer_->setBc1Upload(c.bc1);
  const Status loaded = renderer_->loadScene(file.value());
  ASSERT_TRUE(loaded.isOk()) << loaded.toString();
  if (c.mode == RenderMode::Fused) {
    ASSERT_EQ(renderer_->sceneFusedDirect(), c.fused_direct);
  }
  Camera camera = cameraLookingAtOrigin(c.eye, kHeight);
  camera.intrinsics.width = kWidth;
  camera.intrinsics.cx = kWidth / 2.0;
  renderer::FrameSettings settings;
  settings.mode = c.mode;
  settings.term_count = c.terms;
  renderer::ViewCamera view = toViewCamera(camera);
  if (c.term_lod_distance > 0) {
    for (size_t i = 0; i < 3; ++i) view.position[i] = c.eye[i] * c.term_lod_distance;
    settings.term_lod = true;
    settings.term_lod_limits.pixel_steps *= double(kWidth) * kHeight / (1024.0 * 768.0);
  }
  auto frame = renderer_->render(view, settings);
  ASSERT_TRUE(frame.isOk()) << frame.status().toString();
  if (c.term_lod_distance > 0) {
    EXPECT_GT(frame.value().segments_reduced, 0u) << "the golden should show term LOD at work";
  }
  const std::vector<uint8_t>& actual = frame.value().output;
  const std::string path = goldenPath(c);

  if (blessing()) {
    const Status written = writePngSrgb(path, imageFromSrgbBytes(actual, kWidth, kHeight));
    ASSERT_TRUE(written.isOk()) << written.toString();
    auto reread = loadImage(path);  // the PNG must hold exactly the rendered bytes
    ASSERT_TRUE(reread.isOk()) << reread.status().toString();
    ASSERT_EQ(srgbBytesFromImage(reread.value()), actual) << path << " does not round-trip";
    std::printf("blessed %s\n", path.c_str());
    return;
  }
  auto golden = loadImage(path);
  ASSERT_TRUE(golden.isOk()) << golden.status().toString()
                             << "\nno golden image: run scripts/bless_goldens.sh (on lavapipe) to write " << path;
  ASSERT_EQ(golden.value().width, kWidth);
  ASSERT_EQ(golden.value().height, kHeight);
  const std::vector<uint8_t> expected = srgbBytesFromImage(golden.value());
  const ImageDifference d = difference(actual, expected);
  const uint32_t allowed = uint32_t(kMaxFractionOverOneStep * kWidth * kHeight);
  std::printf("%s: max difference %d steps, %u pixels over 1 step (allowed %d, %u)\n", c.name, d.max_steps,
              d.pixels_over_one_step, kMaxStepDifference, allowed);
  const bool matches = d.max_steps <= kMaxStepDifference && d.pixels_over_one_step <= allowed;
  EXPECT_TRUE(matches) << c.name << " differs from " << path << ": max " << d.max_steps << " steps, "
                       << d.pixels_over_one_step << " pixels over 1 step; if the change is intended, re-bless with "
                       << "scripts/bless_goldens.sh";
  if (!matches) writeFailureImages(c, actual, expected);
}

INSTANTIATE_TEST_SUITE_P(Renderer, GoldenTest, ::testing::ValuesIn(kCases),
                         [](const ::testing::TestParamInfo<GoldenCase>& param_info) {
                           return std::string(param_info.param.name);
                         });

}  // namespace
}  // namespace lfm::render_testing
