#include "app/bench_orbit.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

namespace lfm::app {
namespace {

constexpr uint32_t kFramingStops = 8;      // stops averaged by frameOrbit
constexpr uint32_t kFramingDownscale = 4;  // coverage sampled at a quarter of the frame size
constexpr int kFramingIterations = 6;
constexpr double kFramingTolerance = 0.03;  // relative, on the coverage

double focalFor(uint32_t height) { return 0.5 * height / std::tan(0.5 * kOrbitFovYDegrees * std::numbers::pi / 180); }

// Distance at which a sphere of `radius` projects to `fraction` of the image height: its
// silhouette has half-angle asin(r / d), i.e. tan(half-angle) = fraction · height / (2 f).
double distanceForSphereFraction(double radius, double fraction) {
  return radius / std::sin(std::atan(fraction * std::tan(0.5 * kOrbitFovYDegrees * std::numbers::pi / 180)));
}

// Whether every vertex lies in front of the camera and projects inside the image at every stop
// of the path: the object is never cut off.
bool insideAtEveryStop(const LfmFile& file, const BenchOrbit& orbit, uint32_t width, uint32_t height) {
  for (uint32_t s = 0; s < kOrbitStops; ++s)
    if (!projectsInside(file.geometry, orbitCamera(orbit, width, height, s))) return false;
  return true;
}

// The closest distance at which the object is not cut off: bisection between the sphere framing
// (always inside) and the centre (never).
double closestUncutDistance(const LfmFile& file, BenchOrbit orbit, uint32_t width, uint32_t height) {
  double inside = distanceForSphereFraction(orbit.radius, 1.0), outside = 0;
  for (int i = 0; i < 30; ++i) {
    orbit.distance = 0.5 * (inside + outside);
    (insideAtEveryStop(file, orbit, width, height) ? inside : outside) = orbit.distance;
  }
  return inside;
}

double meanCoverage(const LfmFile& file, const BenchOrbit& orbit, uint32_t width, uint32_t height) {
  const uint32_t w = std::max(1u, width / kFramingDownscale), h = std::max(1u, height / kFramingDownscale);
  double sum = 0;
  for (uint32_t s = 0; s < kFramingStops; ++s)
    sum += silhouetteCoverage(file.geometry, orbitCamera(orbit, width, height, s * kOrbitStops / kFramingStops), w, h);
  return sum / kFramingStops;
}

}  // namespace

bool projectsInside(const Geometry& geometry, const renderer::ViewCamera& camera) {
  const double margin = kOrbitMargin * std::min(camera.width, camera.height);
  for (uint32_t v = 0; v < geometry.vertexCount(); ++v) {
    double d[3], c[3] = {0, 0, 0};
    for (int i = 0; i < 3; ++i) d[i] = geometry.positions[v * 3 + i] - camera.position[i];
    for (int r = 0; r < 3; ++r)
      for (int i = 0; i < 3; ++i) c[r] += camera.rotation[i * 3 + r] * d[i];
    if (!(c[2] > 1e-9)) return false;
    const double x = camera.fx * c[0] / c[2] + camera.cx, y = camera.fy * c[1] / c[2] + camera.cy;
    if (x < margin || y < margin || x > camera.width - margin || y > camera.height - margin) return false;
  }
  return true;
}

double silhouetteCoverage(const Geometry& geometry, const renderer::ViewCamera& camera, uint32_t sample_width,
                          uint32_t sample_height) {
  if (sample_width == 0 || sample_height == 0 || camera.width == 0 || camera.height == 0) return 0;
  const uint32_t vertex_count = geometry.vertexCount();
  std::vector<double> px(vertex_count), py(vertex_count);
  std::vector<bool> in_front(vertex_count);
  for (uint32_t v = 0; v < vertex_count; ++v) {
    double d[3], c[3] = {0, 0, 0};
    for (int i = 0; i < 3; ++i) d[i] = geometry.positions[v * 3 + i] - camera.position[i];
    for (int r = 0; r < 3; ++r)
      for (int i = 0; i < 3; ++i) c[r] += camera.rotation[i * 3 + r] * d[i];  // camera_from_world = Rᵀ
    in_front[v] = c[2] > 1e-9;
    // Sample-grid coordinates: camera pixel x maps to x · sample_width / width.
    px[v] = in_front[v] ? (camera.fx * c[0] / c[2] + camera.cx) * sample_width / camera.width : 0;
    py[v] = in_front[v] ? (camera.fy * c[1] / c[2] + camera.cy) * sample_height / camera.height : 0;
  }
  std::vector<uint8_t> covered(size_t(sample_width) * sample_height, 0);
  for (uint32_t t = 0; t < geometry.triangleCount(); ++t) {
    const uint32_t a = geometry.indices[t * 3], b = geometry.indices[t * 3 + 1], c = geometry.indices[t * 3 + 2];
    if (!in_front[a] || !in_front[b] || !in_front[c]) continue;
    const double area = (px[b] - px[a]) * (py[c] - py[a]) - (px[c] - px[a]) * (py[b] - py[a]);
    if (area == 0) continue;
    const int x0 = std::max(0, int(std::floor(std::min({px[a], px[b], px[c]}))));
    const int x1 = std::min(int(sample_width) - 1, int(std::ceil(std::max({px[a], px[b], px[c]}))));
    const int y0 = std::max(0, int(std::floor(std::min({py[a], py[b], py[c]}))));
    const int y1 = std::min(int(sample_height) - 1, int(std::ceil(std::max({py[a], py[b], py[c]}))));
    for (int y = y0; y <= y1; ++y) {
      for (int x = x0; x <= x1; ++x) {
        const double sx = x + 0.5, sy = y + 0.5;
        const double e0 = ((px[b] - px[a]) * (sy - py[a]) - (py[b] - py[a]) * (sx - px[a])) / area;
        const double e1 = ((px[c] - px[b]) * (sy - py[b]) - (py[c] - py[b]) * (sx - px[b])) / area;
        const double e2 = ((px[a] - px[c]) * (sy - py[c]) - (py[a] - py[c]) * (sx - px[c])) / area;
        if (e0 >= 0 && e1 >= 0 && e2 >= 0) covered[size_t(y) * sample_width + x] = 1;
      }
    }
  }
  return double(std::count(covered.begin(), covered.end(), 1)) / covered.size();
}

BenchOrbit frameOrbit(const LfmFile& file, uint32_t width, uint32_t height, const UpAxis& up) {
  Vec3 lo{INFINITY, INFINITY, INFINITY}, hi{-INFINITY, -INFINITY, -INFINITY};
  for (const Segment& segment : file.segments) {
    lo = {std::min(lo.x, segment.bounds_min.x), std::min(lo.y, segment.bounds_min.y),
          std::min(lo.z, segment.bounds_min.z)};
    hi = {std::max(hi.x, segment.bounds_max.x), std::max(hi.y, segment.bounds_max.y),
          std::max(hi.z, segment.bounds_max.z)};
  }
  if (file.segments.empty()) lo = hi = Vec3{};
  BenchOrbit orbit;
  orbit.up = up;
  orbit.centre[0] = 0.5 * (lo.x + hi.x);
  orbit.centre[1] = 0.5 * (lo.y + hi.y);
  orbit.centre[2] = 0.5 * (lo.z + hi.z);
  orbit.radius = std::max(1e-6, 0.5 * std::hypot(hi.x - lo.x, hi.y - lo.y, hi.z - lo.z));
  orbit.distance = distanceForSphereFraction(orbit.radius, 1.0 / 3.0);
  const double closest = closestUncutDistance(file, orbit, width, height);
  for (int i = 0; i < kFramingIterations; ++i) {
    orbit.coverage = meanCoverage(file, orbit, width, height);
    if (orbit.coverage <= 0) break;  // nothing visible: keep the sphere framing
    if (std::abs(orbit.coverage / kOrbitTargetCoverage - 1) < kFramingTolerance) break;
    const double next = std::max(closest, orbit.distance * std::sqrt(orbit.coverage / kOrbitTargetCoverage));
    if (next == orbit.distance) break;  // already as close as allowed
    orbit.distance = next;
  }
  orbit.coverage = meanCoverage(file, orbit, width, height);
  orbit.sphere_fraction =
      std::tan(std::asin(std::min(1.0, orbit.radius / orbit.distance))) * 2 * focalFor(height) / height;
  return orbit;
}

BenchOrbit farOrbit(const BenchOrbit& framed, uint32_t height) {
  BenchOrbit far = framed;
  far.distance = framed.distance * kFarOrbitDistanceScale;
  far.coverage = framed.coverage / (kFarOrbitDistanceScale * kFarOrbitDistanceScale);
  far.sphere_fraction = std::tan(std::asin(std::min(1.0, far.radius / far.distance))) * 2 * focalFor(height) / height;
  return far;
}

renderer::ViewCamera orbitCamera(const BenchOrbit& orbit, uint32_t width, uint32_t height, uint32_t stop) {
  renderer::ViewCamera camera;
  camera.width = width;
  camera.height = height;
  camera.fy = camera.fx = focalFor(height);
  camera.cx = orbit.half_outside ? 0.0 : 0.5 * width;
  camera.cy = 0.5 * height;
  const double azimuth = 2 * std::numbers::pi * (stop % kOrbitStops) / kOrbitStops;
  const double elevation = kOrbitElevationDegrees * std::numbers::pi / 180;
  const std::array<double, 3> to_eye = fromOrbitAxes(orbitAxes(orbit.up), std::cos(elevation) * std::cos(azimuth),
                                                     std::cos(elevation) * std::sin(azimuth), std::sin(elevation));
  for (int i = 0; i < 3; ++i) camera.position[i] = orbit.centre[i] + orbit.distance * to_eye[i];
  // OpenCV axes: forward towards the centre, right = forward × up, down = forward × right. The
  // elevation keeps forward off the up axis.
  const double forward[3] = {-to_eye[0], -to_eye[1], -to_eye[2]};
  const std::array<double, 3> u = upVector(orbit.up);
  double right[3] = {forward[1] * u[2] - forward[2] * u[1], forward[2] * u[0] - forward[0] * u[2],
                     forward[0] * u[1] - forward[1] * u[0]};
  // Nested two-argument hypot: for +Z (right[2] = 0) exactly the length the path had before --up.
  const double right_length = std::hypot(std::hypot(right[0], right[1]), right[2]);
  for (double& value : right) value /= right_length;
  const double down[3] = {forward[1] * right[2] - forward[2] * right[1], forward[2] * right[0] - forward[0] * right[2],
                          forward[0] * right[1] - forward[1] * right[0]};
  for (int r = 0; r < 3; ++r) {
    camera.rotation[r * 3 + 0] = right[r];
    camera.rotation[r * 3 + 1] = down[r];
    camera.rotation[r * 3 + 2] = forward[r];
  }
  return camera;
}

}  // namespace lfm::app
