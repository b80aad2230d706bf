// The Embree triangle scene every ray caster of the converter shares: hits name the triangle
// that was hit, misses miss, and the robust mode catches rays exactly through a shared edge.
#include "offline/raytrace/triangle_scene.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace lfm {
namespace {

// The unit square in z = 0 as two triangles sharing the diagonal from (0, 0) to (1, 1).
const std::vector<float> kPositions = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0};
const std::vector<uint32_t> kIndices = {0, 1, 2, 0, 2, 3};

// The triangle a ray straight down through (x, y) hits first, or -1.
int hitTriangle(const TriangleScene& scene, float x, float y) {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRayHit rh{};
  rh.ray.org_x = x, rh.ray.org_y = y, rh.ray.org_z = 1;
  rh.ray.dir_z = -1;
  rh.ray.tfar = INFINITY;
  rh.ray.mask = 0xFFFFFFFFu;
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(scene.scene(), &context, &rh);
  return rh.hit.geomID == RTC_INVALID_GEOMETRY_ID ? -1 : int(rh.hit.primID);
}

TEST(TriangleScene, HitsNameTheirTriangleAndMissesMiss) {
  Result<std::unique_ptr<TriangleScene>> scene = TriangleScene::create(kPositions, kIndices, "test");
  ASSERT_TRUE(scene.isOk()) << scene.status().toString();
  EXPECT_EQ(hitTriangle(*scene.value(), 0.75f, 0.25f), 0);  // below the diagonal
  EXPECT_EQ(hitTriangle(*scene.value(), 0.25f, 0.75f), 1);
  EXPECT_EQ(hitTriangle(*scene.value(), 1.5f, 0.5f), -1);
  EXPECT_TRUE(scene.value()->status("tracing").isOk());
}

TEST(TriangleScene, RobustModeCatchesRaysThroughTheSharedEdge) {
  TriangleSceneOptions options;
  options.robust = true;
  options.build_quality = RTC_BUILD_QUALITY_HIGH;
  Result<std::unique_ptr<TriangleScene>> scene = TriangleScene::create(kPositions, kIndices, "test", options);
  ASSERT_TRUE(scene.isOk()) << scene.status().toString();
  for (float t : {0.125f, 0.5f, 0.875f}) EXPECT_NE(hitTriangle(*scene.value(), t, t), -1) << t;
}

TEST(TriangleScene, AnEmptyMeshBuildsAndHitsNothing) {
  Result<std::unique_ptr<TriangleScene>> scene = TriangleScene::create({}, {}, "test");
  ASSERT_TRUE(scene.isOk()) << scene.status().toString();
  EXPECT_EQ(hitTriangle(*scene.value(), 0.5f, 0.25f), -1);
}

}  // namespace
}  // namespace lfm
