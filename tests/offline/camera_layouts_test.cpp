#include "offline/synth/camera_layouts.h"

#include <gtest/gtest.h>

#include <cmath>

namespace lfm {
namespace {

CameraRig testRig() {
  CameraRig rig;
  rig.target = {0.3, -0.2, 1.0};
  rig.object_radius = 1.2;
  rig.width = 96;
  rig.height = 64;
  return rig;
}

double distanceBetween(const std::array<double, 3>& a, const std::array<double, 3>& b) {
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
}

void expectProperRotation(const Camera& c) {
  const auto& r = c.rotation;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      double d = r[i] * r[j] + r[3 + i] * r[3 + j] + r[6 + i] * r[6 + j];  // columns i · j
      EXPECT_NEAR(d, i == j ? 1.0 : 0.0, 1e-12);
    }
  }
  double det =
      r[0] * (r[4] * r[8] - r[5] * r[7]) - r[1] * (r[3] * r[8] - r[5] * r[6]) + r[2] * (r[3] * r[7] - r[4] * r[6]);
  EXPECT_NEAR(det, 1.0, 1e-12);
}

std::vector<std::vector<Camera>> allLayouts(const CameraRig& rig, uint32_t count) {
  return {layoutCameras(rig, CameraLayout::Hemisphere, count), layoutCameras(rig, CameraLayout::Sphere, count),
          layoutCameras(rig, CameraLayout::Ring, count)};
}

TEST(CameraLayout, EveryCameraLooksAtTheTarget) {
  CameraRig rig = testRig();
  for (const auto& cameras : allLayouts(rig, 37)) {
    for (const Camera& c : cameras) {
      expectProperRotation(c);
      double u, v;
      ASSERT_TRUE(projectToPixel(c, rig.target, &u, &v));
      // Double-precision round trip through the rotation: 1e-9 px is far above its rounding.
      EXPECT_NEAR(u, 0.5 * rig.width, 1e-9);
      EXPECT_NEAR(v, 0.5 * rig.height, 1e-9);
      EXPECT_NEAR(distanceBetween(c.position, rig.target), orbitDistance(rig), 1e-9);
      EXPECT_EQ(c.intrinsics.width, rig.width);
      EXPECT_EQ(c.intrinsics.height, rig.height);
    }
  }
}

TEST(CameraLayout, ObjectSphereFitsTheFrame) {
  CameraRig rig = testRig();
  for (const Camera& c : fibonacciSphereCameras(rig, 20)) {
    // Points of the bounding sphere along the camera's own x and y axes stay inside the image.
    for (int axis = 0; axis < 2; ++axis) {
      for (double sign : {-1.0, 1.0}) {
        std::array<double, 3> p = rig.target;
        for (int k = 0; k < 3; ++k) p[k] += sign * rig.object_radius * c.rotation[3 * k + axis];
        double u, v;
        ASSERT_TRUE(projectToPixel(c, p, &u, &v));
        EXPECT_GT(u, 0.0);
        EXPECT_LT(u, rig.width);
        EXPECT_GT(v, 0.0);
        EXPECT_LT(v, rig.height);
      }
    }
  }
}

TEST(CameraLayout, HemisphereViewsStayAboveTheTarget) {
  CameraRig rig = testRig();
  for (const Camera& c : fibonacciHemisphereCameras(rig, 64)) EXPECT_GT(c.position[2], rig.target[2]);
  NovelViewOptions novel;
  novel.count = 16;
  for (const Camera& c : randomNovelCameras(rig, novel, {})) EXPECT_GT(c.position[2], rig.target[2]);
  // The full sphere reaches below; the ring keeps its elevation.
  bool any_below = false;
  for (const Camera& c : fibonacciSphereCameras(rig, 64)) any_below = any_below || c.position[2] < rig.target[2];
  EXPECT_TRUE(any_below);
  for (const Camera& c : turntableRingCameras(rig, 12, 30.0)) {
    EXPECT_NEAR(c.position[2] - rig.target[2], orbitDistance(rig) * 0.5, 1e-9);
  }
}

TEST(CameraLayout, CountsAreExactAndViewsDistinct) {
  CameraRig rig = testRig();
  for (uint32_t count : {1u, 8u, 64u, 200u}) {
    for (const auto& cameras : allLayouts(rig, count)) {
      ASSERT_EQ(cameras.size(), count);
      for (size_t i = 0; i < cameras.size(); ++i) {
        for (size_t j = i + 1; j < cameras.size(); ++j) {
          EXPECT_GT(distanceBetween(cameras[i].position, cameras[j].position), 1e-3);
        }
      }
    }
  }
}

TEST(CameraLayout, NovelViewsDifferFromTrainingViews) {
  CameraRig rig = testRig();
  for (CameraLayout layout : {CameraLayout::Hemisphere, CameraLayout::Sphere, CameraLayout::Ring}) {
    std::vector<Camera> train = layoutCameras(rig, layout, 64);
    NovelViewOptions novel;
    novel.count = 8;
    novel.seed = 42;
    novel.domain = layout;
    std::vector<Camera> test = randomNovelCameras(rig, novel, train);
    ASSERT_EQ(test.size(), 8u);
    for (const Camera& t : test) {
      for (const Camera& c : train) EXPECT_GT(distanceBetween(t.position, c.position), 1e-3);
    }
    // Seeded: the same seed repeats, another seed does not.
    std::vector<Camera> again = randomNovelCameras(rig, novel, train);
    EXPECT_EQ(again[3].position, test[3].position);
    novel.seed = 43;
    EXPECT_NE(randomNovelCameras(rig, novel, train)[3].position, test[3].position);
  }
}

}  // namespace
}  // namespace lfm
