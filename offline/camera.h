#pragma once
// The one camera type of the offline stages. Every input convention (NeRF transforms.json with
// OpenGL axes, COLMAP with OpenCV axes) is converted to it on load.
//
// Convention (docs/conventions.md):
// - Camera axes are OpenCV's: +x right, +y down, +z forward (the viewing direction).
// - world_from_camera is the rigid transform taking camera coordinates to world coordinates:
//   p_world = rotation * p_camera + position. rotation is a proper rotation (det +1), stored
//   row-major; position is the centre of projection in world space.
// - Pixel coordinates: (0, 0) is the top-left corner of the top-left pixel, so the centre of
//   pixel (i, j) is (i + 0.5, j + 0.5). A camera-space point (x, y, z), z > 0, projects to
//   u = fx · x / z + cx, v = fy · y / z + cy (before distortion).
// - Distortion: OpenCV radial-tangential k1, k2, p1, p2 applied to normalised coordinates.

#include <array>
#include <cstdint>
#include <string>

namespace lfm {

struct CameraIntrinsics {
  uint32_t width = 0, height = 0;  // pixels
  double fx = 0, fy = 0;           // focal lengths, pixels
  double cx = 0, cy = 0;           // principal point, pixels (corner convention above)
  double k1 = 0, k2 = 0, p1 = 0, p2 = 0;

  bool hasDistortion() const { return k1 != 0 || k2 != 0 || p1 != 0 || p2 != 0; }
};

struct Camera {
  CameraIntrinsics intrinsics;
  std::array<double, 9> rotation{1, 0, 0, 0, 1, 0, 0, 0, 1};  // world_from_camera, row-major
  std::array<double, 3> position{0, 0, 0};                   // world space
};

// Pixel coordinates of a world point, or false when it is behind the camera (z <= 0).
// Distortion, if any, is applied.
bool projectToPixel(const Camera& camera, const std::array<double, 3>& world, double* u, double* v);

// Unit world-space direction of the ray through pixel coordinates (u, v) (no distortion).
std::array<double, 3> pixelRayDirection(const Camera& camera, double u, double v);

}  // namespace lfm

namespace lfm {

// One captured view: its camera and the image (and optional foreground mask) it took.
struct CaptureFrame {
  Camera camera;
  std::string image_path;  // absolute, or relative to the working directory
  std::string mask_path;   // empty: the image's alpha (if any) marks foreground
};

}  // namespace lfm
