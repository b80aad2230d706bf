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

TEST(ViewCamera, DepthRangeKeepsPrecisionWithTheEyeInsideTheBox) {
  ViewCamera view;
  view.position = {0, 0, 0};
  double near_z = 0, far_z = 0;
  depthRange(view, {-1, -1, -1}, {1, 1, 1}, &near_z, &far_z);
  EXPECT_GE(far_z, 1.0);
  EXPECT_GT(near_z, 0.0);
  EXPECT_GE(near_z, far_z * 1e-4);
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
