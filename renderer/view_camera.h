#pragma once
// The renderer's pinhole camera, in the project's convention (docs/conventions.md: OpenCV axes,
// +x right, +y down, +z forward; pixel (0, 0) is the top-left corner), and its clip transform.
// No lens distortion: a rasteriser cannot bend straight edges.

#include <array>
#include <cstdint>
#include <vector>

#include "lfmformat/model.h"
#include "renderer/gpu_layout.h"

namespace lfm::renderer {

struct ViewCamera {
  uint32_t width = 0, height = 0;                             // pixels
  double fx = 0, fy = 0, cx = 0, cy = 0;                      // pixels
  std::array<double, 9> rotation{1, 0, 0, 0, 1, 0, 0, 0, 1};  // world_from_camera, row-major
  std::array<double, 3> position{0, 0, 0};                    // world space
};

// Column-major clip_from_world for Vulkan (clip y down, depth 0 at near … 1 at far): the pixel a
// point lands on is the one projectToPixel gives (pixel centres at + 0.5, viewport = image).
gpu::mat4 clipFromWorld(const ViewCamera& camera, double near_z, double far_z);

// Near and far planes (camera z) that enclose the box with margin; near is at least
// far · 1e-4 so that depth keeps its precision when the eye is inside the box.
void depthRange(const ViewCamera& camera, const Vec3& bounds_min, const Vec3& bounds_max, double* near_z,
                double* far_z);

// Whether clipping at near_z could open the mesh inside the box to the eye: some corner of the
// box is not beyond the near plane (true whenever the eye is inside the box, and conservatively
// when the box merely straddles the eye's plane). Back-face culling is only safe when it is
// false: from inside a closed mesh, or through a hole the near plane cuts, back faces are seen.
bool nearPlaneMayCutBox(const ViewCamera& camera, const Vec3& bounds_min, const Vec3& bounds_max, double near_z);

// Segment indices ordered front to back: by the distance from the eye to the nearest point of
// each bounding box (0 inside), ties by index, so the order is deterministic.
std::vector<uint32_t> frontToBack(const ViewCamera& camera, const std::vector<Vec3>& bounds_min,
                                  const std::vector<Vec3>& bounds_max);

// Whether the box lies wholly outside the view volume of clipFromWorld(camera, near_z, far_z):
// all 8 corners beyond one of its planes. Conservative, so that culling such a box never changes
// a pixel: the side planes are moved kCullMarginPixels out and near/far kCullDepthMargin × far_z,
// far more than the float rounding of the vertex stage, and a box that straddles is kept.
inline constexpr double kCullMarginPixels = 1.0;
inline constexpr double kCullDepthMargin = 1e-3;
bool boxOutsideView(const ViewCamera& camera, const Vec3& bounds_min, const Vec3& bounds_max, double near_z,
                    double far_z);

}  // namespace lfm::renderer
