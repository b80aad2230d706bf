#pragma once
// Capture sanity checks (docs/lfmconvert.md, "Sanity checks"): signs that the mesh, the cameras and
// the images do not belong together. Each is a one-line warning that names the cause and its
// figure, and a field of the report; only a capture whose views see almost nothing is refused.
// They run right after visibility, before the long stages, so a wrong capture costs seconds.

#include <cstdint>
#include <string>
#include <vector>

#include "lfmformat/status.h"
#include "offline/capture/capture_views.h"
#include "offline/fit/conversion_mesh.h"
#include "offline/fit/visibility.h"

namespace lfm {

// Images whose median triangle edge spans more than this many surface-map nodes' worth of pixels
// (median longest projected edge / S) are "oversized": beyond 4, each stored texel stands for more
// than 16 pixels, so images 4× smaller would give almost the same file for 1/16 of the memory
// and loading time — or the mesh is too coarse to keep the detail the photographs have.
inline constexpr double kOversizedImageFactor = 4;

struct CaptureSanity {
  uint32_t vertices_seen = 0;  // by at least one view, whole ring (usableViews)
  double seen_fraction = 0;    // of all vertices
  bool few_vertices_seen = false;  // seen_fraction < kWarnSeenFraction: misaligned, or a partial capture
  uint32_t cameras_inside_mesh = 0;
  int first_camera_inside = -1;     // view index, −1 when none
  double image_oversize = 0;        // median longest projected triangle edge (pixels) / S; 0 = unknown
  bool images_oversized = false;    // image_oversize > kOversizedImageFactor
  std::vector<std::string> warnings;  // one line each, "warning: …", in the order of the checks
};

struct SanityInputs {
  const ConversionMesh* mesh = nullptr;
  const std::vector<CaptureView>* views = nullptr;
  const TriangleVisibility* visibility = nullptr;
  int surface_resolution = 0;
  double median_projected_edge_px = 0;  // autoSurfaceResolution's median
  double min_seen_fraction = 0;         // below it: InvalidData
};

// The checks, in order: vertices seen (InvalidData below min_seen_fraction, with where the mesh
// and the camera centres are), camera centres inside the mesh, images finer than the maps keep.
Result<CaptureSanity> checkCaptureSanity(const SanityInputs& in);

// A point is inside a mesh when most of the six axis-aligned rays from it first hit a triangle
// from behind (the triangle's counter-clockwise normal points away from the point). Rays that
// escape count as outside, so an open mesh (a terrain, a single wall) has no inside; a point on
// the surface is whatever the majority says. Public for its tests.
Result<std::vector<bool>> pointsInsideMesh(const ConversionMesh& mesh, const std::vector<std::array<double, 3>>& points);

}  // namespace lfm
