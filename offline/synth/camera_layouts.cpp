#include "offline/synth/camera_layouts.h"

#include <algorithm>
#include <cmath>
#include <random>

namespace lfm {

namespace {

constexpr double kPiD = 3.14159265358979323846;
constexpr double kGoldenAngle = 2.39996322972865332;  // π (3 − √5)
constexpr double kRingElevationDegrees = 30.0;
constexpr uint32_t kDrawsBeforeRelaxing = 1000;

using Vec3d = std::array<double, 3>;

Vec3d sub(const Vec3d& a, const Vec3d& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
double dot(const Vec3d& a, const Vec3d& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
Vec3d cross(const Vec3d& a, const Vec3d& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
Vec3d normalized(const Vec3d& a) {
  double len = std::sqrt(dot(a, a));
  return {a[0] / len, a[1] / len, a[2] / len};
}

Vec3d unitFromHeight(double z, double azimuth) {
  double s = std::sqrt(std::max(0.0, 1.0 - z * z));
  return {s * std::cos(azimuth), s * std::sin(azimuth), z};
}

Camera cameraAlong(const CameraRig& rig, const Vec3d& unit_direction) {
  double d = orbitDistance(rig);
  return lookAtCamera(rig, {rig.target[0] + d * unit_direction[0], rig.target[1] + d * unit_direction[1],
                            rig.target[2] + d * unit_direction[2]});
}

// Fibonacci points with heights evenly spaced in (z_low, z_high); cell centres so no view
// lands exactly on a pole (where "up" is undefined).
std::vector<Camera> fibonacciCameras(const CameraRig& rig, uint32_t count, double z_low, double z_high) {
  std::vector<Camera> cameras;
  cameras.reserve(count);
  for (uint32_t i = 0; i < count; ++i) {
    double z = z_high - (z_high - z_low) * (double(i) + 0.5) / double(count);
    cameras.push_back(cameraAlong(rig, unitFromHeight(z, double(i) * kGoldenAngle)));
  }
  return cameras;
}

Vec3d viewDirection(const CameraRig& rig, const Camera& camera) { return normalized(sub(camera.position, rig.target)); }

Vec3d randomDirection(CameraLayout domain, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  double azimuth = 2.0 * kPiD * uniform(rng);
  switch (domain) {
    case CameraLayout::Sphere: return unitFromHeight(2.0 * uniform(rng) - 1.0, azimuth);
    case CameraLayout::Ring: return unitFromHeight(std::sin(kRingElevationDegrees * kPiD / 180.0), azimuth);
    case CameraLayout::Hemisphere: break;
  }
  // Uniform in area over the hemisphere, staying slightly above the horizon like the training views.
  return unitFromHeight(0.02 + 0.98 * uniform(rng), azimuth);
}

bool farFromAll(const Vec3d& direction, const std::vector<Vec3d>& others, double min_cos) {
  return std::all_of(others.begin(), others.end(), [&](const Vec3d& o) { return dot(direction, o) < min_cos; });
}

}  // namespace

double orbitDistance(const CameraRig& rig) {
  double aspect = rig.height > 0 ? double(rig.width) / double(rig.height) : 1.0;
  double half_y = 0.5 * rig.fov_y_degrees * kPiD / 180.0;
  double half_x = std::atan(std::tan(half_y) * aspect);
  return rig.margin * rig.object_radius / std::sin(std::min(half_x, half_y));
}

Camera lookAtCamera(const CameraRig& rig, const Vec3d& eye) {
  Vec3d forward = normalized(sub(rig.target, eye));
  Vec3d up{0, 0, 1};
  if (std::abs(dot(forward, up)) > 0.9999) up = {0, 1, 0};  // looking straight up or down
  Vec3d right = normalized(cross(forward, up));
  Vec3d down = cross(forward, right);
  Camera camera;
  // Columns of world_from_camera are the camera axes in world space: x right, y down, z forward.
  camera.rotation = {right[0], down[0], forward[0], right[1], down[1], forward[1], right[2], down[2], forward[2]};
  camera.position = eye;
  CameraIntrinsics& k = camera.intrinsics;
  k.width = rig.width;
  k.height = rig.height;
  k.fy = 0.5 * double(rig.height) / std::tan(0.5 * rig.fov_y_degrees * kPiD / 180.0);
  k.fx = k.fy;  // square pixels
  k.cx = 0.5 * double(rig.width);
  k.cy = 0.5 * double(rig.height);
  return camera;
}

std::vector<Camera> fibonacciHemisphereCameras(const CameraRig& rig, uint32_t count) {
  return fibonacciCameras(rig, count, 0.0, 1.0);
}

std::vector<Camera> fibonacciSphereCameras(const CameraRig& rig, uint32_t count) {
  return fibonacciCameras(rig, count, -1.0, 1.0);
}

std::vector<Camera> turntableRingCameras(const CameraRig& rig, uint32_t count, double elevation_degrees) {
  std::vector<Camera> cameras;
  cameras.reserve(count);
  double z = std::sin(elevation_degrees * kPiD / 180.0);
  for (uint32_t i = 0; i < count; ++i) {
    cameras.push_back(cameraAlong(rig, unitFromHeight(z, 2.0 * kPiD * double(i) / double(std::max(count, 1u)))));
  }
  return cameras;
}

std::vector<Camera> layoutCameras(const CameraRig& rig, CameraLayout layout, uint32_t count) {
  switch (layout) {
    case CameraLayout::Sphere: return fibonacciSphereCameras(rig, count);
    case CameraLayout::Ring: return turntableRingCameras(rig, count, kRingElevationDegrees);
    case CameraLayout::Hemisphere: break;
  }
  return fibonacciHemisphereCameras(rig, count);
}

std::vector<Camera> randomNovelCameras(const CameraRig& rig, const NovelViewOptions& options,
                                       const std::vector<Camera>& avoid) {
  std::mt19937_64 rng(options.seed * 0x9e3779b97f4a7c15ull + 0x632be59bd9b4e019ull);
  std::vector<Vec3d> taken;
  for (const Camera& c : avoid) taken.push_back(viewDirection(rig, c));
  std::vector<Camera> cameras;
  double separation = options.min_separation_degrees;
  uint32_t failures = 0;
  while (cameras.size() < options.count) {
    Vec3d direction = randomDirection(options.domain, rng);
    // Never accept an exact repeat, however far the separation has been relaxed.
    double min_cos = std::min(std::cos(separation * kPiD / 180.0), 1.0 - 1e-9);
    if (!farFromAll(direction, taken, min_cos)) {
      if (++failures == kDrawsBeforeRelaxing) separation *= 0.5, failures = 0;
      continue;
    }
    taken.push_back(direction);
    cameras.push_back(cameraAlong(rig, direction));
  }
  return cameras;
}

}  // namespace lfm
