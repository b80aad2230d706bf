// Terms by need in the renderer (FrameSettings::term_lod, renderer/term_lod.h), under the
// validation layer: off is the frame as before; on, a distant object draws fewer terms and stays
// close to the full render.
#include <gtest/gtest.h>

#include <vector>

#include "offline/capture/image.h"
#include "offline/capture/image_error.h"
#include "renderer/render_test_scenes.h"
#include "renderer/renderer.h"
#include "renderer/vulkan_test_env.h"

namespace lfm::render_testing {
namespace {

using renderer::FrameImages;
using renderer::FrameSettings;
using renderer::RenderMode;

constexpr uint32_t kSize = 128;

// The camera of cameraLookingAtOrigin(eye) moved `scale` times as far along its own view axis,
// focal length kept: the grid shrinks by about 1 / scale on the image.
renderer::ViewCamera cameraAt(const std::array<double, 3>& eye, double scale) {
  renderer::ViewCamera camera = toViewCamera(cameraLookingAtOrigin(eye, kSize));
  for (int i = 0; i < 3; ++i) camera.position[size_t(i)] = eye[size_t(i)] * scale;
  return camera;
}

FrameImages renderOrFail(renderer::Renderer& r, const renderer::ViewCamera& camera, const FrameSettings& settings) {
  auto frame = r.render(camera, settings);
  EXPECT_TRUE(frame.isOk()) << frame.status().toString();
  return frame.isOk() ? std::move(frame).value() : FrameImages{};
}

// PSNR of `lod` against `full` over the pixels `full` covers (its alpha), in 8-bit sRGB.
double psnrAgainstFull(const FrameImages& lod, const FrameImages& full) {
  auto sums =
      foregroundError(Rgba8Image{lod.width, lod.height, lod.output}, Rgba8Image{full.width, full.height, full.output});
  EXPECT_TRUE(sums.isOk()) << sums.status().toString();
  return sums.isOk() ? psnrDb(sums.value()) : 0.0;
}

// Off is the default. On with a threshold of 0 keeps every term of the grid (none has zero
// maps), so each segment draws its stored count through the per-segment path (term passes
// checking FramePlan::segment_terms, the fused pass rebinding per segment): the images are
// bit-identical to LOD off, accumulation included, in every mode.
TEST_F(VulkanTest, TermLodOffIsTheDefaultAndKeepingEveryTermChangesNoPixel) {
  EXPECT_FALSE(FrameSettings{}.term_lod);
  createRenderer();
  ASSERT_TRUE(renderer_);
  ASSERT_TRUE(renderer_->loadScene(makeWavyGrid()).isOk());
  const renderer::ViewCamera camera = cameraAt({2.5, 1.0, 3.0}, 1.0);
  for (RenderMode mode : modesOf(*renderer_)) {
    SCOPED_TRACE(mode == RenderMode::Fused ? "fused" : "multipass");
    FrameSettings off, on;
    off.mode = on.mode = mode;
    on.term_lod = true;
    on.term_lod_limits = {0.0, 0.0};
    const FrameImages a = renderOrFail(*renderer_, camera, off);
    const FrameImages b = renderOrFail(*renderer_, camera, on);
    EXPECT_EQ(a.accumulation, b.accumulation);
    EXPECT_EQ(a.output, b.output);
    EXPECT_EQ(a.draws, b.draws);
    EXPECT_EQ(b.segments_reduced, 0u);
    EXPECT_EQ(a.mean_terms_drawn, b.mean_terms_drawn);
    EXPECT_GT(a.mean_terms_drawn, 2.0);  // 3 terms, the last on half of the triangles
  }
}

// The wavy grid with its last term's view maps scaled by 1/100 (a fraction of an 8-bit level per
// pixel, as a PCA file's trailing terms are). Moving the eye out until the rule (default limits, scaled to the frame)
// reduces some segment, ×1.5 steps: fewer terms and draws than the full render, and within 40 dB PSNR of it over the
// covered pixels. Why 40 dB: the per-pixel limit (1 level) lets no pixel move by more than about a level, which is 48
// dB; the amplitudes are estimates (term_stats.h), so the bound leaves them a factor 2.5. Dropping a term of the grid's
// full strength, as a wrong rule would, costs ≈ 25 dB.
TEST_F(VulkanTest, TermLodAtADistanceDrawsFewerTermsAndStaysCloseToTheFullRender) {
  createRenderer();
  ASSERT_TRUE(renderer_);
  ASSERT_TRUE(renderer_->loadScene(withWeakLastTerm(makeWavyGrid(), 0.01f)).isOk());
  for (RenderMode mode : modesOf(*renderer_)) {
    SCOPED_TRACE(mode == RenderMode::Fused ? "fused" : "multipass");
    FrameSettings full, lod;
    full.mode = lod.mode = mode;
    lod.term_lod = true;
    // The default size limit is meant for 1024 × 768 frames; this one is 1/48 of that, so are its
    // segments' boxes, and the limit is scaled likewise (the per-pixel one stays).
    lod.term_lod_limits.pixel_steps *= double(kSize) * kSize / (1024.0 * 768.0);
    double scale = 1.0;
    FrameImages reduced;
    for (; scale < 64; scale *= 1.5) {
      reduced = renderOrFail(*renderer_, cameraAt({2.5, 1.0, 3.0}, scale), lod);
      if (reduced.segments_reduced > 0) break;
    }
    ASSERT_LT(scale, 64) << "no distance reduced any segment";
    EXPECT_GT(scale, 1.0) << "the framed grid should keep every term";
    const FrameImages whole = renderOrFail(*renderer_, cameraAt({2.5, 1.0, 3.0}, scale), full);
    EXPECT_LT(reduced.mean_terms_drawn, whole.mean_terms_drawn);
    EXPECT_EQ(whole.segments_reduced, 0u);
    if (mode == RenderMode::MultiPass) {
      EXPECT_LT(reduced.draws, whole.draws);  // term passes skip the reduced segments
    }
    size_t covered = 0;
    for (size_t p = 3; p < whole.output.size(); p += 4) covered += whole.output[p] > 0;
    EXPECT_GT(covered, 50u) << "the grid should still cover part of the view";
    const double psnr = psnrAgainstFull(reduced, whole);
    std::printf("scale %.2f: %.2f of %.2f terms per segment, %u segments reduced, %.2f dB against the full render\n",
                scale, reduced.mean_terms_drawn, whole.mean_terms_drawn, reduced.segments_reduced, psnr);
    EXPECT_GE(psnr, 40.0);
    // Farther still, never more terms.
    const FrameImages farther = renderOrFail(*renderer_, cameraAt({2.5, 1.0, 3.0}, scale * 4), lod);
    EXPECT_LE(farther.mean_terms_drawn, reduced.mean_terms_drawn);
  }
}

}  // namespace
}  // namespace lfm::render_testing
