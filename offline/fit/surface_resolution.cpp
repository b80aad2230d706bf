#include "offline/fit/surface_resolution.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "offline/capture/parallel_for.h"

namespace lfm {
namespace {

// The triangle's longest edge in pixels in view, or 0 where the view does not see it whole and
// from the front.
float longestEdgePx(const ConversionMesh& mesh, size_t t, const CaptureView& view) {
  const float* p = mesh.geometry.positions.data();
  const uint32_t* tri = &mesh.geometry.indices[t * 3];
  const float* n = &mesh.face_normals[t * 3];
  double uv[3][2];
  bool inside = true;
  double facing = 0;
  for (int c = 0; c < 3 && inside; ++c) {
    const float* q = p + size_t(tri[c]) * 3;
    const std::array<double, 3> world{q[0], q[1], q[2]};
    inside = projectToPixel(view.camera, world, &uv[c][0], &uv[c][1]) && uv[c][0] >= 0 && uv[c][1] >= 0 &&
             uv[c][0] <= view.camera.intrinsics.width && uv[c][1] <= view.camera.intrinsics.height;
    for (int k = 0; k < 3; ++k) facing += n[k] * (view.camera.position[k] - q[k]);
  }
  if (!inside || !(facing > 0)) return 0.0f;
  float longest = 0.0f;
  for (int c = 0; c < 3; ++c) {
    const double du = uv[c][0] - uv[(c + 1) % 3][0], dv = uv[c][1] - uv[(c + 1) % 3][1];
    longest = std::max(longest, float(std::sqrt(du * du + dv * dv)));
  }
  return longest;
}

}  // namespace

int autoSurfaceResolution(const ConversionMesh& mesh, const std::vector<CaptureView>& views, unsigned threads,
                          double* median_edge_px) {
  const uint32_t triangles = mesh.triangleCount();
  std::vector<float> longest(triangles, 0.0f);
  parallelFor(triangles, threads, [&](size_t t) {
    for (const CaptureView& view : views) longest[t] = std::max(longest[t], longestEdgePx(mesh, t, view));
  });
  std::vector<float> seen;
  for (float edge : longest) {
    if (edge > 0) seen.push_back(edge);
  }
  double median = 0;
  if (!seen.empty()) {
    std::nth_element(seen.begin(), seen.begin() + seen.size() / 2, seen.end());
    median = seen[seen.size() / 2];
  }
  if (median_edge_px) *median_edge_px = median;
  return std::clamp(int(std::ceil(median)) + 1, kMinAutoSurfaceResolution, kMaxAutoSurfaceResolution);
}

}  // namespace lfm
