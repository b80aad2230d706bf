#include "offline/capture/camera.h"

#include <gtest/gtest.h>

#include <cmath>

namespace lfm {
namespace {

// The physical camera shared with the NeRF and COLMAP tests: 64×48 pixels, f = 50 px, principal
// point at the image centre (32, 24), centre of projection (1, 2, 3), looking along world +x with
// world +z up. Camera axes in world space: x (right) = (0, −1, 0), y (down) = (0, 0, −1),
// z (forward) = (1, 0, 0); those are the columns of world_from_camera.
Camera referenceCamera() {
  Camera camera;
  camera.intrinsics = {64, 48, 50, 50, 32, 24};
  camera.rotation = {0, 0, 1, -1, 0, 0, 0, -1, 0};
  camera.position = {1, 2, 3};
  return camera;
}

std::array<double, 3> normalised(std::array<double, 3> v) {
  double length = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  return {v[0] / length, v[1] / length, v[2] / length};
}

TEST(CameraProjection, KnownPointLandsOnKnownPixel) {
  // World (3, 1.5, 2.5) − centre (1, 2, 3) = (2, −0.5, −0.5): camera x = 0.5, y = 0.5, z = 2,
  // so u = 50 · 0.5 / 2 + 32 = 44.5 and v = 50 · 0.5 / 2 + 24 = 36.5: the centre of pixel (44, 36).
  double u = 0, v = 0;
  ASSERT_TRUE(projectToPixel(referenceCamera(), {3, 1.5, 2.5}, &u, &v));
  EXPECT_NEAR(u, 44.5, 1e-12);
  EXPECT_NEAR(v, 36.5, 1e-12);
}

TEST(CameraProjection, PointBehindOrOnTheCameraPlaneIsRejected) {
  double u = 0, v = 0;
  EXPECT_FALSE(projectToPixel(referenceCamera(), {-1, 2, 3}, &u, &v));  // z = −2
  EXPECT_FALSE(projectToPixel(referenceCamera(), {1, 5, 3}, &u, &v));   // z = 0
}

TEST(CameraProjection, DistortionMatchesHandComputedOpenCvModel) {
  Camera camera;  // identity pose: camera space is world space
  camera.intrinsics = {100, 80, 100, 120, 50, 40, 0.1, -0.05, 0.01, -0.02};
  // Point (0.3, −0.2, 1): x' = 0.3, y' = −0.2, r² = 0.13, r⁴ = 0.0169,
  // radial = 1 + 0.1 · 0.13 − 0.05 · 0.0169 = 1.012155,
  // x'' = 0.3 · radial + 2 · 0.01 · 0.3 · (−0.2) + (−0.02) · (0.13 + 2 · 0.09) = 0.2962465,
  // y'' = −0.2 · radial + 0.01 · (0.13 + 2 · 0.04) + 2 · (−0.02) · 0.3 · (−0.2) = −0.197931,
  // u = 100 · x'' + 50 = 79.62465, v = 120 · y'' + 40 = 16.24828.
  double u = 0, v = 0;
  ASSERT_TRUE(projectToPixel(camera, {0.3, -0.2, 1}, &u, &v));
  EXPECT_NEAR(u, 79.62465, 1e-9);
  EXPECT_NEAR(v, 16.24828, 1e-9);
}

TEST(CameraProjection, RayThroughProjectedPixelPointsAtTheWorldPoint) {
  for (bool distorted : {false, true}) {
    Camera camera = referenceCamera();
    if (distorted) {
      // Barrel distortion of a wide lens: ~8% at the image corner, still monotonic.
      camera.intrinsics.k1 = -0.2;
      camera.intrinsics.k2 = 0.05;
      camera.intrinsics.p1 = 0.003;
      camera.intrinsics.p2 = -0.002;
    }
    for (double dy : {-0.5, 0.0, 0.4}) {
      for (double dz : {-0.3, 0.1, 0.35}) {
        std::array<double, 3> world{4, 2 + dy, 3 + dz};
        double u = 0, v = 0;
        ASSERT_TRUE(projectToPixel(camera, world, &u, &v));
        std::array<double, 3> ray = pixelRayDirection(camera, u, v);
        std::array<double, 3> expected = normalised({world[0] - 1, world[1] - 2, world[2] - 3});
        // Newton inversion of the distortion converges to ~1e-15; 1e-10 leaves room for u, v rounding.
        for (int i = 0; i < 3; ++i) EXPECT_NEAR(ray[i], expected[i], 1e-10) << "distorted " << distorted;
      }
    }
  }
}

TEST(CameraProjection, PrincipalPointRayIsTheViewingDirection) {
  std::array<double, 3> ray = pixelRayDirection(referenceCamera(), 32, 24);
  EXPECT_NEAR(ray[0], 1, 1e-15);
  EXPECT_NEAR(ray[1], 0, 1e-15);
  EXPECT_NEAR(ray[2], 0, 1e-15);
}

TEST(CameraRotation, AcceptsRotationsAndNearRotations) {
  EXPECT_TRUE(checkRotation(referenceCamera().rotation, "test").isOk());
  std::array<double, 9> near = referenceCamera().rotation;
  near[0] += 1e-6;  // printed-to-6-digits noise
  near[4] -= 2e-6;
  EXPECT_TRUE(checkRotation(near, "test").isOk());
}

TEST(CameraRotation, RejectsScaleShearReflectionAndNonFinite) {
  std::array<double, 9> scaled{2, 0, 0, 0, 2, 0, 0, 0, 2};
  Status status = checkRotation(scaled, "transforms.json: frames[3].transform_matrix");
  EXPECT_EQ(status.code(), StatusCode::InvalidData);
  EXPECT_NE(status.message().find("transforms.json: frames[3].transform_matrix: rotation part is not orthonormal"),
            std::string::npos)
      << status.message();

  std::array<double, 9> sheared{1, 1e-3, 0, 0, 1, 0, 0, 0, 1};  // 10× the tolerance
  EXPECT_NE(checkRotation(sheared, "m").message().find("not orthonormal"), std::string::npos);

  std::array<double, 9> mirrored{1, 0, 0, 0, 1, 0, 0, 0, -1};  // orthonormal, det −1
  status = checkRotation(mirrored, "m");
  EXPECT_FALSE(status.isOk());
  EXPECT_NE(status.message().find("determinant -1"), std::string::npos) << status.message();

  std::array<double, 9> nan{1, 0, 0, 0, NAN, 0, 0, 0, 1};
  EXPECT_NE(checkRotation(nan, "m").message().find("non-finite"), std::string::npos);
}

TEST(CameraRotation, NearestRotationIsOrthonormalAndClose) {
  std::array<double, 9> near = referenceCamera().rotation;
  near[0] += 5e-5;
  near[1] -= 3e-5;
  near[5] += 4e-5;
  std::array<double, 9> fixed = nearestRotation(near);
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      double dot =
          fixed[i * 3] * fixed[j * 3] + fixed[i * 3 + 1] * fixed[j * 3 + 1] + fixed[i * 3 + 2] * fixed[j * 3 + 2];
      EXPECT_NEAR(dot, i == j ? 1.0 : 0.0, 1e-15);
    }
  }
  for (int i = 0; i < 9; ++i) EXPECT_NEAR(fixed[i], near[i], 1e-4);
  std::array<double, 9> exact = referenceCamera().rotation;
  EXPECT_EQ(nearestRotation(exact), exact);
}

TEST(CameraIntrinsicsCheck, RejectsZeroFocalAndEmptySize) {
  CameraIntrinsics k{64, 48, 50, 50, 32, 24};
  EXPECT_TRUE(checkIntrinsics(k, "c").isOk());
  k.fy = 0;
  EXPECT_NE(checkIntrinsics(k, "c").message().find("focal length"), std::string::npos);
  k = {0, 48, 50, 50, 32, 24};
  EXPECT_NE(checkIntrinsics(k, "c").message().find("image size"), std::string::npos);
}

// A resized image's camera (--max-image-size) must see every point where the original did: the
// ray through a position in the resized image is the original's ray through the corresponding
// position (u · sx, v · sy), distortion and an off-centre principal point included.
TEST(ResizedIntrinsics, EveryRayStaysWhereItWas) {
  Camera original = referenceCamera();
  original.intrinsics = {120, 90, 100, 104, 61.3, 43.7, -0.12, 0.03, 0.001, -0.002};
  Camera resized = original;
  resized.intrinsics = resizedIntrinsics(original.intrinsics, 64, 48);
  const double sx = 64.0 / 120.0, sy = 48.0 / 90.0;
  EXPECT_EQ(resized.intrinsics.width, 64u);
  EXPECT_EQ(resized.intrinsics.height, 48u);
  EXPECT_DOUBLE_EQ(resized.intrinsics.cx, 61.3 * sx);  // corner convention: no half-pixel term
  EXPECT_DOUBLE_EQ(resized.intrinsics.cy, 43.7 * sy);
  EXPECT_EQ(resized.intrinsics.k1, -0.12);  // distortion acts on normalised coordinates
  EXPECT_EQ(resized.intrinsics.p2, -0.002);
  double worst = 0;
  for (double u = 0; u <= 120; u += 7.5) {
    for (double v = 0; v <= 90; v += 7.5) {
      const std::array<double, 3> a = pixelRayDirection(original, u, v);
      const std::array<double, 3> b = pixelRayDirection(resized, u * sx, v * sy);
      for (int c = 0; c < 3; ++c) worst = std::fmax(worst, std::fabs(a[c] - b[c]));
    }
  }
  EXPECT_LT(worst, 1e-12);
  // And back: a world point projects to the corresponding position.
  const std::array<double, 3> point = {3, 1.7, 2.2};
  double u0 = 0, v0 = 0, u1 = 0, v1 = 0;
  ASSERT_TRUE(projectToPixel(original, point, &u0, &v0));
  ASSERT_TRUE(projectToPixel(resized, point, &u1, &v1));
  EXPECT_NEAR(u1, u0 * sx, 1e-12);
  EXPECT_NEAR(v1, v0 * sy, 1e-12);
}

}  // namespace
}  // namespace lfm
