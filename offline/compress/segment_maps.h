#pragma once
// Moves an object's light-field maps onto its segmented mesh (segmentMesh): triangles reordered,
// border vertices copied once per segment. The map pools are untouched; only the references
// follow the triangles and vertices.

#include <vector>

#include "lfmformat/model.h"
#include "offline/compress/segmentation.h"
#include "offline/fit/light_field.h"

namespace lfm {

// maps: sized for the mesh segmentMesh was given (its triangle and vertex counts). The result
// refers to the same pools: diffuse_map, surface_map and view_map follow source_triangle and
// source_vertex (diffuse_map is filled in when maps had none).
LightFieldMaps segmentMaps(const LightFieldMaps& maps, const SegmentedMesh& segmented, uint32_t input_triangle_count,
                           uint32_t input_vertex_count);

// One frame per output vertex: its source vertex's.
std::vector<VertexFrame> segmentFrames(const std::vector<VertexFrame>& frames, const SegmentedMesh& segmented);

}  // namespace lfm
