// A .lfm made by the converter (convertCapture, the library behind lfmconvert) from a generated
// capture, rendered on the device in both modes at every term count: against the CPU decoder of
// the same file, and against the generator's ground-truth test images.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "offline/capture/cameras_nerf.h"
#include "offline/capture/capture_views.h"
#include "offline/capture/mesh_loader.h"
#include "offline/convert/convert.h"
#include "offline/decode/reference_decoder.h"
#include "offline/decode/reference_render.h"
#include "offline/synth/synth_dataset.h"
#include "offline/synth/synth_scenes.h"
#include "renderer/render_compare.h"
#include "renderer/render_test_scenes.h"
#include "renderer/vulkan_test_env.h"

namespace lfm::render_testing {
namespace {

namespace fs = std::filesystem;
using renderer::FrameImages;
using renderer::FrameSettings;
using renderer::RenderMode;

struct ConvertedCapture {
  LfmFile file;
  std::vector<CaptureView> test;
};

// The glossy torus at low detail: 32 training and 3 test views at 64², converted with K = 2.
// Made once per test binary.
const ConvertedCapture& convertedCapture() {
  static const ConvertedCapture capture = [] {
    ConvertedCapture c;
    const fs::path dir = fs::path(::testing::TempDir()) / ("lfm_render_capture_" + std::to_string(::getpid()));
    SceneDetail detail;
    detail.segments = 24;
    detail.rings = 12;
    SynthDatasetOptions options;
    options.train_views = 32;
    options.test_views = 3;
    options.width = options.height = 64;
    options.samples_per_pixel = 2;
    options.quiet = true;
    auto written = writeSynthDatasetForScene(dir.string(), makeTorusScene(detail), options);
    EXPECT_TRUE(written.isOk()) << written.status().toString();
    auto mesh = loadMesh((dir / "mesh.glb").string());
    EXPECT_TRUE(mesh.isOk()) << mesh.status().toString();
    std::vector<CaptureView> train;
    for (const char* split : {"train", "test"}) {
      auto frames = loadNerfTransforms((dir / (std::string("transforms_") + split + ".json")).string());
      EXPECT_TRUE(frames.isOk()) << frames.status().toString();
      auto views = loadCaptureViews(frames.value(), {}, nullptr);
      EXPECT_TRUE(views.isOk()) << views.status().toString();
      (std::string(split) == "train" ? train : c.test) = views.value();
    }
    fs::remove_all(dir);
    ConvertOptions convert;
    convert.max_terms = 2;
    convert.max_error = 0;
    convert.min_term_gain = 0;
    convert.view_resolution = 16;
    convert.threads = 2;
    auto file = convertCapture(mesh.value(), train, convert, nullptr);
    EXPECT_TRUE(file.isOk()) << file.status().toString();
    if (file.isOk()) c.file = std::move(file).value();
    return c;
  }();
  return capture;
}

// PSNR over the ground truth's foreground, sRGB-encoded [0, 1] values (as convert_test measures).
double groundTruthPsnr(const FrameImages& frame, const Image& truth) {
  double sum = 0;
  size_t count = 0;
  for (size_t p = 0; p < truth.rgba.size(); p += 4) {
    if (!(truth.rgba[p + 3] > 0.5f)) continue;
    for (int c = 0; c < 3; ++c) {
      const double a = linearToSrgb(std::clamp(frame.accumulation[p + c], 0.0f, 1.0f));
      const double b = linearToSrgb(std::clamp(truth.rgba[p + c], 0.0f, 1.0f));
      sum += (a - b) * (a - b);
    }
    ++count;
  }
  return 10 * std::log10(1.0 / (sum / (3.0 * double(count))));
}

// The test views' cameras at twice their resolution, so the comparison has more pixels.
Camera doubled(Camera camera) {
  CameraIntrinsics& k = camera.intrinsics;
  k.width *= 2, k.height *= 2, k.fx *= 2, k.fy *= 2, k.cx *= 2, k.cy *= 2;
  return camera;
}

// Tolerance as in renderer_test (PSNR ≥ 45 dB on interior pixels). The torus occludes itself, so
// "interior" pixels include occlusion boundaries where the rasteriser and the ray tracer may see
// different surfaces; the max-error bound is therefore not applied here, only PSNR, which a
// handful of such pixels cannot pull below 45 dB, while an addressing error (a wrong frame, a
// half-texel shift) shows on every pixel of the object. Measured: ≥ 70 dB.
TEST_F(VulkanTest, ConvertedCaptureMatchesReferenceDecoderInBothModes) {
  const ConvertedCapture& capture = convertedCapture();
  ASSERT_FALSE(capture.file.terms.empty());
  createRenderer();
  ASSERT_TRUE(renderer_);
  ASSERT_TRUE(renderer_->loadScene(capture.file).isOk());
  auto decoder = ReferenceDecoder::create(capture.file);
  ASSERT_TRUE(decoder.isOk()) << decoder.status().toString();
  double worst = 1e9;
  for (const CaptureView& view : capture.test) {
    const Camera camera = doubled(view.camera);
    for (uint32_t terms = 0; terms <= capture.file.terms.size(); ++terms) {
      auto reference = renderReferenceView(decoder.value(), camera, terms);
      ASSERT_TRUE(reference.isOk());
      for (RenderMode mode : {RenderMode::MultiPass, RenderMode::Fused}) {
        FrameSettings settings;
        settings.mode = mode;
        settings.term_count = terms;
        auto frame = renderer_->render(toViewCamera(camera), settings);
        ASSERT_TRUE(frame.isOk()) << frame.status().toString();
        const FrameComparison c = compareWithReference(frame.value(), reference.value());
        EXPECT_GT(c.interior_pixels, 1000u);
        EXPECT_GE(c.psnr_db, 45.0) << "terms " << terms << (mode == RenderMode::Fused ? " fused" : " multi-pass");
        worst = std::min(worst, c.psnr_db);
      }
    }
  }
  std::printf("converted torus: worst PSNR against the CPU decoder %.2f dB\n", worst);
}

// Values that differ (all of them when the sizes do), so a failure prints a count, not images.
template <typename T>
size_t differing(const std::vector<T>& a, const std::vector<T>& b) {
  if (a.size() != b.size()) return std::max(a.size(), b.size());
  size_t count = 0;
  for (size_t i = 0; i < a.size(); ++i) count += !(a[i] == b[i]);
  return count;
}

// The converter's own triangle order against the clustered one (what loadScene uses): a torus
// occludes itself, so the diffuse and fused passes meet several fragments per pixel, and the
// nearest must win in either order (frame_test's
// ClusteredTriangleOrderRendersTheConvertersImageBitIdentically gives the argument). Bit-identical
// accumulation and output, both modes, every term count, culled as by default.
TEST_F(VulkanTest, ConvertedCaptureRendersBitIdenticallyInClusteredOrder) {
  const ConvertedCapture& capture = convertedCapture();
  ASSERT_FALSE(capture.file.terms.empty());
  createRenderer();
  ASSERT_TRUE(renderer_);
  std::vector<FrameImages> converter;
  for (renderer::TriangleOrder order : {renderer::TriangleOrder::Converter, renderer::TriangleOrder::Clustered}) {
    renderer_->setTriangleOrder(order);
    ASSERT_TRUE(renderer_->loadScene(capture.file).isOk());
    size_t i = 0;
    for (const CaptureView& view : capture.test)
      for (uint32_t terms = 0; terms <= capture.file.terms.size(); ++terms)
        for (RenderMode mode : {RenderMode::MultiPass, RenderMode::Fused}) {
          FrameSettings settings;
          settings.mode = mode;
          settings.term_count = terms;
          auto frame = renderer_->render(toViewCamera(doubled(view.camera)), settings);
          ASSERT_TRUE(frame.isOk()) << frame.status().toString();
          if (order == renderer::TriangleOrder::Converter) {
            converter.push_back(std::move(frame).value());
            continue;
          }
          SCOPED_TRACE("case " + std::to_string(i) + (mode == RenderMode::Fused ? " fused" : " multi-pass"));
          EXPECT_EQ(differing(frame.value().accumulation, converter[i].accumulation), 0u);
          EXPECT_EQ(differing(frame.value().output, converter[i].output), 0u);
          ++i;
        }
  }
}

// Novel views: PSNR against the generator's ground truth does not fall from 0 to K terms
// (0.1 dB: the noise of three 64² images, as in convert_test). The level itself is low (~15 dB
// measured, the CPU decoder's too): a mirror-like torus from 32 sparse views at N = 16.
TEST_F(VulkanTest, ConvertedCaptureGroundTruthPsnrDoesNotFallWithTerms) {
  const ConvertedCapture& capture = convertedCapture();
  ASSERT_FALSE(capture.file.terms.empty());
  createRenderer();
  ASSERT_TRUE(renderer_);
  ASSERT_TRUE(renderer_->loadScene(capture.file).isOk());
  std::vector<double> mean(capture.file.terms.size() + 1, 0.0);
  for (uint32_t terms = 0; terms < mean.size(); ++terms) {
    for (const CaptureView& view : capture.test) {
      FrameSettings settings;
      settings.term_count = terms;
      auto frame = renderer_->render(toViewCamera(view.camera), settings);
      ASSERT_TRUE(frame.isOk()) << frame.status().toString();
      mean[terms] += groundTruthPsnr(frame.value(), view.image) / double(capture.test.size());
    }
  }
  std::printf("converted torus, test views vs ground truth:");
  for (size_t k = 0; k < mean.size(); ++k) std::printf(" %zu terms %.2f dB", k, mean[k]);
  std::printf("\n");
  EXPECT_GE(mean.back(), mean.front() - 0.1);
}

}  // namespace
}  // namespace lfm::render_testing
