// Properties of the frame that do not need the CPU reference: segment order, modes, draw
// lists, the resolve pass, synchronisation validation, error codes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <numeric>

#include "lfmformat/cli/exit_codes.h"
#include "offline/capture/image.h"
#include "offline/decode/reference_decoder.h"
#include "offline/decode/reference_render.h"
#include "renderer/culling_compare.h"
#include "renderer/render_compare.h"
#include "renderer/render_test_scenes.h"
#include "renderer/renderer.h"
#include "renderer/vk_status.h"
#include "renderer/vulkan_test_env.h"

namespace lfm::render_testing {
namespace {

using renderer::FrameImages;
using renderer::FrameSettings;
using renderer::RenderMode;

constexpr uint32_t kSize = 96;

FrameImages renderOrFail(renderer::Renderer& r, const std::array<double, 3>& eye, const FrameSettings& settings,
                         uint32_t size = kSize) {
  auto frame = r.render(toViewCamera(cameraLookingAtOrigin(eye, size)), settings);
  EXPECT_TRUE(frame.isOk()) << frame.status().toString();
  return frame.isOk() ? std::move(frame).value() : FrameImages{};
}

double maxDifference(const std::vector<float>& a, const std::vector<float>& b) {
  double worst = 0;
  for (size_t i = 0; i < std::min(a.size(), b.size()); ++i) worst = std::max(worst, double(std::abs(a[i] - b[i])));
  return a.size() == b.size() ? worst : INFINITY;
}

// Additive term passes commute, and each pixel is covered by exactly one triangle (the
// rasteriser's top-left rule; depth EQUAL against that triangle's own depth), so every pixel
// receives the same additions in the same term order whatever the segment order: the images are
// bit-identical, a stronger bound than "up to float rounding" (which would be (K + 1) half-ulps).
TEST_F(VulkanTest, SegmentOrderDoesNotChangeTheImage) {
  createRenderer();
  ASSERT_TRUE(renderer_);
  ASSERT_TRUE(renderer_->loadScene(makeWavyGrid()).isOk());
  ASSERT_EQ(renderer_->sceneSegmentCount(), 4u);
  for (const auto& eye : {std::array<double, 3>{2.5, 1.0, 3.0}, std::array<double, 3>{-1.0, -3.0, 2.0}}) {
    const FrameImages front_to_back = renderOrFail(*renderer_, eye, {});
    for (const std::vector<uint32_t>& order :
         {std::vector<uint32_t>{0, 1, 2, 3}, std::vector<uint32_t>{3, 2, 1, 0}, std::vector<uint32_t>{2, 0, 3, 1}}) {
      FrameSettings settings;
      settings.segment_order = order;
      const FrameImages other = renderOrFail(*renderer_, eye, settings);
      EXPECT_EQ(maxDifference(front_to_back.accumulation, other.accumulation), 0.0);
      EXPECT_EQ(front_to_back.output, other.output);
    }
  }
}

// Frustum culling leaves out only segments that add nothing to any pixel, and the others keep
// their order, so every pixel gets the same additions in the same order: bit-identical images
// (no tolerance), in both modes. The camera's principal point is moved off the image so that the
// grid's bands on one side fall outside it: the first such view that culls some segments but not
// all is used. The eye lies above the grid's x axis, so that the bands (rows of constant y) run
// along the image's x axis and moving the principal point along y hides whole bands.
TEST_F(VulkanTest, CullingLeavesTheImageBitIdentical) {
  createRenderer();
  ASSERT_TRUE(renderer_);
  ASSERT_TRUE(renderer_->loadScene(makeWavyGrid()).isOk());
  renderer::ViewCamera camera;
  bool found = false;
  const double centre = 0.5 * kSize, off = -0.2 * kSize, beyond = 1.2 * kSize;
  for (const auto& [cx, cy] :
       {std::pair{off, centre}, std::pair{centre, off}, std::pair{beyond, centre}, std::pair{centre, beyond}}) {
    camera = toViewCamera(cameraLookingAtOrigin({0.0, -0.5, 2.5}, kSize));
    camera.cx = cx, camera.cy = cy;
    FrameSettings probe;
    probe.readback = false;
    auto frame = renderer_->render(camera, probe);
    ASSERT_TRUE(frame.isOk()) << frame.status().toString();
    found = frame.value().segments_drawn > 0 && frame.value().segments_drawn < 4;
    if (found) break;
  }
  ASSERT_TRUE(found) << "no view of the grid culls some of its 4 segments but not all";
  expectCullingChangesNoPixel(*renderer_, camera, [](const FrameImages& culled, const FrameImages& unculled) {
    EXPECT_EQ(unculled.segments_drawn, 4u);
    EXPECT_GT(culled.segments_drawn, 0u) << "the camera should see part of the grid";
    EXPECT_LT(culled.segments_drawn, 4u) << "the camera should leave some segment outside";
    EXPECT_LT(culled.draws, unculled.draws);
    size_t covered = 0;  // the kept segments are drawn: not an empty image compared with an empty one
    for (size_t p = 3; p < culled.output.size(); p += 4) covered += culled.output[p] > 0;
    EXPECT_GT(covered, 0u);
  });
}

// Culling chunks inside a segment: a finer grid (1152 triangles, rows in order) as one segment,
// and a view with the principal point moved along y that keeps the segment but culls some of
// its chunks; the images stay bit-identical (same argument as above), in both modes.
TEST_F(VulkanTest, ChunkCullingLeavesTheImageBitIdentical) {
  createRenderer();
  ASSERT_TRUE(renderer_);
  WavyGridOptions options;
  options.quads = 24;
  options.segments = 1;           // one segment across the view: only chunks can be culled
  options.max_atlas_size = 4096;  // few enough atlases for the fused mode
  ASSERT_TRUE(renderer_->loadScene(makeWavyGrid(options)).isOk());
  renderer::ViewCamera camera;
  bool found = false;
  const double centre = 0.5 * kSize;
  for (double shift : {-0.2, -0.1, 0.0, 0.1, 0.2, 1.0, 1.1, 1.2}) {
    camera = toViewCamera(cameraLookingAtOrigin({0.0, -0.5, 2.5}, kSize));
    camera.cx = centre, camera.cy = shift * kSize;
    FrameSettings probe;
    probe.readback = false;
    auto frame = renderer_->render(camera, probe);
    ASSERT_TRUE(frame.isOk()) << frame.status().toString();
    found = frame.value().segments_drawn == 1 && frame.value().chunks_culled > 0;  // the segment kept
    if (found) break;
  }
  ASSERT_TRUE(found) << "no view culls chunks of the segments it draws";
  expectCullingChangesNoPixel(*renderer_, camera, [](const FrameImages& culled, const FrameImages& unculled) {
    EXPECT_GT(culled.chunks_culled, 0u);
    EXPECT_EQ(unculled.chunks_culled, 0u);
  });
}

// Clustering reorders the triangles within each draw, never the draws (renderer/cull_clusters.h).
// Term passes (depth EQUAL, no write) give each pixel one fragment per draw, from the one
// triangle whose depth the diffuse pass kept there, so its additions and their order stay the
// same. The diffuse and fused passes (LESS_OR_EQUAL, depth write) keep the nearest fragment,
// whatever the order, unless two triangles meet a pixel at exactly the same depth, which a mesh
// without overlapping coplanar faces does not have (shared edges go to one triangle by the
// rasteriser's top-left rule). So the images must be bit-identical to the converter's order,
// in both modes, culled and unculled, from four views of the wavy grid (two of them grazing).
TEST_F(VulkanTest, ClusteredTriangleOrderRendersTheConvertersImageBitIdentically) {
  createRenderer();
  ASSERT_TRUE(renderer_);
  WavyGridOptions options;
  options.quads = 24;  // 1152 triangles: lists longer than a chunk get reordered
  options.segments = 1;
  options.max_atlas_size = 4096;  // few enough atlases for the fused mode
  const LfmFile file = makeWavyGrid(options);
  const std::vector<RenderMode> modes = modesOf(*renderer_);
  const std::vector<std::array<double, 3>> eyes{{2.5, 1.0, 3.0}, {0.0, -0.5, 2.5}, {-2.0, 0.3, 0.4}, {0.2, 2.6, 0.25}};
  std::vector<FrameImages> converter;
  for (renderer::TriangleOrder order : {renderer::TriangleOrder::Converter, renderer::TriangleOrder::Clustered}) {
    renderer_->setTriangleOrder(order);
    ASSERT_TRUE(renderer_->loadScene(file).isOk());
    size_t i = 0;
    for (RenderMode mode : modes)
      for (const auto& eye : eyes)
        for (bool cull : {false, true}) {
          FrameSettings settings;
          settings.mode = mode;
          settings.cull_segments = cull;
          FrameImages frame = renderOrFail(*renderer_, eye, settings);
          if (order == renderer::TriangleOrder::Converter) {
            converter.push_back(std::move(frame));
            continue;
          }
          SCOPED_TRACE(std::string(mode == RenderMode::Fused ? "fused" : "multipass") + " case " + std::to_string(i) +
                       (cull ? " culled" : ""));
          EXPECT_EQ(maxDifference(frame.accumulation, converter[i].accumulation), 0.0);
          EXPECT_EQ(frame.output, converter[i].output);
          ++i;
        }
  }
  size_t covered = 0;  // not an empty image compared with an empty one
  for (size_t p = 3; p < converter.front().output.size(); p += 4) covered += converter.front().output[p] > 0;
  EXPECT_GT(covered, kSize * kSize / 10);
}

// Per-pass timestamps: one per pass, named in order; they bracket a part of the fenced submit,
// so their sum cannot exceed the wall clock around it (with the 1 % + 0.1 ms the baseline test
// below allows the frame's GPU time for the clocks' granularity); and they change no pixel.
TEST_F(VulkanTest, PassTimestampsNameEveryPassAndChangeNoPixel) {
  createRenderer();
  ASSERT_TRUE(renderer_);
  ASSERT_TRUE(renderer_->loadScene(makeWavyGrid()).isOk());
  if (renderer_->device().timestamp_valid_bits == 0) GTEST_SKIP() << "the queue has no timestamps";
  std::vector<std::pair<RenderMode, std::vector<std::string>>> cases{
      {RenderMode::MultiPass, {"diffuse", "term1", "term2", "term3", "resolve"}}};
  if (renderer_->device().capabilities.fused_mode) cases.push_back({RenderMode::Fused, {"fused", "resolve"}});
  for (const auto& [mode, names] : cases) {
    FrameSettings plain, timed;
    plain.mode = timed.mode = mode;
    timed.pass_timestamps = true;
    const FrameImages a = renderOrFail(*renderer_, {2.5, 1.0, 3.0}, plain);
    const FrameImages b = renderOrFail(*renderer_, {2.5, 1.0, 3.0}, timed);
    EXPECT_TRUE(a.gpu_passes.empty());
    ASSERT_EQ(b.gpu_passes.size(), names.size());
    double sum = 0;
    for (size_t i = 0; i < names.size(); ++i) {
      EXPECT_EQ(b.gpu_passes[i].name, names[i]);
      EXPECT_GE(b.gpu_passes[i].seconds, 0.0);
      sum += b.gpu_passes[i].seconds;
    }
    EXPECT_GT(sum, 0.0);
    EXPECT_LE(sum, b.seconds * 1.01 + 1e-4);
    EXPECT_EQ(maxDifference(a.accumulation, b.accumulation), 0.0);
    EXPECT_EQ(a.output, b.output);
  }
}

TEST(FrontToBack, SortsSegmentsByDistanceToTheirBoxes) {
  renderer::ViewCamera camera;
  camera.position = {0, 0, 10};
  const std::vector<Vec3> lo = {{0, 0, 0}, {0, 0, 5}, {0, 0, -5}, {0, 0, 8}};
  const std::vector<Vec3> hi = {{1, 1, 1}, {1, 1, 6}, {1, 1, -4}, {1, 1, 12}};  // the last contains the eye
  EXPECT_EQ(renderer::frontToBack(camera, lo, hi), (std::vector<uint32_t>{3, 1, 0, 2}));
}

TEST_F(VulkanTest, SegmentOrderMustBeAPermutation) {
  createRenderer();
  ASSERT_TRUE(renderer_);
  ASSERT_TRUE(renderer_->loadScene(makeWavyGrid()).isOk());
  FrameSettings settings;
  settings.segment_order = {0, 1, 1, 3};
  auto frame = renderer_->render(toViewCamera(cameraLookingAtOrigin({0, 0, 4}, 16)), settings);
  ASSERT_FALSE(frame.isOk());
  EXPECT_EQ(frame.status().code(), StatusCode::InvalidArgument);
}

// The fused pass sums in fp32 and rounds to fp16 once; the multi-pass mode rounds the diffuse
// layer, then each term's value as the blender takes it and each sum: 2K + 1 roundings. The
// difference is bounded by (2K + 2) half-ulps (2^-11 relative) of the largest partial sum, which
// stays below 1 in this scene, hence the magnitude max(|value|, 1/2).
TEST_F(VulkanTest, FusedAndMultiPassAgreeWithinHalfPrecisionRounding) {
  createRenderer();
  ASSERT_TRUE(renderer_);
  ASSERT_TRUE(renderer_->loadScene(makeWavyGrid()).isOk());
  for (uint32_t terms = 0; terms <= 3; ++terms) {
    FrameSettings multi, fused;
    multi.term_count = fused.term_count = terms;
    fused.mode = RenderMode::Fused;
    const FrameImages a = renderOrFail(*renderer_, {2.5, 1.0, 3.0}, multi);
    const FrameImages b = renderOrFail(*renderer_, {2.5, 1.0, 3.0}, fused);
    ASSERT_EQ(a.accumulation.size(), b.accumulation.size());
    for (size_t i = 0; i < a.accumulation.size(); ++i) {
      const double bound = (2 * terms + 2) * std::ldexp(std::max(std::abs(a.accumulation[i]), 0.5f), -11);
      ASSERT_LE(std::abs(a.accumulation[i] - b.accumulation[i]), bound) << "texel " << i << " terms " << terms;
    }
  }
}

// The same bound for the fused pass with direct bindings (a file with one atlas per term and kind).
TEST_F(VulkanTest, FusedDirectAndMultiPassAgreeWithinHalfPrecisionRounding) {
  createRenderer();
  ASSERT_TRUE(renderer_);
  WavyGridOptions options;
  options.max_atlas_size = 1024;
  ASSERT_TRUE(renderer_->loadScene(makeWavyGrid(options)).isOk());
  ASSERT_TRUE(renderer_->sceneFusedDirect());
  for (uint32_t terms = 0; terms <= 3; ++terms) {
    FrameSettings multi, fused;
    multi.term_count = fused.term_count = terms;
    fused.mode = RenderMode::Fused;
    const FrameImages a = renderOrFail(*renderer_, {-2.8, -1.5, 2.2}, multi);
    const FrameImages b = renderOrFail(*renderer_, {-2.8, -1.5, 2.2}, fused);
    ASSERT_EQ(a.accumulation.size(), b.accumulation.size());
    double covered = 0;
    for (size_t i = 0; i < a.accumulation.size(); ++i) {
      const double bound = (2 * terms + 2) * std::ldexp(std::max(std::abs(a.accumulation[i]), 0.5f), -11);
      ASSERT_LE(std::abs(a.accumulation[i] - b.accumulation[i]), bound) << "texel " << i << " terms " << terms;
      covered += (i % 4 == 3) ? b.accumulation[i] : 0.0;
    }
    EXPECT_GT(covered, 100.0) << "the grid should cover part of the view";
  }
}

// Draws of the multi-pass frame: diffuse per segment (one diffuse atlas here), then per term and
// segment one draw per atlas pair; the last term exists only on the first two segments.
TEST_F(VulkanTest, TermPassesSkipSegmentsWithFewerTerms) {
  createRenderer();
  ASSERT_TRUE(renderer_);
  WavyGridOptions options;
  options.max_atlas_size = 4096;  // one atlas per kind: one pair per term
  ASSERT_TRUE(renderer_->loadScene(makeWavyGrid(options)).isOk());
  const uint32_t expected_draws[] = {4, 8, 12, 14};  // + 1 resolve below
  for (uint32_t terms = 0; terms <= 3; ++terms) {
    FrameSettings settings;
    settings.term_count = terms;
    settings.readback = false;
    EXPECT_EQ(renderOrFail(*renderer_, {0, 0, 4}, settings).draws, expected_draws[terms] + 1) << terms;
  }
  FrameSettings fused;
  fused.mode = RenderMode::Fused;
  fused.readback = false;
  EXPECT_EQ(renderOrFail(*renderer_, {0, 0, 4}, fused).draws, 4u + 1u);
}

// A PCA term subtracts light where surface × view is negative: with one term, many pixels are
// darker than the diffuse layer alone, and there the GPU still matches the CPU decoder.
TEST_F(VulkanTest, NegativeTermContributionsSubtract) {
  createRenderer();
  ASSERT_TRUE(renderer_);
  const LfmFile file = makeWavyGrid();
  auto decoder = ReferenceDecoder::create(file);
  ASSERT_TRUE(decoder.isOk());
  ASSERT_TRUE(renderer_->loadScene(file).isOk());
  const std::array<double, 3> eye{-2.0, 1.5, 2.5};
  FrameSettings diffuse_only, one_term;
  diffuse_only.term_count = 0;
  one_term.term_count = 1;
  const FrameImages base = renderOrFail(*renderer_, eye, diffuse_only);
  const FrameImages with_term = renderOrFail(*renderer_, eye, one_term);
  auto reference = renderReferenceView(decoder.value(), cameraLookingAtOrigin(eye, kSize), 1);
  ASSERT_TRUE(reference.isOk());
  uint32_t covered = 0, darker = 0;
  double worst = 0;
  for (size_t p = 0; p < base.accumulation.size(); p += 4) {
    if (!(base.accumulation[p + 3] > 0.5f) || !(reference.value().rgba[p + 3] > 0.5f)) continue;
    ++covered;
    bool pixel_darker = false;
    for (int c = 0; c < 3; ++c) {
      pixel_darker = pixel_darker || with_term.accumulation[p + c] < base.accumulation[p + c] - 0.02f;
      worst = std::max(worst, double(std::abs(with_term.accumulation[p + c] - reference.value().rgba[p + c])));
    }
    if (pixel_darker) ++darker;
  }
  EXPECT_GT(darker, covered / 10) << "the test scene should have negative contributions";
  EXPECT_LT(worst, 0.01) << "linear error on covered pixels (edges included)";
}

// Resolve: output = sRGB(exposure × accumulation), rounded to 8 bits by the attachment; the
// conversion hardware may differ from the exact curve by a fraction of a step (Vulkan allows
// up to about 0.6 steps in the sRGB encoding), so ≤ 1 step. Every pixel is checked, so the
// pixels outside the scene's projected box (cleared, not shaded) are too; the second eye is
// inside the grid's box, where the resolve covers the whole frame.
TEST_F(VulkanTest, ResolveAppliesExposureAndSrgb) {
  createRenderer();
  ASSERT_TRUE(renderer_);
  ASSERT_TRUE(renderer_->loadScene(makeWavyGrid()).isOk());
  FrameSettings settings;
  settings.exposure = 1.7f;
  for (const auto& eye : {std::array<double, 3>{1.0, -2.0, 3.0}, std::array<double, 3>{0.9, 0.9, 0.1}}) {
    const FrameImages frame = renderOrFail(*renderer_, eye, settings);
    uint32_t checked = 0, covered = 0;
    for (size_t p = 0; p < frame.accumulation.size(); p += 4) {
      for (int c = 0; c < 3; ++c) {
        const float linear = std::clamp(frame.accumulation[p + c] * 1.7f, 0.0f, 1.0f);
        const double expected = linearToSrgb(linear) * 255.0;
        ASSERT_LE(std::abs(double(frame.output[p + c]) - expected), 1.0) << "pixel " << p / 4;
      }
      ASSERT_EQ(frame.output[p + 3], frame.accumulation[p + 3] > 0.5f ? 255 : 0);
      ++checked;
      covered += frame.accumulation[p + 3] > 0.5f;
    }
    EXPECT_EQ(checked, kSize * kSize);
    EXPECT_GT(covered, kSize * kSize / 10) << eye[0] << "," << eye[1] << "," << eye[2];
  }
}

// The benchmark's fixed cost: draw_scene = false clears and resolves only, so nothing is
// covered; and where the queue has timestamps the GPU time is positive and cannot exceed the
// wall clock around the fenced submit that contains it.
TEST_F(VulkanTest, BaselineFrameDrawsNothingAndGpuTimeIsBounded) {
  createRenderer();
  ASSERT_TRUE(renderer_);
  ASSERT_TRUE(renderer_->loadScene(makeWavyGrid()).isOk());
  FrameSettings baseline;
  baseline.draw_scene = false;
  const FrameImages empty = renderOrFail(*renderer_, {2.5, 1.0, 3.0}, baseline);
  EXPECT_EQ(empty.draws, 1u) << "the resolve only";
  EXPECT_TRUE(std::all_of(empty.accumulation.begin(), empty.accumulation.end(), [](float v) { return v == 0.0f; }));
  const FrameImages full = renderOrFail(*renderer_, {2.5, 1.0, 3.0}, {});
  EXPECT_GT(full.draws, 1u);
  if (renderer_->device().timestamp_valid_bits == 0) GTEST_SKIP() << "the queue has no timestamps";
  for (const FrameImages* frame : {&empty, &full}) {
    EXPECT_GT(frame->gpu_seconds, 0.0);
    EXPECT_LE(frame->gpu_seconds, frame->seconds * 1.01 + 1e-4);
  }
}

// The separate run with synchronisation validation: a few frames, a resize and a scene
// reload raise no hazard.
TEST_F(VulkanTest, SynchronizationValidationIsClean) {
  createRenderer(/*synchronization_validation=*/true);
  ASSERT_TRUE(renderer_);
  ASSERT_TRUE(renderer_->loadScene(makeWavyGrid()).isOk());
  renderOrFail(*renderer_, {2.5, 1.0, 3.0}, {});
  renderOrFail(*renderer_, {2.5, 1.0, 3.0}, {});
  FrameSettings fused;
  fused.mode = RenderMode::Fused;
  renderOrFail(*renderer_, {-1.0, 2.0, 3.0}, fused, 64);
  FrameSettings timed;  // timestamps between passes, and a new pool for more passes after the reload
  timed.pass_timestamps = true;
  timed.term_count = 1;
  renderOrFail(*renderer_, {2.5, 1.0, 3.0}, timed);
  ASSERT_TRUE(renderer_->loadScene(toRgba8Atlases(makeWavyGrid())).isOk());
  timed.term_count = 3;
  renderOrFail(*renderer_, {-1.0, 2.0, 3.0}, timed, 64);
  renderOrFail(*renderer_, {-1.0, 2.0, 3.0}, {}, 64);
}

// A fence wait that cannot finish in time ends with Timeout, not a hang, and the renderer can
// still be destroyed cleanly (its destructor waits for the device).
TEST_F(VulkanTest, FenceWaitHasAFiniteTimeout) {
  renderer::RendererOptions options;
  options.instance.validation = true;
  options.instance.messages = &messages_;
  auto created = renderer::Renderer::create(options);
  ASSERT_TRUE(created.isOk()) << created.status().toString();
  renderer_ = std::move(created).value();
  ASSERT_TRUE(renderer_->loadScene(makeWavyGrid()).isOk());
  renderer_->setFenceTimeoutForTesting(0);
  auto frame = renderer_->render(toViewCamera(cameraLookingAtOrigin({0, 0, 4}, 512)), {});
  if (frame.isOk()) GTEST_SKIP() << "the device finished a 512² frame before a zero-length wait returned";
  EXPECT_EQ(frame.status().code(), StatusCode::Timeout) << frame.status().toString();
  EXPECT_EQ(exitCodeFor(frame.status()), 14);
}

// Native BC1 sampling and decoding to RGBA8 at upload must render alike (the reference decoder
// does not read BC1, so this is the check of both paths). Both decode the same 5:6:5 endpoints, but
// the device may interpolate the palette's middle entries at higher precision than the CPU's
// rounded 8 bits and round its own way: up to one 8-bit step (1/255) of a texel. That step is
// scaled by the tile's decode scale (its value range: ≤ ~0.8 here, the view maps' ±0.4) and
// multiplied by the other factor (the surface maps' hat-weighted values sum to ≤ ~0.8 over the
// corners): ≤ ~2.5e-3 per term, and the diffuse layer's share is smaller, so ≤ 2/255 for 3
// terms. Measured with lfmconvert's encoder (which uses the 3-colour mode too): 5.4e-3.
TEST_F(VulkanTest, Bc1NativeAndDecodedUploadsRenderAlike) {
  createRenderer();
  ASSERT_TRUE(renderer_);
  if (!renderer_->device().capabilities.bc1_sampling) GTEST_SKIP() << "device cannot sample BC1";
  WavyGridOptions options;  // BC1 tiles must be multiples of 4 texels: S + 2g = 8, N + 2g = 12
  options.surface_resolution = 6;
  options.view_resolution = 10;
  auto bc1 = toBc1Atlases(makeWavyGrid(options));
  ASSERT_TRUE(bc1.isOk()) << bc1.status().toString();
  const LfmFile& file = bc1.value();
  ASSERT_TRUE(std::any_of(file.atlases.begin(), file.atlases.end(),
                          [](const Atlas& a) { return a.format == TexelFormat::Bc1Rgb; }));
  renderer_->setBc1Upload(renderer::Bc1Upload::Native);
  const Status loaded = renderer_->loadScene(file);
  ASSERT_TRUE(loaded.isOk()) << loaded.toString();
  const FrameImages native = renderOrFail(*renderer_, {2.5, 1.0, 3.0}, {}, 64);
  renderer_->setBc1Upload(renderer::Bc1Upload::DecodeToRgba8);
  ASSERT_TRUE(renderer_->loadScene(file).isOk());
  const FrameImages decoded = renderOrFail(*renderer_, {2.5, 1.0, 3.0}, {}, 64);
  uint32_t covered = 0;
  for (size_t p = 3; p < native.accumulation.size(); p += 4) covered += native.accumulation[p] > 0.5f;
  EXPECT_GT(covered, 200u);
  const double difference = maxDifference(native.accumulation, decoded.accumulation);
  std::printf("BC1 native vs decoded on upload: max linear difference %.2e\n", difference);
  EXPECT_LE(difference, 2.0 / 255.0);
}

// Largest difference between horizontally or vertically adjacent pixels, both on the object with
// their whole 3 × 3 neighbourhood (so silhouettes do not count).
double largestStep(const FrameImages& frame) {
  auto covered = [&](int x, int y) {
    return x >= 0 && y >= 0 && x < int(frame.width) && y < int(frame.height) &&
           frame.accumulation[(size_t(y) * frame.width + size_t(x)) * 4 + 3] > 0.5f;
  };
  auto interior = [&](int x, int y) {
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx)
        if (!covered(x + dx, y + dy)) return false;
    return true;
  };
  double worst = 0;
  for (int y = 0; y + 1 < int(frame.height); ++y)
    for (int x = 0; x + 1 < int(frame.width); ++x) {
      if (!interior(x, y)) continue;
      const float* p = &frame.accumulation[(size_t(y) * frame.width + size_t(x)) * 4];
      for (const auto& [nx, ny] : {std::pair{x + 1, y}, std::pair{x, y + 1}}) {
        if (!interior(nx, ny)) continue;
        const float* q = &frame.accumulation[(size_t(ny) * frame.width + size_t(nx)) * 4];
        for (int c = 0; c < 3; ++c) worst = std::max(worst, double(std::abs(p[c] - q[c])));
      }
    }
  return worst;
}

// Seams (§4.4.1): the maps are continuous across shared edges (vertex-centred partitioning and
// the hypotenuse extrapolation), so the rendered smooth surface has no step at triangle edges:
// adjacent pixels differ only by the image's gradient (≤ ~0.01 per pixel here). The control
// case proves the measure sees a seam: one triangle's diffuse tile raised by 0.1 (a per-tile
// bias) makes a step of about that size.
TEST_F(VulkanTest, SmoothSurfaceShowsNoSeamsAcrossTriangleEdges) {
  createRenderer();
  ASSERT_TRUE(renderer_);
  LfmFile file = makeWavyGrid();
  ASSERT_TRUE(renderer_->loadScene(file).isOk());
  for (uint32_t terms : {0u, 2u}) {  // the third term covers half the grid: a seam by design
    FrameSettings settings;
    settings.term_count = terms;
    const double step = largestStep(renderOrFail(*renderer_, {0.3, -0.4, 3.5}, settings, 128));
    std::printf("largest adjacent-pixel step, %u terms: %.4f\n", terms, step);
    EXPECT_LT(step, 0.03) << terms << " terms";
  }
  Atlas& diffuse = file.atlases[file.diffuse[30].atlas];
  diffuse.tile_scale_bias.assign(diffuse.tile_count, ScaleBias{});
  for (float& b : diffuse.tile_scale_bias[file.diffuse[30].tile].bias) b = 0.1f;
  ASSERT_TRUE(renderer_->loadScene(file).isOk());
  FrameSettings diffuse_only;
  diffuse_only.term_count = 0;
  const double seam = largestStep(renderOrFail(*renderer_, {0.3, -0.4, 3.5}, diffuse_only, 128));
  std::printf("with an injected 0.1 seam: %.4f\n", seam);
  EXPECT_GT(seam, 0.07);
}

TEST(VkStatus, RenderFailureExitCodesAreDistinct) {
  std::vector<int> codes;
  for (StatusCode code : {StatusCode::Ok, StatusCode::InvalidData, StatusCode::NoDevice, StatusCode::MissingFeature,
                          StatusCode::OutOfMemory, StatusCode::DeviceLost, StatusCode::Timeout, StatusCode::Internal})
    codes.push_back(exitCodeFor(Status(code, "x")));
  std::vector<int> sorted = codes;
  std::sort(sorted.begin(), sorted.end());
  EXPECT_EQ(std::adjacent_find(sorted.begin(), sorted.end()), sorted.end());
  EXPECT_EQ(renderer::statusFromVk(VK_ERROR_DEVICE_LOST, "x").code(), StatusCode::DeviceLost);
  EXPECT_EQ(renderer::statusFromVk(VK_ERROR_OUT_OF_DEVICE_MEMORY, "x").code(), StatusCode::OutOfMemory);
  EXPECT_EQ(renderer::statusFromVk(VK_TIMEOUT, "x").code(), StatusCode::Timeout);
}

}  // namespace
}  // namespace lfm::render_testing
