#include "offline/fit/visibility.h"

#include <gtest/gtest.h>

#include <cmath>

#include "convert_test_scenes.h"

namespace lfm {
namespace {

using convert_testing::cameraAt;
using convert_testing::constantView;
using convert_testing::planeGrid;

TriangleVisibility visibilityOf(const ConversionMesh& mesh, const std::vector<CaptureView>& views, int s = 4) {
  VisibilityOptions options;
  options.surface_resolution = s;
  options.threads = 2;
  Result<TriangleVisibility> result = computeTriangleVisibility(mesh, views, options);
  EXPECT_TRUE(result.isOk()) << result.status().toString();
  return result.isOk() ? result.value() : TriangleVisibility();
}

uint32_t visibleCount(const TriangleVisibility& vis, uint32_t view, uint32_t triangles) {
  uint32_t count = 0;
  for (uint32_t t = 0; t < triangles; ++t) count += vis.visible(view, t);
  return count;
}

TEST(Visibility, FrontSeenWholeBackNot) {
  const ConversionMesh mesh = prepareConversionMesh(planeGrid(4));
  std::vector<CaptureView> views = {constantView(cameraAt({0.1, 0.2, 6}), {1, 1, 1}),
                                    constantView(cameraAt({0.1, 0.2, -6}), {1, 1, 1})};
  const TriangleVisibility vis = visibilityOf(mesh, views);
  EXPECT_EQ(visibleCount(vis, 0, mesh.triangleCount()), mesh.triangleCount());
  EXPECT_EQ(visibleCount(vis, 1, mesh.triangleCount()), 0u);
  for (uint32_t v = 0; v < mesh.vertexCount(); ++v) EXPECT_EQ(usableViews(mesh, vis, v), std::vector<uint32_t>{0});
}

TEST(Visibility, OccludedTrianglesAndTheirVerticesDropTheView) {
  TriangleMesh scene = planeGrid(8);
  // A small floating square over the middle of the plane, facing the camera.
  const uint32_t base = scene.vertexCount();
  scene.positions.insert(scene.positions.end(),
                         {-0.2f, -0.2f, 0.5f, 0.2f, -0.2f, 0.5f, 0.2f, 0.2f, 0.5f, -0.2f, 0.2f, 0.5f});
  scene.indices.insert(scene.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
  const ConversionMesh mesh = prepareConversionMesh(scene);
  std::vector<CaptureView> views = {constantView(cameraAt({0, 0, 6}, 128), {1, 1, 1})};
  const TriangleVisibility vis = visibilityOf(mesh, views);
  const uint32_t plane_triangles = 8 * 8 * 2;
  const uint32_t visible_plane = visibleCount(vis, 0, plane_triangles);
  EXPECT_LT(visible_plane, plane_triangles);          // the square hides the middle
  EXPECT_GT(visible_plane, plane_triangles * 3 / 4);  // and only the middle
  EXPECT_TRUE(vis.visible(0, plane_triangles));       // the occluder itself is seen
  EXPECT_TRUE(vis.visible(0, plane_triangles + 1));
  // The plane's centre vertex (4, 4) is under the square: no usable view.
  EXPECT_TRUE(usableViews(mesh, vis, 4 * 9 + 4).empty());
  // A corner vertex far from it keeps its view.
  EXPECT_EQ(usableViews(mesh, vis, 0).size(), 1u);
}

TEST(Visibility, TrianglesLeavingTheImageOrTheForegroundAreNotSeen) {
  const ConversionMesh mesh = prepareConversionMesh(planeGrid(8));
  // Close enough that the plane overflows the frame.
  std::vector<CaptureView> views = {constantView(cameraAt({0, 0, 2.2}), {1, 1, 1}),
                                    constantView(cameraAt({0, 0, 6}), {1, 1, 1})};
  // Second view: left half of the image is background.
  Image& image = views[1].image;
  for (uint32_t y = 0; y < image.height; ++y) {
    for (uint32_t x = 0; x < image.width / 2; ++x) image.pixel(x, y)[3] = 0.0f;
  }
  const TriangleVisibility vis = visibilityOf(mesh, views);
  const uint32_t overflow = visibleCount(vis, 0, mesh.triangleCount());
  EXPECT_GT(overflow, 0u);
  EXPECT_LT(overflow, mesh.triangleCount());
  const uint32_t half = visibleCount(vis, 1, mesh.triangleCount());
  EXPECT_GT(half, 0u);
  EXPECT_LT(half, mesh.triangleCount() * 6 / 10);
}

TEST(Visibility, GrazingViewStillCountsWhenFrontFacing) {
  const ConversionMesh mesh = prepareConversionMesh(planeGrid(2));
  // 5 degrees above the plane, far enough that the plane fits the frame.
  std::vector<CaptureView> views = {
      constantView(cameraAt({20 * std::cos(0.087), 0, 20 * std::sin(0.087)}, 256), {1, 1, 1})};
  const TriangleVisibility vis = visibilityOf(mesh, views);
  EXPECT_EQ(visibleCount(vis, 0, mesh.triangleCount()), mesh.triangleCount());
}

TEST(Visibility, ZeroAreaTriangleNeverHidesItsVertices) {
  TriangleMesh scene = planeGrid(1);
  // A sliver with collinear corners on the plane's edge: vertices 0 and 1 plus a midpoint.
  scene.positions.insert(scene.positions.end(), {0.0f, -1.0f, 0.0f});
  scene.indices.insert(scene.indices.end(), {0, 4, 1});
  const ConversionMesh mesh = prepareConversionMesh(scene);
  ASSERT_EQ(mesh.triangleCount(), 3u);
  std::vector<CaptureView> views = {constantView(cameraAt({0.3, 0.2, 6}), {1, 1, 1})};
  const TriangleVisibility vis = visibilityOf(mesh, views);
  EXPECT_TRUE(vis.visible(0, 2));
  EXPECT_EQ(usableViews(mesh, vis, 0).size(), 1u);
}

TEST(Visibility, RejectsSurfaceResolutionBelowTwo) {
  const ConversionMesh mesh = prepareConversionMesh(planeGrid(1));
  std::vector<CaptureView> views = {constantView(cameraAt({0, 0, 6}), {1, 1, 1})};
  VisibilityOptions options;
  options.surface_resolution = 1;
  EXPECT_EQ(computeTriangleVisibility(mesh, views, options).status().code(), StatusCode::InvalidArgument);
}

TEST(Visibility, BilinearSamplingUsesPixelCentres) {
  Image image;
  image.width = 2, image.height = 1;
  image.rgba = {0, 0, 0, 1, 1, 2, 4, 1};
  EXPECT_FLOAT_EQ(sampleBilinear(image, 0.5, 0.5)[0], 0.0f);
  EXPECT_FLOAT_EQ(sampleBilinear(image, 1.5, 0.5)[2], 4.0f);
  EXPECT_FLOAT_EQ(sampleBilinear(image, 1.0, 0.5)[1], 1.0f);
  EXPECT_FLOAT_EQ(sampleBilinear(image, -5, 0.5)[0], 0.0f);  // clamped
  EXPECT_TRUE(footprintInForeground(image, 1.0, 0.5));
  EXPECT_FALSE(footprintInForeground(image, 0.2, 0.5));  // footprint leaves the image
}

}  // namespace
}  // namespace lfm
