// The benchmark's camera path: silhouette coverage on known shapes, and framing that brings the
// object to a third of the frame without cutting it off.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "app/bench_orbit.h"

namespace lfm::app {
namespace {

// A square of side `side` in the plane z = 0 centred at the origin, two triangles, one segment.
LfmFile square(float side) {
  LfmFile file;
  const float h = side / 2;
  file.geometry.positions = {-h, -h, 0, h, -h, 0, h, h, 0, -h, h, 0};
  file.geometry.indices = {0, 1, 2, 0, 2, 3};
  Segment segment;
  segment.first_triangle = 0;
  segment.triangle_count = 2;
  segment.bounds_min = {-h, -h, 0};
  segment.bounds_max = {h, h, 0};
  file.segments.push_back(segment);
  return file;
}

// Looking straight down at the square from above, so its projection is a square of known size.
renderer::ViewCamera topDown(double distance, uint32_t size) {
  renderer::ViewCamera camera;
  camera.width = camera.height = size;
  camera.fx = camera.fy = size;  // 1 world unit at distance 1 spans `size` pixels
  camera.cx = camera.cy = size / 2.0;
  camera.position = {0, 0, distance};
  camera.rotation = {1, 0, 0, 0, -1, 0, 0, 0, -1};  // x right, y down = −world y, forward = −world z
  return camera;
}

TEST(BenchOrbit, CoverageOfASquareIsItsProjectedArea) {
  const LfmFile file = square(1.0f);
  // At distance 2 the unit square spans size/2 pixels: a quarter of the image. A 64² grid resolves
  // the edge to 1/64 of the side, so the fraction is within 2 × 1/64 · 1/2 of 0.25.
  EXPECT_NEAR(silhouetteCoverage(file.geometry, topDown(2.0, 256), 64, 64), 0.25, 1.0 / 64);
  // Closer than 1: the square fills the image.
  EXPECT_DOUBLE_EQ(silhouetteCoverage(file.geometry, topDown(0.5, 256), 64, 64), 1.0);
  // Behind the camera: nothing.
  renderer::ViewCamera away = topDown(2.0, 256);
  away.rotation = {1, 0, 0, 0, 1, 0, 0, 0, 1};  // looking up, +z
  EXPECT_EQ(silhouetteCoverage(file.geometry, away, 64, 64), 0.0);
}

TEST(BenchOrbit, DegenerateTrianglesCoverNothing) {
  LfmFile file = square(1.0f);
  file.geometry.positions = {0, 0, 0, 1, 1, 0, 2, 2, 0, 3, 3, 0};  // all on a line
  EXPECT_EQ(silhouetteCoverage(file.geometry, topDown(2.0, 128), 64, 64), 0.0);
}

TEST(BenchOrbit, FramingReachesAThirdOfTheFrameForABox) {
  // A closed cube of side 1: seen from 30 degrees up it covers a solid silhouette.
  LfmFile file;
  file.geometry.positions = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 0, 0, 1, 1, 0, 1, 1, 1, 1, 0, 1, 1};
  file.geometry.indices = {0, 2, 1, 0, 3, 2, 4, 5, 6, 4, 6, 7, 0, 1, 5, 0, 5, 4,
                           1, 2, 6, 1, 6, 5, 2, 3, 7, 2, 7, 6, 3, 0, 4, 3, 4, 7};
  Segment segment;
  segment.triangle_count = 12;
  segment.bounds_min = {0, 0, 0};
  segment.bounds_max = {1, 1, 1};
  file.segments.push_back(segment);
  const BenchOrbit orbit = frameOrbit(file, 1024, 768);
  // frameOrbit stops within 3 % of the target (its tolerance) on the quarter-size estimate.
  EXPECT_NEAR(orbit.coverage, kOrbitTargetCoverage, 0.03 * kOrbitTargetCoverage + 1e-9);
  EXPECT_LE(orbit.sphere_fraction, 1.0 + 1e-9);
  // Every stop looks at the centre from the same distance.
  for (uint32_t stop : {0u, 5u, 17u}) {
    const renderer::ViewCamera camera = orbitCamera(orbit, 1024, 768, stop);
    const double d = std::hypot(camera.position[0] - 0.5, camera.position[1] - 0.5, camera.position[2] - 0.5);
    EXPECT_NEAR(d, orbit.distance, 1e-9);
    // forward (third column of world_from_camera) points at the centre
    const double f[3] = {camera.rotation[2], camera.rotation[5], camera.rotation[8]};
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(f[i], (0.5 - camera.position[i]) / d, 1e-9);
  }
}

TEST(BenchOrbit, AThinObjectIsNotCutOff) {
  // A long thin sliver cannot cover a third of the frame without leaving it: the camera stops
  // where a vertex would leave the image, and the coverage stays below the target.
  LfmFile file = square(1.0f);
  file.geometry.positions = {-0.5f, -0.01f, 0, 0.5f, -0.01f, 0, 0.5f, 0.01f, 0, -0.5f, 0.01f, 0};
  file.segments[0].bounds_min = {-0.5f, -0.01f, 0};
  file.segments[0].bounds_max = {0.5f, 0.01f, 0};
  const BenchOrbit orbit = frameOrbit(file, 1024, 768);
  EXPECT_LT(orbit.coverage, kOrbitTargetCoverage);
  EXPECT_GT(orbit.coverage, 0.0);
  for (uint32_t stop = 0; stop < kOrbitStops; ++stop)
    EXPECT_TRUE(projectsInside(file.geometry, orbitCamera(orbit, 1024, 768, stop))) << "stop " << stop;
  // … and it is as close as that allows: 2 % closer, some stop cuts it off.
  BenchOrbit closer = orbit;
  closer.distance *= 0.98;
  bool cut = false;
  for (uint32_t stop = 0; stop < kOrbitStops; ++stop)
    cut = cut || !projectsInside(file.geometry, orbitCamera(closer, 1024, 768, stop));
  EXPECT_TRUE(cut);
}

TEST(BenchOrbit, ProjectsInsideRejectsPointsOutsideOrBehind) {
  const LfmFile file = square(1.0f);
  EXPECT_TRUE(projectsInside(file.geometry, topDown(2.0, 256)));
  EXPECT_FALSE(projectsInside(file.geometry, topDown(0.4, 256)));  // the corners leave the image
  renderer::ViewCamera away = topDown(2.0, 256);
  away.rotation = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  EXPECT_FALSE(projectsInside(file.geometry, away));
}

// Around every axis, each stop is 30 degrees above the plane across it, with the axis upwards in
// the image and a level horizon; +Z's stops are those of before --up, bit for bit.
TEST(BenchOrbit, StopsCircleTheUpAxis) {
  const LfmFile file = square(1.0f);
  for (const UpAxis& up : {UpAxis{0, 1}, UpAxis{0, -1}, UpAxis{1, 1}, UpAxis{1, -1}, UpAxis{2, 1}, UpAxis{2, -1}}) {
    SCOPED_TRACE(upAxisName(up));
    const BenchOrbit orbit = frameOrbit(file, 320, 240, up);
    EXPECT_EQ(orbit.up, up);
    const std::array<double, 3> axis = upVector(up);
    for (uint32_t stop = 0; stop < kOrbitStops; stop += 5) {
      const renderer::ViewCamera c = orbitCamera(orbit, 320, 240, stop);
      double to_eye_up = 0, right_up = 0, down_up = 0;
      for (int i = 0; i < 3; ++i) {
        to_eye_up += (c.position[i] - orbit.centre[i]) * axis[size_t(i)] / orbit.distance;
        right_up += c.rotation[size_t(i * 3)] * axis[size_t(i)];
        down_up += c.rotation[size_t(i * 3 + 1)] * axis[size_t(i)];
      }
      EXPECT_NEAR(to_eye_up, std::sin(kOrbitElevationDegrees * std::numbers::pi / 180), 1e-12);
      EXPECT_NEAR(right_up, 0, 1e-12);
      EXPECT_NEAR(down_up, -std::cos(kOrbitElevationDegrees * std::numbers::pi / 180), 1e-12);
      for (double value : c.rotation) EXPECT_TRUE(std::isfinite(value));
    }
  }
  const BenchOrbit z = frameOrbit(file, 320, 240);
  for (uint32_t stop = 0; stop < kOrbitStops; ++stop) {
    const renderer::ViewCamera c = orbitCamera(z, 320, 240, stop);
    const double azimuth = 2 * std::numbers::pi * stop / kOrbitStops;
    const double elevation = kOrbitElevationDegrees * std::numbers::pi / 180;
    const double forward[3] = {-(std::cos(elevation) * std::cos(azimuth)), -(std::cos(elevation) * std::sin(azimuth)),
                               -std::sin(elevation)};
    double right[3] = {forward[1], -forward[0], 0};  // the code of before --up: forward × (0, 0, 1)
    const double length = std::hypot(right[0], right[1]);
    for (double& value : right) value /= length;
    for (int r = 0; r < 3; ++r) {
      EXPECT_EQ(c.rotation[size_t(r * 3)], right[r]) << "stop " << stop;
      EXPECT_EQ(c.rotation[size_t(r * 3 + 2)], forward[r]) << "stop " << stop;
    }
  }
}

}  // namespace
}  // namespace lfm::app
