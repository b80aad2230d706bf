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
  // in each (its view maps then live in each segment's atlases).
  Geometry geometry;
  std::vector<uint32_t> source_vertex;    // per output vertex: the input vertex it copies
  std::vector<uint32_t> source_triangle;  // per output triangle: the input triangle
  std::vector<Segment> segments;          // ranges and bounds; term_count left 0 for the caller
};

// Errors (InvalidArgument): an empty mesh, indices out of range, a budget below its minimum.
Result<SegmentedMesh> segmentMesh(const Geometry& geometry, const SegmentationOptions& options);

}  // namespace lfm
