#include "offline/convert/capture_sanity.h"

#include <gtest/gtest.h>

#include <cmath>

#include "offline/convert/convert.h"

namespace lfm {
namespace {

using Point = std::array<double, 3>;

// The cube [−1, 1]³ as 12 triangles wound counter-clockwise seen from outside (inward = true
// winds them all the other way), without the faces listed in `missing` (0 … 5: −x, +x, −y, +y,
// −z, +z).
TriangleMesh cube(bool inward = false, std::vector<int> missing = {}) {
  TriangleMesh mesh;
  for (int i = 0; i < 8; ++i) {
    for (int a = 0; a < 3; ++a) mesh.positions.push_back((i >> a) & 1 ? 1.0f : -1.0f);
  }
  for (int face = 0; face < 6; ++face) {
    if (std::find(missing.begin(), missing.end(), face) != missing.end()) continue;
    const int axis = face / 2, side = face % 2, u = (axis + 1) % 3, v = (axis + 2) % 3;
    auto corner = [&](int cu, int cv) { return uint32_t((side << axis) | (cu << u) | (cv << v)); };
    // (u, v, axis) is right-handed, so (0,0) → (1,0) → (1,1) winds counter-clockwise seen from +axis.
    std::array<uint32_t, 4> quad{corner(0, 0), corner(1, 0), corner(1, 1), corner(0, 1)};
    if ((side == 0) != inward) std::swap(quad[1], quad[3]);
    for (uint32_t index : {quad[0], quad[1], quad[2], quad[0], quad[2], quad[3]}) mesh.indices.push_back(index);
  }
  return mesh;
}

std::vector<bool> inside(const TriangleMesh& mesh, const std::vector<Point>& points) {
  Result<std::vector<bool>> result = pointsInsideMesh(prepareConversionMesh(mesh), points);
  EXPECT_TRUE(result.isOk()) << result.status().toString();
  return result.isOk() ? result.value() : std::vector<bool>{};
}

TEST(PointsInsideMesh, AClosedCubeHasAnInsideAndAnOutside) {
  const std::vector<Point> points = {{0, 0, 0}, {0.9, -0.9, 0.9}, {3, 0, 0}, {0, 0, -5}, {1.5, 1.5, 1.5}};
  EXPECT_EQ(inside(cube(), points), (std::vector<bool>{true, true, false, false, false}));
}

TEST(PointsInsideMesh, AnInsideOutCubeHasNoInside) {
  // Its faces point inwards, so a point in it sees their fronts: to the converter it is outside.
  EXPECT_EQ(inside(cube(true), {{0, 0, 0}, {3, 0, 0}}), (std::vector<bool>{false, false}));
}

TEST(PointsInsideMesh, OneMissingFaceLeavesAnInsideTwoOpposedOnesDoNot) {
  // Five of six rays still hit a face from behind; with −x and +x gone only four remain, the
  // majority rule's bare minimum, and with three faces gone the box is open.
  EXPECT_EQ(inside(cube(false, {1}), {{0, 0, 0}}), (std::vector<bool>{true}));
  EXPECT_EQ(inside(cube(false, {0, 1}), {{0, 0, 0}}), (std::vector<bool>{true}));
  EXPECT_EQ(inside(cube(false, {0, 1, 2}), {{0, 0, 0}}), (std::vector<bool>{false}));
}

TEST(PointsInsideMesh, APlaneAndDegenerateTrianglesHaveNoInside) {
  TriangleMesh plane;
  plane.positions = {-1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0, 0, 0, 0, 0.5f, 0, 0, 2, 0, 0};
  plane.indices = {0, 1, 2, 0, 2, 3, 4, 5, 6};  // the last triangle has zero area (collinear corners)
  EXPECT_EQ(inside(plane, {{0, 0, -1}, {0, 0, 1}, {0.25, 0, 0.001}}), (std::vector<bool>{false, false, false}));
}

// The cube's views: every triangle of the faces in `seen_faces` visible in one view.
struct CubeCapture {
  ConversionMesh mesh = prepareConversionMesh(cube());
  std::vector<CaptureView> views;
  TriangleVisibility visibility;

  explicit CubeCapture(const std::vector<int>& seen_faces, Point camera = {0, 0, 10}) {
    views.resize(1);
    views[0].camera.position = camera;
    visibility = TriangleVisibility(1, mesh.triangleCount());
    for (int face : seen_faces) {
      visibility.set(0, uint32_t(2 * face));
      visibility.set(0, uint32_t(2 * face + 1));
    }
  }
  SanityInputs inputs(double min_seen_fraction = kDefaultMinSeenFraction) const {
    return {.mesh = &mesh,
            .views = &views,
            .visibility = &visibility,
            .surface_resolution = 8,
            .median_projected_edge_px = 8,
            .min_seen_fraction = min_seen_fraction};
  }
};

TEST(CaptureSanity, AWholeCaptureRaisesNothing) {
  const CubeCapture capture({0, 1, 2, 3, 4, 5});
  Result<CaptureSanity> sanity = checkCaptureSanity(capture.inputs());
  ASSERT_TRUE(sanity.isOk()) << sanity.status().toString();
  EXPECT_EQ(sanity.value().vertices_seen, 8u);
  EXPECT_DOUBLE_EQ(sanity.value().seen_fraction, 1.0);
  EXPECT_FALSE(sanity.value().few_vertices_seen);
  EXPECT_EQ(sanity.value().cameras_inside_mesh, 0u);
  EXPECT_DOUBLE_EQ(sanity.value().image_oversize, 1.0);
  EXPECT_TRUE(sanity.value().warnings.empty());
}

TEST(CaptureSanity, HalfTheVerticesSeenIsAPartialCaptureAQuarterIsAWarning) {
  // Without +x, the four x = +1 vertices have an unseen triangle in their ring: 4 of 8 seen, not
  // below one half. Without +x and +y only x = y = −1 is left: 2 of 8.
  Result<CaptureSanity> half = checkCaptureSanity(CubeCapture({0, 2, 3, 4, 5}).inputs());
  ASSERT_TRUE(half.isOk());
  EXPECT_EQ(half.value().vertices_seen, 4u);
  EXPECT_FALSE(half.value().few_vertices_seen);
  EXPECT_TRUE(half.value().warnings.empty());

  const CubeCapture quarter({0, 2, 4, 5});
  Result<CaptureSanity> warned = checkCaptureSanity(quarter.inputs());
  ASSERT_TRUE(warned.isOk());
  EXPECT_EQ(warned.value().vertices_seen, 2u);
  EXPECT_TRUE(warned.value().few_vertices_seen);
  ASSERT_EQ(warned.value().warnings.size(), 1u);
  EXPECT_NE(warned.value().warnings[0].find("2 of 8 vertices (25.0 %)"), std::string::npos) << warned.value().warnings[0];
  EXPECT_NE(warned.value().warnings[0].find("camera centres"), std::string::npos);

  Result<CaptureSanity> refused = checkCaptureSanity(quarter.inputs(0.3));  // the user's stricter floor
  EXPECT_EQ(refused.status().code(), StatusCode::InvalidData);
}

TEST(CaptureSanity, NothingSeenIsRefusedUnlessTheFloorIsZero) {
  const CubeCapture capture({});
  Result<CaptureSanity> refused = checkCaptureSanity(capture.inputs());
  ASSERT_EQ(refused.status().code(), StatusCode::InvalidData);
  EXPECT_NE(refused.status().message().find("0 of 8"), std::string::npos) << refused.status().message();
  EXPECT_NE(refused.status().message().find("--min-seen-fraction"), std::string::npos);
  EXPECT_NE(refused.status().message().find("the mesh spans (-1, -1, -1) to (1, 1, 1)"), std::string::npos)
      << refused.status().message();
  Result<CaptureSanity> allowed = checkCaptureSanity(capture.inputs(0));
  ASSERT_TRUE(allowed.isOk());
  EXPECT_TRUE(allowed.value().few_vertices_seen);
}

TEST(CaptureSanity, ACameraInsideTheMeshIsNamed) {
  CubeCapture capture({0, 1, 2, 3, 4, 5}, {0.2, 0.1, 0});
  capture.views.resize(3);
  capture.views[1].camera.position = {0, 0, 10};
  capture.views[2].camera.position = {-0.5, 0, 0.5};
  Result<CaptureSanity> sanity = checkCaptureSanity(capture.inputs());
  ASSERT_TRUE(sanity.isOk());
  EXPECT_EQ(sanity.value().cameras_inside_mesh, 2u);
  EXPECT_EQ(sanity.value().first_camera_inside, 0);
  ASSERT_EQ(sanity.value().warnings.size(), 1u);
  EXPECT_NE(sanity.value().warnings[0].find("2 of 3 camera centres are inside the mesh (first: view 0"),
            std::string::npos)
      << sanity.value().warnings[0];
}

TEST(CaptureSanity, ImagesFarFinerThanTheMapsAreOversized) {
  const CubeCapture capture({0, 1, 2, 3, 4, 5});
  SanityInputs in = capture.inputs();
  in.surface_resolution = 16;
  in.median_projected_edge_px = 16 * kOversizedImageFactor;  // at the factor: not yet
  EXPECT_FALSE(checkCaptureSanity(in).value().images_oversized);
  in.median_projected_edge_px = 96;
  Result<CaptureSanity> sanity = checkCaptureSanity(in);
  ASSERT_TRUE(sanity.isOk());
  EXPECT_TRUE(sanity.value().images_oversized);
  EXPECT_DOUBLE_EQ(sanity.value().image_oversize, 6.0);
  ASSERT_EQ(sanity.value().warnings.size(), 1u);
  EXPECT_NE(sanity.value().warnings[0].find("6.0× finer"), std::string::npos) << sanity.value().warnings[0];
  EXPECT_NE(sanity.value().warnings[0].find("96 pixels, S = 16"), std::string::npos);
  in.median_projected_edge_px = 0;  // no view saw a triangle whole: nothing to say
  EXPECT_EQ(checkCaptureSanity(in).value().image_oversize, 0.0);
}

}  // namespace
}  // namespace lfm
