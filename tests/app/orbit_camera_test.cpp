#include "app/orbit_camera.h"

#include <gtest/gtest.h>

#include <cmath>

namespace lfm::app {
namespace {

using Vec = std::array<double, 3>;

// Camera coordinates of a world point: R^T (p − position), R = world_from_camera.
Vec toCamera(const renderer::ViewCamera& c, const Vec& p) {
  const Vec d{p[0] - c.position[0], p[1] - c.position[1], p[2] - c.position[2]};
  Vec out{};
  for (int col = 0; col < 3; ++col)
    for (int row = 0; row < 3; ++row) out[size_t(col)] += c.rotation[size_t(row * 3 + col)] * d[size_t(row)];
  return out;
}

// Pixel of a world point (OpenCV pinhole).
std::array<double, 2> project(const renderer::ViewCamera& c, const Vec& p) {
  const Vec q = toCamera(c, p);
  return {c.fx * q[0] / q[2] + c.cx, c.fy * q[1] / q[2] + c.cy};
}

Vec column(const renderer::ViewCamera& c, int col) {
  return {c.rotation[size_t(col)], c.rotation[size_t(3 + col)], c.rotation[size_t(6 + col)]};
}

double dot(const Vec& a, const Vec& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

OrbitCamera someOrbit() {
  OrbitCamera orbit;
  orbit.target = {0.5, -1.0, 2.0};
  orbit.distance = 4;
  orbit.yaw = 0.7;
  orbit.pitch = 0.3;
  return orbit;
}

TEST(OrbitCamera, RotationIsOrthonormalAndRightHanded) {
  for (double yaw : {-3.0, -1.0, 0.0, 0.4, 2.5})
    for (double pitch : {-kMaxPitch, -0.6, 0.0, 0.3, kMaxPitch}) {
      OrbitCamera orbit = someOrbit();
      orbit.yaw = yaw;
      orbit.pitch = pitch;
      const renderer::ViewCamera c = viewCamera(orbit, 320, 200);
      const Vec x = column(c, 0), y = column(c, 1), z = column(c, 2);
      EXPECT_NEAR(dot(x, x), 1, 1e-12);
      EXPECT_NEAR(dot(y, y), 1, 1e-12);
      EXPECT_NEAR(dot(z, z), 1, 1e-12);
      EXPECT_NEAR(dot(x, y), 0, 1e-12);
      EXPECT_NEAR(dot(y, z), 0, 1e-12);
      EXPECT_NEAR(dot(x, z), 0, 1e-12);
      // x × y = z for a right-handed (det +1) rotation.
      const Vec cross{x[1] * y[2] - x[2] * y[1], x[2] * y[0] - x[0] * y[2], x[0] * y[1] - x[1] * y[0]};
      EXPECT_NEAR(dot(cross, z), 1, 1e-12) << "yaw " << yaw << " pitch " << pitch;
      // +Z (world up) appears upwards in the image: camera y (down) has a negative z component.
      EXPECT_LT(y[2], 0) << "yaw " << yaw << " pitch " << pitch;
    }
}

TEST(OrbitCamera, LooksAtTheTargetFromTheDistance) {
  const OrbitCamera orbit = someOrbit();
  const renderer::ViewCamera c = viewCamera(orbit, 320, 200);
  const std::array<double, 2> pixel = project(c, orbit.target);
  EXPECT_NEAR(pixel[0], 160, 1e-9);
  EXPECT_NEAR(pixel[1], 100, 1e-9);
  EXPECT_NEAR(toCamera(c, orbit.target)[2], orbit.distance, 1e-12);
  EXPECT_EQ(c.width, 320u);
  EXPECT_EQ(c.height, 200u);
  // Vertical field of view from fy.
  EXPECT_NEAR(2 * std::atan(100 / c.fy), orbit.vertical_fov, 1e-12);
  // Yaw 0, pitch 0: the eye is on the +X side of the target.
  OrbitCamera level = orbit;
  level.yaw = level.pitch = 0;
  const Vec eye = eyePosition(level);
  EXPECT_NEAR(eye[0], orbit.target[0] + orbit.distance, 1e-12);
  EXPECT_NEAR(eye[1], orbit.target[1], 1e-12);
}

// Pixel extent of the box's corners: {min x, max x, min y, max y}; fails when one is behind.
std::array<double, 4> projectedBox(const renderer::ViewCamera& c, const Vec3& lo, const Vec3& hi) {
  std::array<double, 4> out{1e9, -1e9, 1e9, -1e9};
  for (int corner = 0; corner < 8; ++corner) {
    const Vec p{corner & 1 ? hi.x : lo.x, corner & 2 ? hi.y : lo.y, corner & 4 ? hi.z : lo.z};
    EXPECT_GT(toCamera(c, p)[2], 0) << "corner behind the camera";
    const std::array<double, 2> pixel = project(c, p);
    out = {std::min(out[0], pixel[0]), std::max(out[1], pixel[0]), std::min(out[2], pixel[1]),
           std::max(out[3], pixel[1])};
  }
  return out;
}

TEST(OrbitCamera, FramingPutsTheBoundsInsideTheView) {
  const Vec3 lo{-3, 1, 0}, hi{1, 2, 5};  // an elongated box off the origin
  for (uint32_t width : {100u, 400u, 1600u}) {
    for (double yaw : {0.0, 1.3, -2.4}) {
      OrbitCamera orbit;
      orbit.yaw = yaw;
      orbit.pitch = 0.5;
      frameBounds(&orbit, lo, hi, width / 400.0);
      const std::array<double, 4> box = projectedBox(viewCamera(orbit, width, 400), lo, hi);
      EXPECT_GE(box[0], 0) << width << " " << yaw;
      EXPECT_LE(box[1], width) << width << " " << yaw;
      EXPECT_GE(box[2], 0) << width << " " << yaw;
      EXPECT_LE(box[3], 400) << width << " " << yaw;
    }
  }
}

TEST(OrbitCamera, FramingFillsTheNarrowerSideWithACube) {
  const Vec3 lo{1, 1, 1}, hi{3, 3, 3};
  for (uint32_t width : {100u, 400u, 1600u}) {
    OrbitCamera orbit;
    orbit.yaw = 0.4;
    orbit.pitch = 0.2;
    frameBounds(&orbit, lo, hi, width / 400.0);
    const std::array<double, 4> box = projectedBox(viewCamera(orbit, width, 400), lo, hi);
    // The bounding sphere touches the narrower side up to the 10 % margin; the cube inside it
    // spans well over half of it, and is centred.
    const double narrow = std::min(width, 400u);
    const double span = width < 400 ? box[1] - box[0] : box[3] - box[2];
    EXPECT_GT(span / narrow, 0.5) << width;
    EXPECT_LT(span / narrow, 1.0) << width;
    EXPECT_NEAR(0.5 * (box[0] + box[1]), width / 2.0, 0.1 * width);
  }
}

TEST(OrbitCamera, PitchIsClampedAwayFromThePoles) {
  OrbitCamera orbit = someOrbit();
  rotate(&orbit, 0, 1e6);
  EXPECT_DOUBLE_EQ(orbit.pitch, kMaxPitch);
  EXPECT_LT(orbit.pitch, M_PI / 2);
  rotate(&orbit, 0, -1e7);
  EXPECT_DOUBLE_EQ(orbit.pitch, -kMaxPitch);
  // Still a valid camera at the clamp: finite and orthonormal.
  const renderer::ViewCamera c = viewCamera(orbit, 64, 64);
  for (double r : c.rotation) EXPECT_TRUE(std::isfinite(r));
  EXPECT_NEAR(dot(column(c, 0), column(c, 0)), 1, 1e-9);
}

TEST(OrbitCamera, DragRightTurnsYawAndKeepsItInRange) {
  OrbitCamera orbit = someOrbit();
  const double before = orbit.yaw;
  rotate(&orbit, 10, 0, 0.01);
  EXPECT_NEAR(orbit.yaw, before - 0.1, 1e-12);
  rotate(&orbit, 1e5, 0, 0.01);
  EXPECT_LE(std::abs(orbit.yaw), M_PI + 1e-12);
}

TEST(OrbitCamera, ZoomStaysWithinLimits) {
  OrbitCamera orbit;
  frameBounds(&orbit, {-1, -1, -1}, {1, 1, 1}, 1.0);
  const double framed = orbit.distance;
  zoom(&orbit, 1);
  EXPECT_NEAR(orbit.distance, framed * 0.9, 1e-12);
  zoom(&orbit, -2);
  EXPECT_NEAR(orbit.distance, framed / 0.9, 1e-12);
  zoom(&orbit, 1000);
  EXPECT_DOUBLE_EQ(orbit.distance, orbit.min_distance);
  zoom(&orbit, -1000);
  EXPECT_DOUBLE_EQ(orbit.distance, orbit.max_distance);
  EXPECT_NEAR(orbit.min_distance, framed / 20, 1e-12);
  EXPECT_NEAR(orbit.max_distance, framed * 20, 1e-12);
}

TEST(OrbitCamera, PanMovesTheTargetInTheViewPlaneWithTheCursor) {
  OrbitCamera orbit = someOrbit();
  const renderer::ViewCamera before = viewCamera(orbit, 400, 300);
  const Vec old_target = orbit.target;
  pan(&orbit, 30, -20, 300);
  // The displacement is perpendicular to the view direction: the distance is unchanged.
  const Vec moved{orbit.target[0] - old_target[0], orbit.target[1] - old_target[1], orbit.target[2] - old_target[2]};
  EXPECT_NEAR(dot(moved, column(before, 2)), 0, 1e-12);
  EXPECT_GT(dot(moved, moved), 0);
  // The old target (a point at the target's depth) follows the cursor: 30 px right, 20 px up.
  const renderer::ViewCamera after = viewCamera(orbit, 400, 300);
  const std::array<double, 2> pixel = project(after, old_target);
  EXPECT_NEAR(pixel[0], 200 + 30, 1e-6);
  EXPECT_NEAR(pixel[1], 150 - 20, 1e-6);
}

TEST(OrbitCamera, OrbitFromViewKeepsEyeAndDirection) {
  OrbitCamera orbit = someOrbit();
  const renderer::ViewCamera c = viewCamera(orbit, 200, 100);
  const OrbitCamera back = orbitFromView(c, orbit.target);
  EXPECT_NEAR(back.yaw, orbit.yaw, 1e-9);
  EXPECT_NEAR(back.pitch, orbit.pitch, 1e-9);
  EXPECT_NEAR(back.distance, orbit.distance, 1e-9);
  EXPECT_NEAR(back.vertical_fov, orbit.vertical_fov, 1e-9);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(back.target[size_t(i)], orbit.target[size_t(i)], 1e-9);
}

TEST(OrbitCamera, ResizedViewKeepsTheVerticalFieldOfView) {
  renderer::ViewCamera c;
  c.width = 96, c.height = 96, c.fx = 130, c.fy = 130, c.cx = 50, c.cy = 46;
  const renderer::ViewCamera r = resizedView(c, 400, 192);
  EXPECT_DOUBLE_EQ(r.fy, 260);
  EXPECT_DOUBLE_EQ(r.fx, 260);
  EXPECT_DOUBLE_EQ(r.cx, 200 + 4);
  EXPECT_DOUBLE_EQ(r.cy, 96 - 4);
  EXPECT_EQ(r.width, 400u);
  const renderer::ViewCamera same = resizedView(c, 96, 96);
  EXPECT_DOUBLE_EQ(same.cx, c.cx);
  EXPECT_DOUBLE_EQ(same.fx, c.fx);
}

const UpAxis kEveryAxis[] = {{0, 1}, {0, -1}, {1, 1}, {1, -1}, {2, 1}, {2, -1}};

// Around every axis: the view is a rotation, looks at the target from the distance, and shows
// the axis upwards (camera −y is the axis tilted by the pitch, never sideways: right ⟂ axis).
TEST(OrbitCamera, EveryUpAxisAppearsUpwards) {
  for (const UpAxis& up : kEveryAxis) {
    SCOPED_TRACE(upAxisName(up));
    const Vec axis = upVector(up);
    for (double yaw : {-2.0, 0.0, 0.9})
      for (double pitch : {-1.2, 0.0, 0.35, kMaxPitch}) {
        OrbitCamera orbit = someOrbit();
        orbit.up = up;
        orbit.yaw = yaw;
        orbit.pitch = pitch;
        const renderer::ViewCamera c = viewCamera(orbit, 320, 200);
        const Vec x = column(c, 0), y = column(c, 1), z = column(c, 2);
        const Vec cross{x[1] * y[2] - x[2] * y[1], x[2] * y[0] - x[0] * y[2], x[0] * y[1] - x[1] * y[0]};
        EXPECT_NEAR(dot(cross, z), 1, 1e-12);
        EXPECT_NEAR(dot(x, axis), 0, 1e-12) << "the horizon is level: no roll about the view";
        EXPECT_NEAR(-dot(y, axis), std::cos(pitch), 1e-12) << "up in the image is the axis";
        EXPECT_NEAR(-dot(z, axis), std::sin(pitch), 1e-12) << "pitch is the elevation above the plane across it";
        const Vec at = toCamera(c, orbit.target);
        EXPECT_NEAR(at[0], 0, 1e-9);
        EXPECT_NEAR(at[1], 0, 1e-9);
        EXPECT_NEAR(at[2], orbit.distance, 1e-9);
      }
  }
}

// (ahead, side, up) is right-handed for every axis, and +z's is the world's.
TEST(OrbitCamera, OrbitAxesAreRightHanded) {
  for (const UpAxis& up : kEveryAxis) {
    const OrbitAxes a = orbitAxes(up);
    const Vec cross{a.ahead[1] * a.side[2] - a.ahead[2] * a.side[1], a.ahead[2] * a.side[0] - a.ahead[0] * a.side[2],
                    a.ahead[0] * a.side[1] - a.ahead[1] * a.side[0]};
    EXPECT_EQ(cross, a.up) << upAxisName(up);
    EXPECT_EQ(a.up, upVector(up));
  }
  EXPECT_EQ(orbitAxes(UpAxis{}).ahead, (Vec{1, 0, 0}));
  EXPECT_EQ(orbitAxes(UpAxis{}).side, (Vec{0, 1, 0}));
}

// Looking exactly along the axis (pitch ±90°, beyond what rotate allows) still gives a finite
// rotation: right is the yaw's.
TEST(OrbitCamera, LookingAlongTheUpAxisIsNotNaN) {
  for (const UpAxis& up : kEveryAxis) {
    for (double pitch : {M_PI / 2, -M_PI / 2}) {
      OrbitCamera orbit = someOrbit();
      orbit.up = up;
      orbit.pitch = pitch;
      const renderer::ViewCamera c = viewCamera(orbit, 64, 48);
      for (double value : c.rotation) EXPECT_TRUE(std::isfinite(value)) << upAxisName(up) << " pitch " << pitch;
      const Vec x = column(c, 0), y = column(c, 1);
      EXPECT_NEAR(dot(x, x), 1, 1e-12);
      EXPECT_NEAR(dot(y, y), 1, 1e-12);
      EXPECT_NEAR(dot(x, y), 0, 1e-12);
      // A captured camera looking straight along the axis turns into a finite orbit too.
      const OrbitCamera back = orbitFromView(c, orbit.target, up);
      EXPECT_TRUE(std::isfinite(back.yaw) && std::isfinite(back.pitch)) << upAxisName(up);
      EXPECT_NEAR(std::abs(back.pitch), kMaxPitch, 1e-12);
    }
  }
}

// orbitFromView around any axis keeps the captured eye and view direction.
TEST(OrbitCamera, OrbitFromViewAroundEveryAxis) {
  for (const UpAxis& up : kEveryAxis) {
    OrbitCamera orbit = someOrbit();
    orbit.up = up;
    const renderer::ViewCamera c = viewCamera(orbit, 320, 200);
    const OrbitCamera back = orbitFromView(c, orbit.target, up);
    EXPECT_EQ(back.up, up);
    EXPECT_NEAR(back.yaw, orbit.yaw, 1e-9) << upAxisName(up);
    EXPECT_NEAR(back.pitch, orbit.pitch, 1e-9) << upAxisName(up);
    const Vec eye = eyePosition(back), expected = eyePosition(orbit);
    for (size_t i = 0; i < 3; ++i) EXPECT_NEAR(eye[i], expected[i], 1e-9) << upAxisName(up);
  }
}

// The +Z orbit is the one of before --up, bit for bit (goldens and figures keep their camera):
// the formulas of that code, written out here.
TEST(OrbitCamera, PlusZIsTheOrbitOfBefore) {
  for (double yaw : {-3.0, -1.1, 0.0, 0.7, 2.5})
    for (double pitch : {-kMaxPitch, -0.4, 0.0, 0.35, kMaxPitch}) {
      OrbitCamera orbit = someOrbit();
      orbit.yaw = yaw;
      orbit.pitch = pitch;
      const renderer::ViewCamera c = viewCamera(orbit, 320, 200);
      const Vec forward{-std::cos(pitch) * std::cos(yaw), -std::cos(pitch) * std::sin(yaw), -std::sin(pitch)};
      Vec right{forward[1], -forward[0], 0};  // forward × (0, 0, 1)
      const double length = std::sqrt(dot(right, right));
      for (double& v : right) v *= 1.0 / length;
      for (size_t r = 0; r < 3; ++r) {
        EXPECT_EQ(c.rotation[r * 3 + 0], right[r]);
        EXPECT_EQ(c.rotation[r * 3 + 2], forward[r]);
      }
    }
}

}  // namespace
}  // namespace lfm::app
