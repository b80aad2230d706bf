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
// - Distortion: OpenCV radial-tangential k1, k2, p1, p2 applied to normalised coordinates
//   (x', y') = (x / z, y / z), with r² = x'² + y'²:
//     x'' = x' (1 + k1 r² + k2 r⁴) + 2 p1 x' y' + p2 (r² + 2 x'²)
//     y'' = y' (1 + k1 r² + k2 r⁴) + p1 (r² + 2 y'²) + 2 p2 x' y'
//   and then u = fx · x'' + cx, v = fy · y'' + cy.

#include <array>
#include <cstdint>
#include <string>

#include "lfmformat/status.h"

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
  std::array<double, 3> position{0, 0, 0};                    // world space
};

// Largest |R·Rᵀ − I| entry that checkRotation accepts. Loaders read 4×4 matrices
// printed with 6–17 digits; 1e-4 accepts every such print of a rotation and rejects any scale
// or shear that would move a pixel noticeably (1e-4 · 1000 px focal = 0.1 px).
constexpr double kRotationTolerance = 1e-4;

// Ok when rotation (row-major 3×3) is a proper rotation within kRotationTolerance: finite
// entries, orthonormal rows, determinant +1 (a reflection, det −1, is rejected). The error
// message starts with where ("transforms.json: frames[3].transform_matrix") and says which
// property failed and by how much.
Status checkRotation(const std::array<double, 9>& rotation, const std::string& where);

// The proper rotation nearest to a near-rotation (one checkRotation accepts), by polar
// decomposition. Loaders store this so that the convention's "rotation is a rotation" holds
// to double precision, not only to the tolerance of the file.
std::array<double, 9> nearestRotation(const std::array<double, 9>& rotation);

// Ok when intrinsics are usable: width and height > 0, fx and fy finite and > 0, cx, cy and the
// distortion coefficients finite. The message starts with where.
Status checkIntrinsics(const CameraIntrinsics& intrinsics, const std::string& where);

// The intrinsics of the same camera for its image resampled to width × height (both > 0), the
// full image window onto the full window (as OpenImageIO's resize maps it). In the corner
// convention above a pixel position scales as u' = u · sx, v' = v · sy with sx = width / old
// width, sy = height / old height (the image's corners (0, 0) and (w, h) map onto the new ones),
// so u = fx · x'' + cx becomes u' = (sx · fx) · x'' + sx · cx: fx, cx scale by sx and fy, cy by
// sy. The distortion coefficients act on normalised coordinates (x', y'), which do not change,
// and are kept. (With the pixel-centre-at-0 convention cx would need (cx + 0.5) · sx − 0.5.)
CameraIntrinsics resizedIntrinsics(const CameraIntrinsics& intrinsics, uint32_t width, uint32_t height);

// Camera-space coordinates (OpenCV axes) of a world point: rotationᵀ · (world − position).
std::array<double, 3> cameraFromWorld(const Camera& camera, const std::array<double, 3>& world);

// Applies the radial-tangential distortion above to normalised coordinates (x', y').
void distortNormalised(const CameraIntrinsics& intrinsics, double x, double y, double* xd, double* yd);

// Pixel coordinates of a world point, or false when it is behind the camera (z <= 0) or the
// result is not finite. Distortion, if any, is applied.
bool projectToPixel(const Camera& camera, const std::array<double, 3>& world, double* u, double* v);

// Unit world-space direction of the ray through pixel coordinates (u, v): the inverse of
// projectToPixel. Distortion, if any, is inverted by Newton iterations, exact to ~1e-12 in
// normalised units wherever the distortion is invertible (monotonic), i.e. inside the image
// for any calibrated lens; without distortion it is the closed form.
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
