#pragma once
// The viewer's orbit camera: pure math, no window. The eye circles `target` at `distance`,
// with yaw about the world's `up` axis (+Z by default, the up axis of NeRF-synthetic captures;
// app/orbit_axes.h) and pitch above the plane across it; pan moves the target in the view
// plane. It produces renderer::ViewCameras (OpenCV axes: +x right, +y down, +z forward;
// rotation = world_from_camera, row-major).

#include <array>
#include <cstdint>

#include "app/orbit_axes.h"
#include "lfmformat/model.h"
#include "renderer/view_camera.h"

namespace lfm::app {

inline constexpr double kMaxPitch = 1.5533430342749532;  // 89°: the view never reaches a pole

struct OrbitCamera {
  std::array<double, 3> target{0, 0, 0};  // world space
  double distance = 1;                    // eye to target, world units, within the limits below
  double yaw = 0;             // radians about `up`; 0 puts the eye on orbitAxes(up).ahead's side (+X for +Z)
  double pitch = 0;           // radians above the plane across `up`, |pitch| ≤ kMaxPitch
  UpAxis up;                  // world axis that appears upwards in the view; +Z
  double vertical_fov = 0.8;  // radians, of the whole view height
  double min_distance = 1e-3, max_distance = 1e3;
};

// The camera at `orbit` for a width × height image (pixels, both > 0): square pixels, the
// principal point at the centre. Finite at any pitch, ±90° included (the view's right is then the
// yaw's).
renderer::ViewCamera viewCamera(const OrbitCamera& orbit, uint32_t width, uint32_t height);

// The eye position, world space.
std::array<double, 3> eyePosition(const OrbitCamera& orbit);

// Keeps yaw, pitch and field of view; moves the target to the box's centre and sets the
// distance so that the box's bounding sphere fits inside the view of aspect width / height
// (with a margin), and the zoom limits to 1/20 … 20 × that distance. A degenerate (point) box
// gets the distance of a unit-sized one.
void frameBounds(OrbitCamera* orbit, const Vec3& bounds_min, const Vec3& bounds_max, double aspect);

// Drag to rotate: pixels moved; 1 pixel turns by `radians_per_pixel`. Pitch is clamped.
void rotate(OrbitCamera* orbit, double dx_pixels, double dy_pixels, double radians_per_pixel = 0.008);
// Scroll to zoom: each step (positive: closer) scales the distance by 0.9, within the limits.
void zoom(OrbitCamera* orbit, double steps);
// Drag to pan: the point under the cursor at the target's depth follows it, for a view of
// `view_height` pixels.
void pan(OrbitCamera* orbit, double dx_pixels, double dy_pixels, uint32_t view_height);

// An orbit around `up` whose eye and view direction are those of `camera` (roll is dropped: the
// orbit keeps `up` up), looking at the point of its view axis nearest to `centre`, and with the
// vertical field of view of its fy and height.
OrbitCamera orbitFromView(const renderer::ViewCamera& camera, const std::array<double, 3>& centre,
                          const UpAxis& up = UpAxis{});

// `camera`'s intrinsics scaled for a width × height image: the same vertical field of view
// (fy scaled by height ratio, fx by the same factor) and the principal point offset from the
// centre scaled likewise. Pose unchanged.
renderer::ViewCamera resizedView(const renderer::ViewCamera& camera, uint32_t width, uint32_t height);

}  // namespace lfm::app
