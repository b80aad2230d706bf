// The up axis: names, snapping a direction to its nearest axis, and the mean up of cameras.
#include "offline/capture/up_axis.h"

#include <gtest/gtest.h>

#include <cmath>

namespace lfm {
namespace {

TEST(UpAxis, NamesRoundTripAndBareLettersArePositive) {
  for (int axis = 0; axis < 3; ++axis) {
    for (int sign : {1, -1}) {
      const UpAxis up{axis, sign};
      const std::optional<UpAxis> parsed = parseUpAxis(upAxisName(up));
      ASSERT_TRUE(parsed.has_value()) << upAxisName(up);
      EXPECT_EQ(*parsed, up);
      EXPECT_EQ(upVector(up)[size_t(axis)], sign);
    }
  }
  EXPECT_EQ(upAxisName(UpAxis{}), "+z");
  EXPECT_EQ(parseUpAxis("y"), (UpAxis{1, 1}));
  EXPECT_EQ(parseUpAxis("-y"), (UpAxis{1, -1}));
  for (const char* bad : {"", "+", "-", "w", "xy", "+Z", "--z", "auto"}) EXPECT_FALSE(parseUpAxis(bad)) << bad;
}

TEST(UpAxis, NearestAxisIsTheLargestComponent) {
  EXPECT_EQ(nearestUpAxis({0.1, -0.9, 0.3}), (UpAxis{1, -1}));
  EXPECT_EQ(nearestUpAxis({0.6, 0.1, -0.5}), (UpAxis{0, 1}));
  EXPECT_EQ(nearestUpAxis({0.5, 0.5, 0}), (UpAxis{0, 1}));  // a tie goes to the first axis
  EXPECT_FALSE(nearestUpAxis({0, 0, 0}));
  EXPECT_FALSE(nearestUpAxis({NAN, 1, 0}));
  EXPECT_FALSE(nearestUpAxis({0, INFINITY, 0}));
}

// A camera at `eye` looking at the origin with `up` held up (OpenCV axes: y down).
CaptureFrame lookingAtOrigin(const std::array<double, 3>& eye, const std::array<double, 3>& up) {
  auto normalised = [](std::array<double, 3> v) {
    const double n = std::hypot(v[0], v[1], v[2]);
    return std::array<double, 3>{v[0] / n, v[1] / n, v[2] / n};
  };
  auto cross = [](const std::array<double, 3>& a, const std::array<double, 3>& b) {
    return std::array<double, 3>{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
  };
  const std::array<double, 3> forward = normalised({-eye[0], -eye[1], -eye[2]});
  const std::array<double, 3> right = normalised(cross(forward, up));
  const std::array<double, 3> down = cross(forward, right);
  CaptureFrame frame;
  frame.camera.position = eye;
  for (size_t r = 0; r < 3; ++r) {
    frame.camera.rotation[r * 3 + 0] = right[r];
    frame.camera.rotation[r * 3 + 1] = down[r];
    frame.camera.rotation[r * 3 + 2] = forward[r];
  }
  return frame;
}

// Cameras all around an object, held with world −Y up (as COLMAP reconstructions often are):
// "-y", though each camera's own up leans towards the object.
TEST(UpAxis, MeanCameraUpOfARingOfCameras) {
  std::vector<CaptureFrame> minus_y, plus_z;
  for (int i = 0; i < 12; ++i) {
    const double a = 2 * M_PI * i / 12;
    minus_y.push_back(lookingAtOrigin({4 * std::cos(a), -2.5, 4 * std::sin(a)}, {0, -1, 0}));
    plus_z.push_back(lookingAtOrigin({4 * std::cos(a), 4 * std::sin(a), 2.5}, {0, 0, 1}));
  }
  EXPECT_EQ(meanCameraUpAxis(minus_y), (UpAxis{1, -1}));
  EXPECT_EQ(meanCameraUpAxis(plus_z), (UpAxis{2, 1}));
  EXPECT_FALSE(meanCameraUpAxis({}));
  // Two cameras held opposite ways: no up at all rather than a random one.
  EXPECT_FALSE(meanCameraUpAxis({lookingAtOrigin({4, 0, 0}, {0, 0, 1}), lookingAtOrigin({4, 0, 0}, {0, 0, -1})}));
}

}  // namespace
}  // namespace lfm
