#include "app/orbit_camera.h"

#include <algorithm>
#include <cmath>

namespace lfm::app {

namespace {

using Vec = std::array<double, 3>;

Vec add(const Vec& a, const Vec& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
Vec scaled(const Vec& a, double s) { return {a[0] * s, a[1] * s, a[2] * s}; }
double dot(const Vec& a, const Vec& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
Vec cross(const Vec& a, const Vec& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
Vec normalised(const Vec& a) { return scaled(a, 1.0 / std::sqrt(dot(a, a))); }

// From the eye towards the target.
Vec forwardOf(const OrbitCamera& orbit) {
  return fromOrbitAxes(orbitAxes(orbit.up), -std::cos(orbit.pitch) * std::cos(orbit.yaw),
                       -std::cos(orbit.pitch) * std::sin(orbit.yaw), -std::sin(orbit.pitch));
}

// Camera axes in world space: right (+x), down (+y), forward (+z); right-handed. |pitch| < 90°
// keeps forward off the up axis, so forward × up gives right; at a pole it is the yaw's right
// (the limit of the same vector), so the view never turns NaN.
void cameraAxes(const OrbitCamera& orbit, Vec* right, Vec* down, Vec* forward) {
  *forward = forwardOf(orbit);
  const Vec across = cross(*forward, upVector(orbit.up));
  *right = dot(across, across) > 1e-24
               ? normalised(across)
               : fromOrbitAxes(orbitAxes(orbit.up), -std::sin(orbit.yaw), std::cos(orbit.yaw), 0);
  *down = cross(*forward, *right);
}

}  // namespace

std::array<double, 3> eyePosition(const OrbitCamera& orbit) {
  return add(orbit.target, scaled(forwardOf(orbit), -orbit.distance));
}

renderer::ViewCamera viewCamera(const OrbitCamera& orbit, uint32_t width, uint32_t height) {
  renderer::ViewCamera camera;
  camera.width = width;
  camera.height = height;
  camera.fy = 0.5 * height / std::tan(0.5 * orbit.vertical_fov);
  camera.fx = camera.fy;
  camera.cx = 0.5 * width;
  camera.cy = 0.5 * height;
  Vec right, down, forward;
  cameraAxes(orbit, &right, &down, &forward);
  for (int row = 0; row < 3; ++row) {  // columns are the camera axes
    camera.rotation[size_t(row * 3 + 0)] = right[size_t(row)];
    camera.rotation[size_t(row * 3 + 1)] = down[size_t(row)];
    camera.rotation[size_t(row * 3 + 2)] = forward[size_t(row)];
  }
  camera.position = eyePosition(orbit);
  return camera;
}

void frameBounds(OrbitCamera* orbit, const Vec3& lo, const Vec3& hi, double aspect) {
  orbit->target = {0.5 * (double(lo.x) + hi.x), 0.5 * (double(lo.y) + hi.y), 0.5 * (double(lo.z) + hi.z)};
  const Vec half{0.5 * (double(hi.x) - lo.x), 0.5 * (double(hi.y) - lo.y), 0.5 * (double(hi.z) - lo.z)};
  double radius = std::sqrt(dot(half, half));
  if (!(radius > 0)) radius = 0.5;
  // The narrower of the two fields of view decides; 1.1: a margin around the sphere.
  const double vertical = orbit->vertical_fov;
  const double horizontal = 2.0 * std::atan(std::tan(0.5 * vertical) * std::max(aspect, 1e-3));
  const double distance = 1.1 * radius / std::sin(0.5 * std::min(vertical, horizontal));
  orbit->distance = distance;
  orbit->min_distance = distance / 20;
  orbit->max_distance = distance * 20;
}

void rotate(OrbitCamera* orbit, double dx, double dy, double radians_per_pixel) {
  // Dragging right turns the object right (the eye moves left); dragging down looks from above.
  orbit->yaw = std::remainder(orbit->yaw - dx * radians_per_pixel, 2 * M_PI);
  orbit->pitch = std::clamp(orbit->pitch + dy * radians_per_pixel, -kMaxPitch, kMaxPitch);
}

void zoom(OrbitCamera* orbit, double steps) {
  orbit->distance = std::clamp(orbit->distance * std::pow(0.9, steps), orbit->min_distance, orbit->max_distance);
}

void pan(OrbitCamera* orbit, double dx, double dy, uint32_t view_height) {
  // World units per pixel at the target's depth.
  const double per_pixel = 2.0 * orbit->distance * std::tan(0.5 * orbit->vertical_fov) / std::max(view_height, 1u);
  Vec right, down, forward;
  cameraAxes(*orbit, &right, &down, &forward);
  // The scene follows the cursor, so the target moves the other way.
  orbit->target = add(orbit->target, add(scaled(right, -dx * per_pixel), scaled(down, -dy * per_pixel)));
}

OrbitCamera orbitFromView(const renderer::ViewCamera& camera, const std::array<double, 3>& centre, const UpAxis& up) {
  OrbitCamera orbit;
  orbit.up = up;
  const OrbitAxes axes = orbitAxes(up);
  const Vec forward{camera.rotation[2], camera.rotation[5], camera.rotation[8]};  // third column
  const Vec eye = camera.position;
  orbit.pitch = std::clamp(std::asin(std::clamp(-dot(forward, axes.up), -1.0, 1.0)), -kMaxPitch, kMaxPitch);
  orbit.yaw = std::atan2(-dot(forward, axes.side), -dot(forward, axes.ahead));
  const Vec to_centre{centre[0] - eye[0], centre[1] - eye[1], centre[2] - eye[2]};
  orbit.distance = std::max(dot(to_centre, forward), 1e-6);
  // The eye stays where the camera was (up to the pitch clamp).
  const OrbitCamera placed = orbit;
  orbit.target = add(eye, scaled(forwardOf(placed), orbit.distance));
  orbit.vertical_fov = 2.0 * std::atan(0.5 * camera.height / camera.fy);
  orbit.min_distance = orbit.distance / 20;
  orbit.max_distance = orbit.distance * 20;
  return orbit;
}

renderer::ViewCamera resizedView(const renderer::ViewCamera& camera, uint32_t width, uint32_t height) {
  renderer::ViewCamera out = camera;
  const double s = double(height) / camera.height;
  out.width = width;
  out.height = height;
  out.fx = camera.fx * s;
  out.fy = camera.fy * s;
  out.cx = 0.5 * width + (camera.cx - 0.5 * camera.width) * s;
  out.cy = 0.5 * height + (camera.cy - 0.5 * camera.height) * s;
  return out;
}

}  // namespace lfm::app
