#pragma once
// Cleanup every loaded mesh goes through, whatever file it came from, so later stages (charting,
// resampling, the .lfm writer) can assume a welded, non-degenerate, unit-normal triangle mesh.

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "lfmformat/status.h"
#include "offline/capture/mesh.h"

namespace lfm {

// What loading and cleanup changed, so the converter can report it.
struct MeshLoadReport {
  uint32_t polygons_triangulated = 0;         // faces with more than three corners
  uint32_t vertices_welded = 0;               // duplicates merged (same position, continuous normal)
  uint32_t degenerate_triangles_dropped = 0;  // repeated corners or zero area
  uint32_t unreferenced_vertices_dropped = 0;
  bool normals_computed = false;  // the file had none; smooth normals were computed
  uint32_t normals_repaired = 0;  // zero-length or non-finite normals in the file, replaced by smooth ones
};

struct MeshCleanupOptions {
  // Two vertices at bit-identical positions (and texcoords, when the mesh has any) are welded when
  // their normals differ by less than this angle, in radians. 1e-3 rad is well above the float
  // noise of normals written by exporters and far below any crease an artist means.
  float weld_normal_angle = 1e-3f;
  // A triangle whose height (twice its area over its longest edge) is at most this fraction of the
  // bounding-box diagonal is dropped as degenerate. 1e-6 is about 8 float ulps of the mesh extent:
  // below it the triangle's normal is rounding noise, while real thin triangles stay.
  float degenerate_height_fraction = 1e-6f;
};

// Cleans mesh in place; source names the file in error messages ("scan.ply: ...").
// Input: positions #V×3; normals #V×3 or empty (none in the file; zero-length or non-finite entries
// mean "unknown here" and are replaced by computed ones); texcoords #V×2 or empty; indices #T×3 (any
// order of polygons already triangulated); material_of_triangle #T or empty; materials any size
// (an id must be below it when it is non-empty, else every id must be 0).
// Steps: validate; weld; drop degenerate triangles; drop unreferenced vertices (surviving vertices
// and triangles keep their relative order, so results are deterministic); compute area-and-angle
// weighted smooth normals where missing; normalise normals; weld again when a computed normal
// lets a vertex merge with one whose normal the file gave.
// A mesh without normals is taken as smooth: duplicates at one position are welded (texcoords
// permitting) and get one shared normal. Running cleanup twice changes nothing the second time.
// Errors: sizes that disagree, a non-finite position or texcoord, an index out of range, a bad
// material id (each naming source and the element), or no triangle left.
// report may be null; its cleanup counters are added to, polygons_triangulated is left alone.
Status cleanupMesh(const std::string& source, TriangleMesh* mesh, MeshLoadReport* report = nullptr,
                   const MeshCleanupOptions& options = {});

// Appends to triangles (3 ids each) a triangulation of the simple polygon whose corners are the
// vertex ids in polygon (positions #V×3, ids below #V, corners in order, any winding). Ear
// clipping in the polygon's best-fit plane keeps concave polygons inside their outline; the
// triangles keep the polygon's winding. Polygons that are not simple fall back to a fan.
// Fewer than three corners append nothing.
void triangulatePolygon(std::span<const float> positions, std::span<const uint32_t> polygon,
                        std::vector<uint32_t>* triangles);

}  // namespace lfm
