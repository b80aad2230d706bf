#include "offline/compress/segment_maps.h"

namespace lfm {

LightFieldMaps segmentMaps(const LightFieldMaps& maps, const SegmentedMesh& segmented, uint32_t input_triangle_count,
                           uint32_t input_vertex_count) {
  LightFieldMaps out = maps;
  const size_t triangles = segmented.source_triangle.size(), vertices = segmented.source_vertex.size();
  out.diffuse_map.resize(triangles);
  for (size_t t = 0; t < triangles; ++t) {
    const uint32_t source = segmented.source_triangle[t];
    out.diffuse_map[t] = maps.diffuse_map.empty() ? int32_t(source) : maps.diffuse_map[source];
  }
  out.surface_map.resize(size_t(maps.term_count) * triangles * 3);
  out.view_map.resize(size_t(maps.term_count) * vertices);
  for (size_t k = 0; k < size_t(maps.term_count); ++k) {
    for (size_t t = 0; t < triangles; ++t)
      for (size_t c = 0; c < 3; ++c)
        out.surface_map[(k * triangles + t) * 3 + c] =
            maps.surface_map[(k * input_triangle_count + segmented.source_triangle[t]) * 3 + c];
    for (size_t v = 0; v < vertices; ++v)
      out.view_map[k * vertices + v] = maps.view_map[k * input_vertex_count + segmented.source_vertex[v]];
  }
  return out;
}

std::vector<VertexFrame> segmentFrames(const std::vector<VertexFrame>& frames, const SegmentedMesh& segmented) {
  std::vector<VertexFrame> out(segmented.source_vertex.size());
  for (size_t v = 0; v < out.size(); ++v) out[v] = frames[segmented.source_vertex[v]];
  return out;
}

}  // namespace lfm
