// Terms by need (renderer/term_lod.h, term_stats.h): the rule on its own, without Vulkan.
#include "renderer/term_lod.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "renderer/render_test_scenes.h"
#include "renderer/scene_tables.h"
#include "renderer/term_stats.h"

namespace lfm::renderer {
namespace {

constexpr uint32_t kWidth = 1024, kHeight = 768;
// The rule's behaviour does not depend on the defaults: these tests fix their own limits, the
// size-dependent one alone unless a test is about the per-pixel one.
TermLodLimits areaOnly(double pixel_steps) { return {pixel_steps, INFINITY}; }
const TermLodLimits kLimits = areaOnly(64);

// At the origin looking down +z (OpenCV axes: identity rotation), 60° horizontal field of view.
ViewCamera forwardCamera() {
  ViewCamera c;
  c.width = kWidth, c.height = kHeight;
  c.fx = c.fy = 0.5 * kWidth / std::tan(M_PI / 6);
  c.cx = 0.5 * kWidth, c.cy = 0.5 * kHeight;
  return c;
}

// A cube of side 2 · half centred on the view axis at distance z.
double cubePixels(double z, double half = 1) {
  return projectedBoxPixels(forwardCamera(), {float(-half), float(-half), float(z - half)},
                            {float(half), float(half), float(z + half)});
}

// Decreasing terms, as PCA's are: 0.1, 0.02, 0.005 linear per pixel on a mid-grey diffuse layer.
SegmentTermStats pcaLike() { return {0.2f, {0.1f, 0.02f, 0.005f}}; }

TEST(TermLod, ProjectedPixelsOfABoxAreItsProjectedRectangle) {
  // The nearest face (z − 1) bounds the rectangle: 2 fx / (z − 1) pixels a side.
  const double f = forwardCamera().fx;
  EXPECT_NEAR(cubePixels(20), std::pow(2 * f / 19, 2), 1e-6 * std::pow(2 * f / 19, 2));
  // Clipped to the image: a box wider than the view covers at most all of it.
  EXPECT_DOUBLE_EQ(projectedBoxPixels(forwardCamera(), {-100, -100, 4}, {100, 100, 6}), double(kWidth) * kHeight);
  // A box wholly beside the view covers nothing.
  EXPECT_EQ(projectedBoxPixels(forwardCamera(), {1000, -1, 9}, {1002, 1, 11}), 0.0);
}

TEST(TermLod, NearOrLargeSegmentsKeepEveryTermDistantOrTinyOnesDropTheirTail) {
  const SegmentTermStats stats = pcaLike();
  EXPECT_EQ(termLodCount(stats, 3, cubePixels(3), 1.0, kLimits), 3u);
  EXPECT_EQ(termLodCount(stats, 3, cubePixels(1e4), 1.0, kLimits), 0u);
  const uint32_t mid = termLodCount(stats, 3, cubePixels(300), 1.0, kLimits);
  EXPECT_LT(mid, 3u);  // some distance in between drops the weakest term but not the strongest
  EXPECT_GT(mid, 0u);
  // A tiny segment near the eye drops terms as a distant one of the same projected size does.
  EXPECT_EQ(termLodCount(stats, 3, cubePixels(3, 0.01), 1.0, kLimits),
            termLodCount(stats, 3, cubePixels(300, 1.0), 1.0, kLimits));
}

TEST(TermLod, TermsDrawnNeverGrowWithDistanceNorWithTheThreshold) {
  const SegmentTermStats stats = pcaLike();
  uint32_t previous = 3;
  bool dropped = false;
  for (double z = 2.5; z < 2e4; z *= 1.1) {
    const uint32_t n = termLodCount(stats, 3, cubePixels(z), 1.0, kLimits);
    EXPECT_LE(n, previous) << "at distance " << z;
    dropped = dropped || n < 3;
    previous = n;
  }
  EXPECT_TRUE(dropped);
  EXPECT_EQ(previous, 0u);
  previous = 0;
  for (double threshold = 1e6; threshold > 1e-3; threshold /= 2) {
    const uint32_t n = termLodCount(stats, 3, cubePixels(100), 1.0, areaOnly(threshold));
    EXPECT_GE(n, previous) << "threshold " << threshold;
    previous = n;
  }
  EXPECT_EQ(previous, 3u);
}

TEST(TermLod, BoxReachingTheEyePlaneKeepsEveryTerm) {
  // Its corners behind the eye have no projection: the segment may fill the view.
  EXPECT_TRUE(std::isinf(cubePixels(0.5)));
  EXPECT_EQ(termLodCount(pcaLike(), 3, cubePixels(0.5), 1.0, kLimits), 3u);
  // Even with an infinite threshold, which otherwise drops everything.
  EXPECT_EQ(termLodCount(pcaLike(), 3, cubePixels(0.5), 1.0, areaOnly(INFINITY)), 3u);
  EXPECT_EQ(termLodCount(pcaLike(), 3, cubePixels(3), 1.0, areaOnly(INFINITY)), 0u);
}

TEST(TermLod, ZeroAmplitudeTermsAreDroppedWhateverTheSize) {
  const double full = double(kWidth) * kHeight;
  EXPECT_EQ(termLodCount({0.2f, {0.1f, 0.0f, 0.0f}}, 3, full, 1.0, kLimits), 1u);
  EXPECT_EQ(termLodCount({0.2f, {0.0f, 0.0f, 0.0f}}, 3, full, 1.0, areaOnly(0.0)),
            0u);  // adds nothing: no error at all
  // A zero term before a visible one stays: only a tail is dropped.
  EXPECT_EQ(termLodCount({0.2f, {0.1f, 0.0f, 0.1f}}, 3, full, 1.0, kLimits), 3u);
}

TEST(TermLod, NeverMoreThanTheStoredTermCount) {
  const SegmentTermStats stats{0.2f, {0.5f, 0.5f, 0.5f, 0.5f, 0.5f}};
  const double full = double(kWidth) * kHeight;
  for (uint32_t stored = 0; stored <= 5; ++stored) EXPECT_EQ(termLodCount(stats, stored, full, 1.0, kLimits), stored);
  // Terms the stats do not know (a shorter amplitude list) count as 0 and are dropped.
  EXPECT_EQ(termLodCount({0.2f, {0.5f}}, 4, full, 1.0, kLimits), 1u);
  EXPECT_EQ(termLodCount({0.2f, {}}, 4, full, 1.0, kLimits), 0u);
}

// The per-pixel limit holds whatever the size: a tail above it stays on a segment of one pixel.
TEST(TermLod, TailsAboveThePerPixelLimitAreKeptOnTheSmallestSegment) {
  const TermLodLimits limits{INFINITY, 1.0};  // no size limit: the per-pixel one alone
  // 0.1 linear on a 0.2 level is ~30 levels, 0.02 ~6, 0.001 ~0.3.
  EXPECT_EQ(termLodCount({0.2f, {0.1f, 0.02f, 0.001f}}, 3, 1.0, 1.0, limits), 2u);
  EXPECT_EQ(termLodCount({0.2f, {0.1f, 0.02f, 0.001f}}, 3, 0.0, 1.0, limits), 2u);
  EXPECT_EQ(termLodCount({0.2f, {0.1f, 0.02f, 0.001f}}, 3, 1.0, 1.0, TermLodLimits{INFINITY, 10.0}), 1u);
  // Both limits: the stricter decides.
  const double pixels = cubePixels(300);
  for (double max_steps : {0.1, 1.0, 10.0, 100.0})
    EXPECT_EQ(termLodCount(pcaLike(), 3, pixels, 1.0, TermLodLimits{64, max_steps}),
              std::max(termLodCount(pcaLike(), 3, pixels, 1.0, areaOnly(64)),
                       termLodCount(pcaLike(), 3, pixels, 1.0, TermLodLimits{INFINITY, max_steps})))
        << max_steps;
}

TEST(TermLod, DegenerateBoxes) {
  const ViewCamera c = forwardCamera();
  // A point covers no pixels: its (degenerate) triangles draw nothing, so no term is needed.
  EXPECT_EQ(projectedBoxPixels(c, {0, 0, 5}, {0, 0, 5}), 0.0);
  EXPECT_EQ(termLodCount(pcaLike(), 3, projectedBoxPixels(c, {0, 0, 5}, {0, 0, 5}), 1.0, areaOnly(1e-9)), 0u);
  // A flat box facing the camera still has its area.
  EXPECT_GT(projectedBoxPixels(c, {-1, -1, 5}, {1, 1, 5}), 1000.0);
  // Corners swapped give the same set of corners.
  EXPECT_EQ(projectedBoxPixels(c, {1, 1, 6}, {-1, -1, 4}), projectedBoxPixels(c, {-1, -1, 4}, {1, 1, 6}));
  // Not a number anywhere: unknown size, every term kept.
  const double nan_pixels = projectedBoxPixels(c, {NAN, 0, 5}, {1, 1, 6});
  EXPECT_TRUE(std::isinf(nan_pixels));
  EXPECT_EQ(termLodCount(pcaLike(), 3, nan_pixels, 1.0, kLimits), 3u);
}

TEST(TermLod, SrgbStepsCountTheLargerSideOfTheChangeInEightBitLevels) {
  EXPECT_EQ(srgbSteps(0.5, 0.0), 0.0);
  // In the curve's linear part (below 0.0031308) a level is 1 / (255 · 12.92) linear.
  EXPECT_NEAR(srgbSteps(0.0, 0.001), 255 * 12.92 * 0.001, 1e-9);
  // The curve is concave: going down from a level costs more steps than going up.
  const double up = srgbSteps(1.0, 0.05);  // clamped at 1: only the way down counts
  EXPECT_GT(up, 0.0);
  EXPECT_GT(srgbSteps(0.05, 0.01), srgbSteps(0.5, 0.01));  // dark levels: a change counts more
  EXPECT_EQ(srgbSteps(0.3, 0.02), srgbSteps(0.3, -0.02));
  // Exposure scales both the level and the change before the curve.
  EXPECT_NE(termLodCount(pcaLike(), 3, cubePixels(300), 4.0, kLimits),
            termLodCount(pcaLike(), 3, cubePixels(300), 0.05, kLimits));
}

// The stats are measured from the file's maps: a term's amplitude is proportional to its maps'
// decoded values, and a segment without a term has amplitude 0 for it.
TEST(TermStats, AmplitudesFollowTheMapsAndTheSegmentsTerms) {
  const LfmFile file = render_testing::makeWavyGrid();
  auto tables = buildSceneTables(file);
  ASSERT_TRUE(tables.isOk()) << tables.status().toString();
  const std::vector<SegmentTermStats>& stats = tables.value().term_stats;
  ASSERT_EQ(stats.size(), tables.value().segments.size());
  bool some_without_last = false;
  for (size_t s = 0; s < stats.size(); ++s) {
    ASSERT_EQ(stats[s].amplitude.size(), tables.value().term_count);
    EXPECT_GT(stats[s].diffuse_level, 0.1f);  // the grid's diffuse layer is 0.35 ± 0.15
    EXPECT_LT(stats[s].diffuse_level, 0.6f);
    for (uint32_t k = 0; k < tables.value().term_count; ++k) {
      if (k < tables.value().segments[s].term_count) {
        EXPECT_GT(stats[s].amplitude[k], 0.0f) << "segment " << s << " term " << k;
      } else {
        EXPECT_EQ(stats[s].amplitude[k], 0.0f) << "segment " << s << " term " << k;
        some_without_last = true;
      }
    }
  }
  EXPECT_TRUE(some_without_last);  // the grid's later segments lack the last term

  // Doubling term 0's view maps (scale and bias: decoded values × 2) doubles its amplitude only.
  LfmFile doubled = file;
  for (int c = 0; c < 3; ++c) doubled.terms[0].view.scale[c] *= 2, doubled.terms[0].view.bias[c] *= 2;
  for (uint32_t v = 0; v < doubled.geometry.vertexCount(); ++v) {
    const TileRef& ref = doubled.viewRef(0, v);
    Atlas& atlas = doubled.atlases[ref.atlas];
    if (atlas.tile_scale_bias.empty()) continue;
    for (int c = 0; c < 3; ++c)
      atlas.tile_scale_bias[ref.tile].scale[c] *= 2, atlas.tile_scale_bias[ref.tile].bias[c] *= 2;
  }
  auto doubled_tables = buildSceneTables(doubled);
  ASSERT_TRUE(doubled_tables.isOk()) << doubled_tables.status().toString();
  for (size_t s = 0; s < stats.size(); ++s) {
    const SegmentTermStats& d = doubled_tables.value().term_stats[s];
    EXPECT_NEAR(d.amplitude[0], 2 * stats[s].amplitude[0], 1e-5 * stats[s].amplitude[0]);
    for (uint32_t k = 1; k < tables.value().term_count; ++k) EXPECT_EQ(d.amplitude[k], stats[s].amplitude[k]);
    EXPECT_EQ(d.diffuse_level, stats[s].diffuse_level);
  }
}

}  // namespace
}  // namespace lfm::renderer
