#pragma once
// Breadth-first segmentation of a mesh into connected groups of triangles (dissertation §5.3),
// each small enough for its maps to fit the atlas budget, each drawn as one contiguous triangle
// range and sorted front to back by its bounding box at render time.

#include <cstdint>
#include <vector>

#include "lfmformat/model.h"
#include "lfmformat/status.h"

namespace lfm {

struct SegmentationOptions {
  uint32_t max_triangles = 4096;  // per segment (≥ 1)
  uint32_t max_vertices = 4096;   // per segment, counting its own copies of border vertices (≥ 3)
};

struct SegmentedMesh {
  // Triangles reordered so that each segment is one contiguous range, corners in their input
  // order. Vertices numbered segment by segment; a vertex used by several segments appears once
  // in each (its view maps then live in each segment's atlases). Vertices no triangle uses are
  // dropped. position_quantization_bits is copied from the input.
  Geometry geometry;
  std::vector<uint32_t> source_vertex;    // per output vertex: the input vertex it copies
  std::vector<uint32_t> source_triangle;  // per output triangle: the input triangle
  std::vector<Segment> segments;          // ranges and bounds; term_count left 0 for the caller
};

// Splits geometry (positions #V×3, indices #T×3) into segments of at most options.max_triangles
// triangles and options.max_vertices distinct vertices each. Every input triangle lands in exactly
// one segment, degenerate ones (repeated index, zero area) included.
//
// Growth: a segment starts at a seed and grows breadth first over edge neighbours (triangles
// sharing an undirected edge; all triangles on a non-manifold edge are mutual neighbours), taking
// each triangle reached that keeps it within both budgets, until it is full or nothing it reaches
// fits. (Once its vertices reach max_vertices it stops looking across non-manifold edges for
// triangles whose vertices it all has: that keeps a fan of k triangles on one edge O(k).)
// - Seed: the unassigned triangle whose centroid comes first sorted along the mesh's axes by
//   decreasing extent (longest first; ties by triangle index). Starting each segment at the low
//   end of what is left sweeps one front along the mesh, so segments come out as blobs side by
//   side and the unassigned rest stays one region rather than islands between segments.
// - Continuation: when every triangle of the connected piece the segment grew in is assigned and
//   the segment is below both budgets, it goes on from the unassigned triangle whose centroid is
//   nearest (ties by index) the mean centroid of the segment's triangles, if that triangle fits,
//   and grows breadth first again from there. So a mesh of many small disconnected pieces becomes
//   about ceil(T / max_triangles) segments of nearby pieces, not one segment per piece. A piece
//   that is merely walled in by earlier segments does not continue elsewhere, so on a connected
//   mesh every segment is edge-connected (a walled-in pocket can then be a small segment).
// - Bounds: the exact min/max of the segment's vertex positions.
//
// Deterministic: the same input gives the same output (no hashing or address order). Time about
// O(T log T), memory O(T + V), including meshes of many pieces and edges shared by many triangles.
// Errors (InvalidArgument, naming the field and what was expected): no triangle, positions or
// indices not a multiple of 3, a non-finite position, an index ≥ #V, more than 2^32 / 3 triangles
// (the output's vertex ids must fit u32), max_triangles < 1, max_vertices < 3.
Result<SegmentedMesh> segmentMesh(const Geometry& geometry, const SegmentationOptions& options);

}  // namespace lfm
