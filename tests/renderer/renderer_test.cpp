#include "renderer/renderer.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include "lfmformat/cli/exit_codes.h"
#include "offline/decode/reference_decoder.h"
#include "offline/decode/reference_render.h"
#include "renderer/render_compare.h"
#include "renderer/render_test_scenes.h"
#include "renderer/vulkan_test_env.h"

namespace lfm::render_testing {
namespace {

using renderer::FrameImages;
using renderer::FrameSettings;
using renderer::RenderMode;
using renderer::SceneVariant;

constexpr uint32_t kSize = 128;

// Cameras around the grid (which spans [-1, 1]² near z = 0): overhead, oblique from several
// azimuths, and grazing, so view maps are read well away from their centres.
const std::array<double, 3> kEyes[] = {{0.2, -0.3, 4.5}, {2.5, 1.0, 3.0}, {-2.8, -1.5, 2.2}, {0.5, 3.2, 1.4}};

FrameImages renderOrFail(renderer::Renderer& r, const Camera& camera, const FrameSettings& settings) {
  auto frame = r.render(toViewCamera(camera), settings);
  EXPECT_TRUE(frame.isOk()) << frame.status().toString();
  return frame.isOk() ? std::move(frame).value() : FrameImages{};
}

Image referenceOrFail(const ReferenceDecoder& decoder, const Camera& camera, uint32_t terms) {
  auto image = renderReferenceView(decoder, camera, terms);
  EXPECT_TRUE(image.isOk()) << image.status().toString();
  return image.isOk() ? std::move(image).value() : Image{};
}

// Writes actual, expected and |difference| × 16 as PNGs into the working directory (the build
// tree under ctest), so that a failure can be looked at.
void writeFailureImages(const std::string& name, const FrameImages& frame, const Image& reference) {
  Image actual = reference, diff = reference;
  for (size_t i = 0; i < reference.rgba.size(); ++i) {
    actual.rgba[i] = frame.accumulation[i];
    diff.rgba[i] = (i % 4 == 3) ? 1.0f : 16.0f * std::abs(frame.accumulation[i] - reference.rgba[i]);
  }
  const std::pair<const char*, const Image*> images[] = {
      {"actual", &actual}, {"expected", &reference}, {"diff", &diff}};
  for (const auto& [suffix, image] : images) {
    const std::string path = "render_failure_" + name + "_" + suffix + ".png";
    const Status written = writePngSrgb(path, *image);
    ADD_FAILURE() << "wrote " << path << (written.isOk() ? "" : " failed: " + written.toString());
  }
}

// The validation layer is really there: an invalid call (a buffer of size 0) is reported.
TEST_F(VulkanTest, ValidationLayerIsLoadedAndReportsInvalidUsage) {
  createRenderer();
  ASSERT_TRUE(renderer_);
  VkBufferCreateInfo info{};
  info.sType = VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO;
  info.size = 0;
  info.usage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
  VkBuffer buffer = VK_NULL_HANDLE;
  const VkResult result = vkCreateBuffer(renderer_->device().device, &info, nullptr, &buffer);
  if (result == VK_SUCCESS && buffer != VK_NULL_HANDLE) vkDestroyBuffer(renderer_->device().device, buffer, nullptr);
  const std::vector<std::string> messages = messages_.take();
  bool found = false;
  for (const std::string& m : messages)
    found = found || m.find("VUID-VkBufferCreateInfo-size-00912") != std::string::npos;
  EXPECT_TRUE(found) << joinMessages(messages);
}

// The "no live objects at device destruction" check works: a sampler left alive is reported when
// the renderer destroys its device, into the messages TearDown inspects.
TEST_F(VulkanTest, ObjectLeftAliveIsReportedAtDeviceDestruction) {
  createRenderer();
  ASSERT_TRUE(renderer_);
  VkSamplerCreateInfo info{};
  info.sType = VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO;
  VkSampler sampler = VK_NULL_HANDLE;
  ASSERT_EQ(vkCreateSampler(renderer_->device().device, &info, nullptr, &sampler), VK_SUCCESS);
  renderer_.reset();  // the sampler is never destroyed (the layer frees its tracking with the device)
  const std::vector<std::string> messages = messages_.take();
  bool found = false;
  for (const std::string& m : messages)
    found = found || m.find("VUID-vkDestroyDevice-device-00378") != std::string::npos;
  EXPECT_TRUE(found) << joinMessages(messages);
}

TEST_F(VulkanTest, PicksADeviceAndReportsItsCapabilities) {
  createRenderer();
  ASSERT_TRUE(renderer_);
  const renderer::Device& d = renderer_->device();
  EXPECT_GE(d.properties.apiVersion, VK_API_VERSION_1_3);
  std::printf("device: %s (fused mode %s, BC1 sampling %s)\n", d.properties.deviceName,
              d.capabilities.fused_mode ? "yes" : "no", d.capabilities.bc1_sampling ? "yes" : "no");
}

TEST(DeviceSelection, UnknownNameIsNoDeviceWithTheListOfDevices) {
  renderer::RendererOptions options;
  options.device.name = "no such GPU";
  auto created = renderer::Renderer::create(options);
  ASSERT_FALSE(created.isOk());
  EXPECT_EQ(created.status().code(), StatusCode::NoDevice);
  EXPECT_NE(created.status().message().find("devices:"), std::string::npos) << created.status().message();
  EXPECT_EQ(exitCodeFor(created.status()), 10);
}

TEST(DeviceSelection, IndexOutOfRangeIsNoDevice) {
  renderer::RendererOptions options;
  options.device.index = 1000;
  auto created = renderer::Renderer::create(options);
  ASSERT_FALSE(created.isOk());
  EXPECT_EQ(created.status().code(), StatusCode::NoDevice);
}

TEST_F(VulkanTest, RenderWithoutSceneIsInvalidArgument) {
  createRenderer();
  ASSERT_TRUE(renderer_);
  auto frame = renderer_->render(toViewCamera(cameraLookingAtOrigin({0, 0, 4}, 16)), {});
  ASSERT_FALSE(frame.isOk());
  EXPECT_EQ(frame.status().code(), StatusCode::InvalidArgument);
}

// A valid file whose view mapping the shaders do not evaluate (a projection other than the XY
// map, whatever the parameterisation) is refused at upload (Unsupported, the exit code of a bad
// input), not drawn as if it were an XY map; a normal file loads afterwards on the same renderer.
TEST_F(VulkanTest, LoadSceneRefusesViewMappingsItDoesNotEvaluate) {
  createRenderer();
  ASSERT_TRUE(renderer_);
  LfmFile reflected = makeWavyGrid();
  reflected.terms[0].view_parameterisation = ViewParameterisation::ReflectedAboutNormal;
  reflected.terms[0].view_projection = ViewProjection::HemiOctahedral;
  Status loaded = renderer_->loadScene(reflected);
  ASSERT_FALSE(loaded.isOk());
  EXPECT_EQ(loaded.code(), StatusCode::Unsupported);
  EXPECT_EQ(exitCodeFor(loaded), kExitBadInput);
  EXPECT_NE(loaded.message().find("term 1 of"), std::string::npos) << loaded.message();
  EXPECT_NE(loaded.message().find("view_projection 1"), std::string::npos) << loaded.message();

  LfmFile projected = makeWavyGrid();
  projected.terms.back().view_projection = ViewProjection::HemiOctahedral;
  loaded = renderer_->loadScene(projected);
  ASSERT_FALSE(loaded.isOk());
  EXPECT_EQ(loaded.code(), StatusCode::Unsupported);
  EXPECT_NE(loaded.message().find("view_projection 1 (hemi-octahedral)"), std::string::npos) << loaded.message();
  EXPECT_EQ(renderer_->sceneTermCount(), 0u) << "no scene is left loaded";

  ASSERT_TRUE(renderer_->loadScene(makeWavyGrid()).isOk());
  EXPECT_EQ(renderer_->sceneTermCount(), makeWavyGrid().terms.size());
  auto frame = renderer_->render(toViewCamera(cameraLookingAtOrigin(kEyes[0], kSize)), {});
  EXPECT_TRUE(frame.isOk()) << frame.status().toString();
}

// The GPU frame against renderReferenceView of the same file (same texels, so only rasterisation
// and filtering differ) at four cameras and every term count, in both modes.
//
// Tolerance: interior pixels (3 × 3 neighbourhood on the object) PSNR ≥ 45 dB and max error
// ≤ 4 8-bit sRGB steps. What separates the two: (1) barycentrics at a pixel centre from the
// rasteriser's fixed-point, perspective-correct interpolation vs Embree's ray hit (~1e-4 in b);
// (2) the sampler's 8-bit sub-texel weights (Vulkan needs ≥ 4 bits; lavapipe has 8): a weight
// off by 1/512 of a texel step, with neighbouring texels up to ~0.1 apart in these maps, moves a
// value by ~2e-4; (3) RGBA16F accumulation, each add rounded to 2^-11 relative: ≤ (K + 1)·2.5e-4
// at values ≤ 1. Summed in linear light ≲ 2e-3, i.e. about one 8-bit step at mid-grey and up to
// ~4 near black, where sRGB's slope is steepest (12.92 × 255 × 1e-3 ≈ 3.3).
//
// RGBA8 atlases (per-tile scale/bias) allow 8 steps: each tile is quantised on its own, so two
// triangles sharing an edge disagree there by up to a quantisation step of each tile (range/255,
// ~3e-3 here, over diffuse + 3 corners × terms), and at a pixel centre on an edge the rasteriser's
// top-left rule and Embree may pick different triangles. That is the file's seam, not the
// renderer's; the PSNR bound still holds.
void expectMatchesReference(renderer::Renderer& r, const LfmFile& file, RenderMode mode, const char* label,
                            double max_steps = 4.0) {
  auto decoder = ReferenceDecoder::create(file);
  ASSERT_TRUE(decoder.isOk()) << decoder.status().toString();
  ASSERT_TRUE(r.loadScene(file).isOk());
  double worst_psnr = 1e9, worst_steps = 0, worst_linear = 0;
  for (const auto& eye : kEyes) {
    const Camera camera = cameraLookingAtOrigin(eye, kSize);
    for (uint32_t terms = 0; terms <= file.terms.size(); ++terms) {
      FrameSettings settings;
      settings.mode = mode;
      settings.term_count = terms;
      const FrameImages frame = renderOrFail(r, camera, settings);
      const Image reference = referenceOrFail(decoder.value(), camera, terms);
      ASSERT_EQ(frame.accumulation.size(), reference.rgba.size());
      const FrameComparison c = compareWithReference(frame, reference);
      if (c.psnr_db < 45.0 || c.max_error_steps > max_steps || c.coverage_mismatch > 0)
        writeFailureImages(
            std::string(label) + "_eye" + std::to_string(&eye - kEyes) + "_terms" + std::to_string(terms), frame,
            reference);
      EXPECT_GT(c.interior_pixels, kSize * kSize / 8) << "the object should fill the view";
      EXPECT_EQ(c.coverage_mismatch, 0u);
      EXPECT_GE(c.psnr_db, 45.0) << label << " eye " << eye[0] << "," << eye[1] << "," << eye[2] << " terms " << terms;
      EXPECT_LE(c.max_error_steps, max_steps)
          << label << " eye " << eye[0] << "," << eye[1] << "," << eye[2] << " terms " << terms;
      worst_psnr = std::min(worst_psnr, c.psnr_db);
      worst_steps = std::max(worst_steps, c.max_error_steps);
      worst_linear = std::max(worst_linear, c.max_linear_error);
    }
  }
  std::printf("%s: worst PSNR %.2f dB, worst max error %.2f 8-bit steps, worst linear error %.2e\n", label, worst_psnr,
              worst_steps, worst_linear);
}

TEST_F(VulkanTest, MultiPassMatchesReferenceDecoderFloat16Atlases) {
  createRenderer();
  ASSERT_TRUE(renderer_);
  expectMatchesReference(*renderer_, makeWavyGrid(), RenderMode::MultiPass, "multipass_rgba16f");
}

TEST_F(VulkanTest, MultiPassMatchesReferenceDecoderRgba8Atlases) {
  createRenderer();
  ASSERT_TRUE(renderer_);
  expectMatchesReference(*renderer_, toRgba8Atlases(makeWavyGrid()), RenderMode::MultiPass, "multipass_rgba8", 8.0);
}

TEST_F(VulkanTest, FusedMatchesReferenceDecoder) {
  createRenderer();
  ASSERT_TRUE(renderer_);
  if (!renderer_->device().capabilities.fused_mode) GTEST_SKIP() << "device has no non-uniform sampler indexing";
  expectMatchesReference(*renderer_, makeWavyGrid(), RenderMode::Fused, "fused_rgba16f");
  EXPECT_FALSE(renderer_->sceneFusedDirect()) << "terms span several atlases here: the switch path";
}

// The fused pass with direct bindings (one slot per term's atlas pair), same tolerances and why.
LfmFile oneAtlasPerTermAndKind() {
  WavyGridOptions options;
  options.max_atlas_size = 1024;
  return makeWavyGrid(options);
}

TEST_F(VulkanTest, FusedDirectMatchesReferenceDecoderFloat16Atlases) {
  createRenderer();
  ASSERT_TRUE(renderer_);
  if (!renderer_->device().capabilities.fused_mode) GTEST_SKIP() << "device has too few samplers per stage";
  expectMatchesReference(*renderer_, oneAtlasPerTermAndKind(), RenderMode::Fused, "fused_direct_rgba16f");
  EXPECT_TRUE(renderer_->sceneFusedDirect());
}

TEST_F(VulkanTest, FusedDirectMatchesReferenceDecoderRgba8Atlases) {
  createRenderer();
  ASSERT_TRUE(renderer_);
  if (!renderer_->device().capabilities.fused_mode) GTEST_SKIP() << "device has too few samplers per stage";
  expectMatchesReference(*renderer_, toRgba8Atlases(oneAtlasPerTermAndKind()), RenderMode::Fused,
                         "fused_direct_rgba8", 8.0);
  EXPECT_TRUE(renderer_->sceneFusedDirect());
}

// Reflected view maps (TERM view_parameterisation 1, docs/light-field-maps.md "Reflected view
// maps"): the same files and tolerances as above with the terms' view maps addressed by the
// reflected direction, in every path that computes view coordinates: the multi-pass term passes,
// the fused pass with every atlas bound, and the fused pass with direct bindings. The grid is
// wavy, so vertex normals differ and the reflected lookups are not the view ones rotated.
LfmFile withParameterisations(LfmFile file, const std::vector<ViewParameterisation>& per_term) {
  for (size_t k = 0; k < file.terms.size(); ++k) file.terms[k].view_parameterisation = per_term[k % per_term.size()];
  return file;
}

constexpr ViewParameterisation kView = ViewParameterisation::VertexFrame;
constexpr ViewParameterisation kReflect = ViewParameterisation::ReflectedAboutNormal;

// The reflected file renders differently from the view-direction one (else the comparisons below
// would not tell the parameterisations apart): a sizeable share of the pixels moves.
TEST_F(VulkanTest, ReflectedViewMapsChangeTheImage) {
  createRenderer();
  ASSERT_TRUE(renderer_);
  const Camera camera = cameraLookingAtOrigin(kEyes[1], kSize);
  FrameSettings settings;
  ASSERT_TRUE(renderer_->loadScene(makeWavyGrid()).isOk());
  const FrameImages view = renderOrFail(*renderer_, camera, settings);
  ASSERT_TRUE(renderer_->loadScene(withParameterisations(makeWavyGrid(), {kReflect})).isOk());
  const FrameImages reflected = renderOrFail(*renderer_, camera, settings);
  ASSERT_EQ(view.accumulation.size(), reflected.accumulation.size());
  size_t moved = 0, covered = 0;
  for (size_t i = 0; i < view.accumulation.size(); i += 4) {
    if (view.accumulation[i + 3] == 0) continue;
    ++covered;
    for (int c = 0; c < 3; ++c)
      if (std::abs(view.accumulation[i + size_t(c)] - reflected.accumulation[i + size_t(c)]) > 1e-2f) {
        ++moved;
        break;
      }
  }
  EXPECT_GT(covered, size_t(kSize * kSize / 8));
  EXPECT_GT(moved, covered / 4) << moved << " of " << covered << " covered pixels changed";
}

// A file without a reflected term draws with the View shaders (no normal fetch, no reflected XY
// points), one with a reflected term with the Reflect ones; a View file loaded after a Reflect one
// is back on View and renders bit for bit what it rendered first.
TEST_F(VulkanTest, PipelineVariantFollowsTheFilesTerms) {
  createRenderer();
  ASSERT_TRUE(renderer_);
  EXPECT_EQ(renderer_->sceneVariant(), SceneVariant::View);  // no scene
  const Camera camera = cameraLookingAtOrigin(kEyes[1], kSize);
  FrameSettings settings;
  ASSERT_TRUE(renderer_->loadScene(makeWavyGrid()).isOk());
  EXPECT_EQ(renderer_->sceneVariant(), SceneVariant::View);
  const FrameImages before = renderOrFail(*renderer_, camera, settings);
  ASSERT_TRUE(renderer_->loadScene(withParameterisations(makeWavyGrid(), {kView, kReflect})).isOk());
  EXPECT_EQ(renderer_->sceneVariant(), SceneVariant::Reflect);
  ASSERT_TRUE(renderer_->loadScene(makeWavyGrid()).isOk());
  EXPECT_EQ(renderer_->sceneVariant(), SceneVariant::View);
  const FrameImages after = renderOrFail(*renderer_, camera, settings);
  EXPECT_TRUE(before.accumulation == after.accumulation);
}

TEST_F(VulkanTest, MultiPassMatchesReferenceDecoderReflected) {
  createRenderer();
  ASSERT_TRUE(renderer_);
  expectMatchesReference(*renderer_, withParameterisations(makeWavyGrid(), {kReflect}), RenderMode::MultiPass,
                         "multipass_reflected");
}

TEST_F(VulkanTest, FusedMatchesReferenceDecoderReflected) {
  createRenderer();
  ASSERT_TRUE(renderer_);
  if (!renderer_->device().capabilities.fused_mode) GTEST_SKIP() << "device has no non-uniform sampler indexing";
  expectMatchesReference(*renderer_, withParameterisations(makeWavyGrid(), {kReflect}), RenderMode::Fused,
                         "fused_reflected");
  EXPECT_FALSE(renderer_->sceneFusedDirect());
}

TEST_F(VulkanTest, FusedDirectMatchesReferenceDecoderReflected) {
  createRenderer();
  ASSERT_TRUE(renderer_);
  if (!renderer_->device().capabilities.fused_mode) GTEST_SKIP() << "device has too few samplers per stage";
  expectMatchesReference(*renderer_, withParameterisations(oneAtlasPerTermAndKind(), {kReflect}), RenderMode::Fused,
                         "fused_direct_reflected");
  EXPECT_TRUE(renderer_->sceneFusedDirect());
}

// Terms differ in their parameterisation within one file (the choice is per TERM record): view,
// reflect, view for the grid's three terms, and the other way round, in every path.
TEST_F(VulkanTest, MixedParameterisationsMatchReferenceDecoder) {
  createRenderer();
  ASSERT_TRUE(renderer_);
  const std::vector<ViewParameterisation> mixes[] = {{kView, kReflect}, {kReflect, kView}};
  for (const std::vector<ViewParameterisation>& mix : mixes) {
    const char* first = mix[0] == kView ? "view_first" : "reflect_first";
    expectMatchesReference(*renderer_, withParameterisations(makeWavyGrid(), mix), RenderMode::MultiPass,
                           (std::string("multipass_mixed_") + first).c_str());
    if (!renderer_->device().capabilities.fused_mode) continue;
    expectMatchesReference(*renderer_, withParameterisations(makeWavyGrid(), mix), RenderMode::Fused,
                           (std::string("fused_mixed_") + first).c_str());
    expectMatchesReference(*renderer_, withParameterisations(oneAtlasPerTermAndKind(), mix), RenderMode::Fused,
                           (std::string("fused_direct_mixed_") + first).c_str());
    EXPECT_TRUE(renderer_->sceneFusedDirect());
  }
}

}  // namespace
}  // namespace lfm::render_testing
