#include "renderer/view_camera.h"

#include <gtest/gtest.h>

#include <cmath>

#include "lfmformat/half_float.h"
#include "renderer/render_test_scenes.h"
#include "renderer/renderer.h"

namespace lfm::renderer {
namespace {

// clip_from_world lands every point on the pixel projectToPixel gives (the viewport maps NDC
// [-1, 1] onto [0, width]), with depth in [0, 1] between the planes depthRange chose.
TEST(ViewCamera, ClipTransformAgreesWithProjectToPixel) {
  const Camera camera = render_testing::cameraLookingAtOrigin({2.5, 1.0, 3.0}, 128);
  const ViewCamera view = render_testing::toViewCamera(camera);
  double near_z = 0, far_z = 0;
  depthRange(view, {-1, -1, -0.2f}, {1, 1, 0.2f}, &near_z, &far_z);
  const gpu::mat4 m = clipFromWorld(view, near_z, far_z);
  for (double x : {-1.0, 0.0, 0.7})
    for (double y : {-0.9, 0.1, 1.0})
      for (double z : {-0.2, 0.15}) {
        double u = 0, v = 0;
        ASSERT_TRUE(projectToPixel(camera, {x, y, z}, &u, &v));
        double clip[4] = {0, 0, 0, 0};
        const double p[4] = {x, y, z, 1};
        for (int r = 0; r < 4; ++r)
          for (int c = 0; c < 4; ++c) clip[r] += double(m.m[c * 4 + r]) * p[c];
        EXPECT_NEAR((clip[0] / clip[3] + 1) * 0.5 * view.width, u, 1e-3);
        EXPECT_NEAR((clip[1] / clip[3] + 1) * 0.5 * view.height, v, 1e-3);
        EXPECT_GT(clip[2] / clip[3], 0.0);
        EXPECT_LT(clip[2] / clip[3], 1.0);
      }
}

// Back-face culling's guard: a box ahead of the eye (depthRange's near plane in front of it) is
// not cut; an eye inside it, or a box straddling the eye's plane, may be.
TEST(ViewCamera, NearPlaneMayCutBoxOnlyWhenTheBoxReachesThePlane) {
  const Vec3 lo{-1, -1, -1}, hi{1, 1, 1};
  auto cuts = [&](const std::array<double, 3>& eye) {
    const ViewCamera view = render_testing::toViewCamera(render_testing::cameraLookingAtOrigin(eye, 64));
    double near_z = 0, far_z = 0;
    depthRange(view, lo, hi, &near_z, &far_z);
    return nearPlaneMayCutBox(view, lo, hi, near_z);
  };
  EXPECT_FALSE(cuts({2.5, 1.0, 3.0}));
  EXPECT_FALSE(cuts({0.0, 0.0, -1.5}));  // just outside a face, looking at the centre
  EXPECT_TRUE(cuts({0.2, -0.1, 0.3}));   // inside
  EXPECT_TRUE(cuts({0.0, 0.0, 1.0}));    // on a face
  // Beside the box, looking along it: its far end is ahead, its near end behind the eye.
  ViewCamera beside = render_testing::toViewCamera(render_testing::cameraLookingAtOrigin({0.0, 0.0, 3.0}, 64));
  beside.position = {1.5, 0.0, 0.0};
  double near_z = 0, far_z = 0;
  depthRange(beside, lo, hi, &near_z, &far_z);
  EXPECT_TRUE(nearPlaneMayCutBox(beside, lo, hi, near_z));
}

TEST(ViewCamera, DepthRangeKeepsPrecisionWithTheEyeInsideTheBox) {
  ViewCamera view;
  view.position = {0, 0, 0};
  double near_z = 0, far_z = 0;
  depthRange(view, {-1, -1, -1}, {1, 1, 1}, &near_z, &far_z);
  EXPECT_GE(far_z, 1.0);
  EXPECT_GT(near_z, 0.0);
  EXPECT_GE(near_z, far_z * 1e-4);
}

// A camera at the origin looking along +z (OpenCV axes), 200 × 200 pixels, f = 100: pixel
// u = 100 x / z + 100. Boxes at z = 1 … 2 unless said.
ViewCamera straightAhead() {
  ViewCamera view;
  view.width = view.height = 200;
  view.fx = view.fy = 100;
  view.cx = view.cy = 100;
  return view;
}

TEST(BoxOutsideView, KeepsBoxesInsideOrStraddlingAndCullsThoseBeyondAPlane) {
  const ViewCamera view = straightAhead();
  const double near_z = 0.5, far_z = 10;
  EXPECT_FALSE(boxOutsideView(view, {-0.1f, -0.1f, 1}, {0.1f, 0.1f, 2}, near_z, far_z));   // centred
  EXPECT_FALSE(boxOutsideView(view, {0.5f, -0.1f, 1}, {1.5f, 0.1f, 1}, near_z, far_z));    // across the right edge
  EXPECT_FALSE(boxOutsideView(view, {-1, -1, -1}, {1, 1, 1}, near_z, far_z));              // around the eye
  EXPECT_TRUE(boxOutsideView(view, {5, -0.1f, 1}, {6, 0.1f, 2}, near_z, far_z));           // right
  EXPECT_TRUE(boxOutsideView(view, {-6, -0.1f, 1}, {-5, 0.1f, 2}, near_z, far_z));         // left
  EXPECT_TRUE(boxOutsideView(view, {-0.1f, 5, 1}, {0.1f, 6, 2}, near_z, far_z));           // below (+y down)
  EXPECT_TRUE(boxOutsideView(view, {-0.1f, -6, 1}, {0.1f, -5, 2}, near_z, far_z));         // above
  EXPECT_TRUE(boxOutsideView(view, {-0.1f, -0.1f, 20}, {0.1f, 0.1f, 30}, near_z, far_z));  // beyond far
  // Behind the eye and wide: every side plane has a corner inside it, only the near plane culls.
  EXPECT_TRUE(boxOutsideView(view, {-5, -5, -2}, {5, 5, -1}, near_z, far_z));
}

// The side planes are moved kCullMarginPixels (1) out: a box whose nearest corner lands half a
// pixel past the right edge (u = 200.5) is kept, one two pixels past it (u = 202) is culled.
TEST(BoxOutsideView, KeepsAPixelOfMarginAtTheEdges) {
  const ViewCamera view = straightAhead();
  EXPECT_FALSE(boxOutsideView(view, {1.005f, 0, 1}, {2, 0.1f, 1}, 0.5, 10));
  EXPECT_TRUE(boxOutsideView(view, {1.02f, 0, 1}, {2, 0.1f, 1}, 0.5, 10));
}

// A rotated, translated camera: the box around the point it looks at is kept, the same box
// moved behind the eye is culled.
TEST(BoxOutsideView, FollowsTheCameraPose) {
  const ViewCamera view = render_testing::toViewCamera(render_testing::cameraLookingAtOrigin({2.5, 1.0, 3.0}, 64));
  EXPECT_FALSE(boxOutsideView(view, {-0.2f, -0.2f, -0.2f}, {0.2f, 0.2f, 0.2f}, 0.1, 20));
  EXPECT_TRUE(boxOutsideView(view, {4.8f, 1.8f, 5.8f}, {5.2f, 2.2f, 6.2f}, 0.1, 20));  // 2 × eye
}

TEST(HalfToFloat, KnownValues) {
  EXPECT_EQ(halfToFloat(0x3C00), 1.0f);
  EXPECT_EQ(halfToFloat(0xC000), -2.0f);
  EXPECT_EQ(halfToFloat(0x3555), 0.333251953125f);
  EXPECT_EQ(halfToFloat(0x0001), std::ldexp(1.0f, -24));  // smallest subnormal
  EXPECT_EQ(halfToFloat(0x7BFF), 65504.0f);
  EXPECT_TRUE(std::isinf(halfToFloat(0x7C00)));
}

}  // namespace
}  // namespace lfm::renderer
