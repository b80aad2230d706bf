#pragma once
// Camera placements for synthetic captures: every camera sits on a sphere around a target and
// looks at it, with the conventions of camera.h (OpenCV axes: +z forward, +y down in the image;
// world up is +z, so image "up" is as close to world +z as the view allows). Pinhole, no
// distortion, principal point at the image centre.

#include <cstdint>
#include <vector>

#include "offline/capture/camera.h"

namespace lfm {

struct CameraRig {
  std::array<double, 3> target{0, 0, 0};  // world point every camera looks at
  double object_radius = 1.0;             // bounding-sphere radius to keep in frame
  double fov_y_degrees = 40.0;            // vertical field of view (the narrower one for square images)
  double margin = 1.15;                   // distance = margin · radius / sin(half the narrower fov)
  uint32_t width = 128, height = 128;     // pixels
};

enum class CameraLayout { Hemisphere, Sphere, Ring };

// Distance from the target at which the rig's object fits the frame.
double orbitDistance(const CameraRig& rig);
// A camera at `eye` looking at rig.target (eye must differ from it).
Camera lookAtCamera(const CameraRig& rig, const std::array<double, 3>& eye);

// Fibonacci spiral over the upper hemisphere (every camera has z > target z), count views.
std::vector<Camera> fibonacciHemisphereCameras(const CameraRig& rig, uint32_t count);
// Fibonacci spiral over the full sphere.
std::vector<Camera> fibonacciSphereCameras(const CameraRig& rig, uint32_t count);
// Turntable: count views evenly in azimuth at one elevation (degrees above the horizon).
std::vector<Camera> turntableRingCameras(const CameraRig& rig, uint32_t count, double elevation_degrees = 30.0);
// The layout's training cameras (Ring uses the default elevation).
std::vector<Camera> layoutCameras(const CameraRig& rig, CameraLayout layout, uint32_t count);

struct NovelViewOptions {
  uint32_t count = 8;
  uint64_t seed = 1;
  CameraLayout domain = CameraLayout::Hemisphere;  // where to draw: same region as training
  // Each novel view is at least this far (angle seen from the target) from every training view
  // and from the other novel views; relaxed by half each time 1000 draws fail, so it always ends.
  double min_separation_degrees = 5.0;
};

// Seeded random views on the orbit sphere, not coinciding with `avoid` (the training views).
std::vector<Camera> randomNovelCameras(const CameraRig& rig, const NovelViewOptions& options,
                                       const std::vector<Camera>& avoid);

}  // namespace lfm
