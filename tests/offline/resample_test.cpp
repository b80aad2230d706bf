#include "offline/fit/resample.h"

#include <gtest/gtest.h>

#include "convert_test_scenes.h"

namespace lfm {
namespace {

using convert_testing::cameraAt;
using convert_testing::constantView;
using convert_testing::planeGrid;

TEST(Resample, ConstantImagesGiveHatWeightedColourInEveryColumn) {
  const ConversionMesh mesh = prepareConversionMesh(planeGrid(2));
  std::vector<CaptureView> views = {constantView(cameraAt({0.5, 0.1, 6}), {0.25f, 0.5f, 1.0f}),
                                    constantView(cameraAt({-1, 0.4, 6}), {0.25f, 0.5f, 1.0f}),
                                    constantView(cameraAt({0.2, -1.5, 6}), {0.25f, 0.5f, 1.0f})};
  const uint32_t centre = 4;  // (1, 1) of the 3 × 3 vertex grid
  ResampleOptions options;
  options.surface_resolution = 5;
  options.view_resolution = 8;
  const ResampledVertex r = resampleVertex(mesh, centre, views, {0, 1, 2}, options);
  const int nodes = surfaceNodeCount(5);
  const uint32_t ring = mesh.ring_offsets[centre + 1] - mesh.ring_offsets[centre];
  ASSERT_EQ(r.field.rows(), int(ring) * nodes);
  ASSERT_EQ(r.field.samples[0].cols(), 3);
  EXPECT_EQ(r.kind, ViewSetKind::Delaunay);
  EXPECT_EQ(r.field.gridSize(), 64);
  for (uint32_t k = 0; k < ring; ++k) {
    const RingCorner& corner = mesh.ring[mesh.ring_offsets[centre] + k];
    for (int j = 0; j < 5; ++j) {
      for (int i = 0; i + j < 5; ++i) {
        const double bary[3] = {1.0 - (i + j) / 4.0, i / 4.0, j / 4.0};
        const int row = int(k) * nodes + surfaceNodeIndex(i, j, 5);
        for (int view = 0; view < 3; ++view) {
          // Bilinear interpolation of a constant is exact up to float rounding.
          EXPECT_NEAR(r.field.samples[2](row, view), bary[corner.corner], 1e-6);
          EXPECT_NEAR(r.field.samples[0](row, view), 0.25 * bary[corner.corner], 1e-6);
        }
      }
    }
  }
}

TEST(Resample, OneAndTwoViewsUseTheirFallbacks) {
  const ConversionMesh mesh = prepareConversionMesh(planeGrid(1));
  std::vector<CaptureView> views = {constantView(cameraAt({0.3, 0.2, 6}), {1, 1, 1}),
                                    constantView(cameraAt({-0.4, 0.1, 6}), {1, 1, 1})};
  ResampleOptions options;
  options.surface_resolution = 3;
  options.view_resolution = 4;
  const ResampledVertex one = resampleVertex(mesh, 0, views, {0}, options);
  EXPECT_EQ(one.kind, ViewSetKind::Single);
  for (const ViewWeights& w : one.field.interpolation.columns)
    EXPECT_FLOAT_EQ(w.weight[0] + w.weight[1] + w.weight[2], 1.0f);
  const ResampledVertex two = resampleVertex(mesh, 0, views, {0, 1}, options);
  EXPECT_EQ(two.kind, ViewSetKind::Collinear);
}

TEST(Resample, NoViewGivesAnEmptyField) {
  const ConversionMesh mesh = prepareConversionMesh(planeGrid(1));
  std::vector<CaptureView> views = {constantView(cameraAt({0, 0, 6}), {1, 1, 1})};
  const ResampledVertex none = resampleVertex(mesh, 0, views, {}, ResampleOptions{});
  EXPECT_EQ(none.kind, ViewSetKind::Empty);
  EXPECT_EQ(none.field.samples[0].cols(), 0);
}

}  // namespace
}  // namespace lfm
