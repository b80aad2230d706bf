#include "offline/convert/capture_sanity.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "offline/convert/convert.h"
#include "offline/raytrace/triangle_scene.h"

namespace lfm {
namespace {

using Point = std::array<double, 3>;

std::string boundsText(const Point& lo, const Point& hi) {
  char text[160];
  std::snprintf(text, sizeof text, "(%.3g, %.3g, %.3g) to (%.3g, %.3g, %.3g)", lo[0], lo[1], lo[2], hi[0], hi[1], hi[2]);
  return text;
}

// Where the mesh and the cameras are, for the message that says they do not meet.
std::string whereThingsAre(const ConversionMesh& mesh, const std::vector<CaptureView>& views) {
  Point mesh_lo{INFINITY, INFINITY, INFINITY}, mesh_hi{-INFINITY, -INFINITY, -INFINITY};
  const std::vector<float>& positions = mesh.geometry.positions;
  for (size_t i = 0; i + 2 < positions.size(); i += 3) {
    for (int a = 0; a < 3; ++a) mesh_lo[a] = std::min(mesh_lo[a], double(positions[i + a]));
    for (int a = 0; a < 3; ++a) mesh_hi[a] = std::max(mesh_hi[a], double(positions[i + a]));
  }
  Point camera_lo{INFINITY, INFINITY, INFINITY}, camera_hi{-INFINITY, -INFINITY, -INFINITY};
  for (const CaptureView& view : views) {
    for (int a = 0; a < 3; ++a) camera_lo[a] = std::min(camera_lo[a], view.camera.position[a]);
    for (int a = 0; a < 3; ++a) camera_hi[a] = std::max(camera_hi[a], view.camera.position[a]);
  }
  return "the mesh spans " + boundsText(mesh_lo, mesh_hi) + ", the camera centres " + boundsText(camera_lo, camera_hi);
}

std::string percentText(double fraction) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f %%", 100.0 * fraction);
  return text;
}

Status checkSeen(const SanityInputs& in, CaptureSanity* out) {
  const ConversionMesh& mesh = *in.mesh;
  for (uint32_t v = 0; v < mesh.vertexCount(); ++v) out->vertices_seen += !usableViews(mesh, *in.visibility, v).empty();
  out->seen_fraction = mesh.vertexCount() ? double(out->vertices_seen) / mesh.vertexCount() : 0.0;
  const std::string what = std::to_string(out->vertices_seen) + " of " + std::to_string(mesh.vertexCount()) +
                           " vertices (" + percentText(out->seen_fraction) + ") are seen by any view";
  if (out->seen_fraction < in.min_seen_fraction) {
    char least[32];
    std::snprintf(least, sizeof least, "%g %%", 100.0 * in.min_seen_fraction);
    return invalidData("only " + what + ", fewer than the " + least +
                       " a useful file needs (--min-seen-fraction): are the mesh and the cameras in one world frame? " +
                       whereThingsAre(mesh, *in.views));
  }
  out->few_vertices_seen = out->seen_fraction < kWarnSeenFraction;
  if (out->few_vertices_seen) {
    out->warnings.push_back("warning: only " + what +
                            "; the rest get their neighbours' colour or stay black. A capture that misses an "
                            "underside is fine; otherwise check that the mesh and the cameras are in one world "
                            "frame: " +
                            whereThingsAre(mesh, *in.views));
  }
  return Status::ok();
}

Status checkCamerasInside(const SanityInputs& in, CaptureSanity* out) {
  std::vector<Point> centres;
  for (const CaptureView& view : *in.views) centres.push_back(view.camera.position);
  LFM_ASSIGN_OR_RETURN(std::vector<bool> inside, pointsInsideMesh(*in.mesh, centres));
  for (size_t i = 0; i < inside.size(); ++i) {
    if (!inside[i]) continue;
    if (out->cameras_inside_mesh++ == 0) out->first_camera_inside = int(i);
  }
  if (out->cameras_inside_mesh) {
    const Point& p = centres[size_t(out->first_camera_inside)];
    char where[96];
    std::snprintf(where, sizeof where, "(%.3g, %.3g, %.3g)", p[0], p[1], p[2]);
    out->warnings.push_back("warning: " + std::to_string(out->cameras_inside_mesh) + " of " +
                            std::to_string(centres.size()) + " camera centres are inside the mesh (first: view " +
                            std::to_string(out->first_camera_inside) + " at " + where +
                            "); they see only its inside. Is the mesh scaled or placed like the cameras?");
  }
  return Status::ok();
}

void checkImageSize(const SanityInputs& in, CaptureSanity* out) {
  if (in.surface_resolution <= 0 || in.median_projected_edge_px <= 0) return;
  out->image_oversize = in.median_projected_edge_px / in.surface_resolution;
  out->images_oversized = out->image_oversize > kOversizedImageFactor;
  if (!out->images_oversized) return;
  char text[320];
  std::snprintf(text, sizeof text,
                "warning: the images are %.1f× finer than the surface maps keep (the median triangle's longest "
                "edge spans %.0f pixels, S = %d): images %.0f× smaller would give almost the same file in less "
                "time and memory, and a finer mesh would keep the detail they have",
                out->image_oversize, in.median_projected_edge_px, in.surface_resolution, std::floor(out->image_oversize));
  out->warnings.push_back(text);
}

}  // namespace

Result<std::vector<bool>> pointsInsideMesh(const ConversionMesh& mesh, const std::vector<Point>& points) {
  std::vector<bool> inside(points.size(), false);
  if (points.empty() || mesh.triangleCount() == 0) return inside;
  TriangleSceneOptions options;
  options.robust = true;  // a ray through a shared edge must not slip between two triangles
  LFM_ASSIGN_OR_RETURN(std::unique_ptr<TriangleScene> embree,
                       TriangleScene::create(mesh.geometry.positions, mesh.geometry.indices, "sanity checks", options));
  // Slightly off the axes, so that the rays do not run along the faces of axis-aligned boxes.
  constexpr float kTilt = 0.0137f, kTwist = 0.0071f;
  const float directions[6][3] = {{1, kTilt, kTwist},  {-1, -kTwist, kTilt}, {kTwist, 1, kTilt},
                                  {-kTilt, -1, kTwist}, {kTilt, kTwist, 1},   {-kTwist, kTilt, -1}};
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  for (size_t i = 0; i < points.size(); ++i) {
    int from_behind = 0;
    for (const auto& d : directions) {
      RTCRayHit rh{};
      rh.ray.org_x = float(points[i][0]), rh.ray.org_y = float(points[i][1]), rh.ray.org_z = float(points[i][2]);
      rh.ray.dir_x = d[0], rh.ray.dir_y = d[1], rh.ray.dir_z = d[2];
      rh.ray.tnear = 0.0f;
      rh.ray.tfar = std::numeric_limits<float>::infinity();
      rh.ray.mask = 0xFFFFFFFFu;
      rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
      rtcIntersect1(embree->scene(), &context, &rh);
      if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) continue;
      const float* n = &mesh.face_normals[size_t(rh.hit.primID) * 3];
      from_behind += n[0] * d[0] + n[1] * d[1] + n[2] * d[2] > 0;
    }
    inside[i] = from_behind >= 4;
  }
  LFM_RETURN_IF_ERROR(embree->status("tracing"));
  return inside;
}

Result<CaptureSanity> checkCaptureSanity(const SanityInputs& in) {
  CaptureSanity out;
  LFM_RETURN_IF_ERROR(checkSeen(in, &out));
  LFM_RETURN_IF_ERROR(checkCamerasInside(in, &out));
  checkImageSize(in, &out);
  return out;
}

}  // namespace lfm
