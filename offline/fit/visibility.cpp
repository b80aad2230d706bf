#include "offline/fit/visibility.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <mutex>
#include <string>

#include "offline/capture/parallel_for.h"
#include "offline/raytrace/triangle_scene.h"

namespace lfm {
namespace {

// Rays stop this fraction short of their test point so that the triangle under test (and its
// neighbours meeting it there) do not count as occluders.
constexpr float kRayShortening = 1e-4f;
// Test points sit on a barycentric grid with this many points per edge, pulled towards the
// centroid: enough to catch an occluder covering a fraction of a triangle, a tenth of the rays
// of testing every node.
constexpr int kOcclusionGrid = 4;
constexpr float kPullToCentroid = 0.01f;

bool occluded(RTCScene scene, const std::array<double, 3>& from, const std::array<double, 3>& to) {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRay ray{};
  ray.org_x = float(from[0]), ray.org_y = float(from[1]), ray.org_z = float(from[2]);
  ray.dir_x = float(to[0] - from[0]), ray.dir_y = float(to[1] - from[1]), ray.dir_z = float(to[2] - from[2]);
  ray.tnear = 0.0f;
  ray.tfar = 1.0f - kRayShortening;
  ray.mask = 0xffffffffu;
  rtcOccluded1(scene, &context, &ray);
  return ray.tfar < 0.0f;
}

std::array<double, 3> pointAt(const float* p0, const float* p1, const float* p2, double b1, double b2) {
  const double b0 = 1.0 - b1 - b2;
  return {b0 * p0[0] + b1 * p1[0] + b2 * p2[0], b0 * p0[1] + b1 * p1[1] + b2 * p2[1],
          b0 * p0[2] + b1 * p1[2] + b2 * p2[2]};
}

bool triangleSeenWhole(RTCScene scene, const ConversionMesh& mesh, const CaptureView& view, uint32_t t, int s) {
  const float* positions = mesh.geometry.positions.data();
  const uint32_t* tri = &mesh.geometry.indices[size_t(t) * 3];
  const float* p0 = positions + size_t(tri[0]) * 3;
  const float* p1 = positions + size_t(tri[1]) * 3;
  const float* p2 = positions + size_t(tri[2]) * 3;
  const float* n = &mesh.face_normals[size_t(t) * 3];
  const bool degenerate = n[0] == 0 && n[1] == 0 && n[2] == 0;
  const auto& c = view.camera.position;
  if (!degenerate) {
    const std::array<double, 3> centroid = pointAt(p0, p1, p2, 1.0 / 3, 1.0 / 3);
    const double facing = n[0] * (c[0] - centroid[0]) + n[1] * (c[1] - centroid[1]) + n[2] * (c[2] - centroid[2]);
    if (!(facing > 0)) return false;
  }
  for (int j = 0; j < s; ++j) {
    for (int i = 0; i + j < s; ++i) {
      double u, v;
      if (!projectToPixel(view.camera, pointAt(p0, p1, p2, double(i) / (s - 1), double(j) / (s - 1)), &u, &v))
        return false;
      if (!footprintInForeground(view.image, u, v)) return false;
    }
  }
  if (degenerate) return true;
  for (int j = 0; j < kOcclusionGrid; ++j) {
    for (int i = 0; i + j < kOcclusionGrid; ++i) {
      const double b1 = (1 - kPullToCentroid) * i / (kOcclusionGrid - 1) + kPullToCentroid / 3;
      const double b2 = (1 - kPullToCentroid) * j / (kOcclusionGrid - 1) + kPullToCentroid / 3;
      if (occluded(scene, c, pointAt(p0, p1, p2, b1, b2))) return false;
    }
  }
  return true;
}

}  // namespace

std::array<float, 3> sampleBilinear(const Image& image, double u, double v) {
  const double x = std::clamp(u - 0.5, 0.0, double(image.width - 1));
  const double y = std::clamp(v - 0.5, 0.0, double(image.height - 1));
  const uint32_t x0 = uint32_t(x), y0 = uint32_t(y);
  const uint32_t x1 = std::min(x0 + 1, image.width - 1), y1 = std::min(y0 + 1, image.height - 1);
  const float fx = float(x - x0), fy = float(y - y0);
  std::array<float, 3> out{};
  const float* a = image.pixel(x0, y0);
  const float* b = image.pixel(x1, y0);
  const float* c = image.pixel(x0, y1);
  const float* d = image.pixel(x1, y1);
  for (int k = 0; k < 3; ++k) {
    out[k] = (1 - fy) * ((1 - fx) * a[k] + fx * b[k]) + fy * ((1 - fx) * c[k] + fx * d[k]);
  }
  return out;
}

bool footprintInForeground(const Image& image, double u, double v) {
  const double x = u - 0.5, y = v - 0.5;
  if (!(x >= 0 && y >= 0 && x <= double(image.width - 1) && y <= double(image.height - 1))) return false;
  const uint32_t x0 = uint32_t(x), y0 = uint32_t(y);
  const uint32_t x1 = std::min(x0 + 1, image.width - 1), y1 = std::min(y0 + 1, image.height - 1);
  return image.pixel(x0, y0)[3] > 0.5f && image.pixel(x1, y0)[3] > 0.5f && image.pixel(x0, y1)[3] > 0.5f &&
         image.pixel(x1, y1)[3] > 0.5f;
}

Result<TriangleVisibility> computeTriangleVisibility(const ConversionMesh& mesh, std::span<const CaptureView> views,
                                                     const VisibilityOptions& options,
                                                     const std::function<void(size_t, size_t)>& progress) {
  if (options.surface_resolution < 2) {
    return Status{StatusCode::InvalidArgument, "visibility: surface resolution must be at least 2"};
  }
  LFM_ASSIGN_OR_RETURN(std::unique_ptr<TriangleScene> embree,
                       TriangleScene::create(mesh.geometry.positions, mesh.geometry.indices, "visibility"));
  TriangleVisibility visibility(uint32_t(views.size()), mesh.triangleCount());
  std::atomic<size_t> done{0};
  std::mutex progress_mutex;
  parallelFor(views.size(), options.threads, [&](size_t view) {
    for (uint32_t t = 0; t < mesh.triangleCount(); ++t) {
      if (triangleSeenWhole(embree->scene(), mesh, views[view], t, options.surface_resolution)) {
        visibility.set(uint32_t(view), t);  // each view owns its own words of the bit set
      }
    }
    const size_t finished = ++done;
    if (progress) {
      std::lock_guard lock(progress_mutex);
      progress(finished, views.size());
    }
  });
  return visibility;
}

std::vector<uint32_t> usableViews(const ConversionMesh& mesh, const TriangleVisibility& visibility, uint32_t vertex) {
  std::vector<uint32_t> views;
  for (uint32_t view = 0; view < visibility.viewCount(); ++view) {
    bool all = true;
    for (uint32_t r = mesh.ring_offsets[vertex]; r < mesh.ring_offsets[vertex + 1] && all; ++r) {
      all = visibility.visible(view, mesh.ring[r].triangle);
    }
    if (all) views.push_back(view);
  }
  return views;
}

}  // namespace lfm
