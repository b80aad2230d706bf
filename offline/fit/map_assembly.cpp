#include "offline/fit/map_assembly.h"

#include <algorithm>

#include "offline/fit/map_precision.h"

namespace lfm {
namespace {

// Where each (triangle, corner) sits in its vertex's rows: ring position × node count.
std::vector<uint32_t> ringPositionOfCorner(const ConversionMesh& mesh) {
  std::vector<uint32_t> position(size_t(mesh.triangleCount()) * 3);
  for (uint32_t v = 0; v < mesh.vertexCount(); ++v) {
    for (uint32_t r = mesh.ring_offsets[v]; r < mesh.ring_offsets[v + 1]; ++r) {
      position[size_t(mesh.ring[r].triangle) * 3 + mesh.ring[r].corner] = r - mesh.ring_offsets[v];
    }
  }
  return position;
}

void gatherDiffuse(const ConversionMesh& mesh, const std::vector<VertexFit>& vertices,
                   const std::vector<uint32_t>& ring_position, int nodes, LightFieldMaps* maps) {
  const uint32_t triangles = mesh.triangleCount();
  maps->diffuse.assign(size_t(triangles) * nodes * 3, 0.0f);
  for (uint32_t t = 0; t < triangles; ++t) {
    for (uint32_t c = 0; c < 3; ++c) {
      const VertexFit& r = vertices[mesh.geometry.indices[size_t(t) * 3 + c]];
      const size_t row0 = size_t(ring_position[size_t(t) * 3 + c]) * nodes;
      for (size_t i = 0; i < size_t(nodes) * 3; ++i) maps->diffuse[size_t(t) * nodes * 3 + i] += r.base[row0 * 3 + i];
    }
  }
  // Sums of rounded corner bases are rounded again: the diffuse atlas stores them at map precision.
  for (float& value : maps->diffuse) value = roundToPrecision(value, maps->precision);
}

void gatherTerm(const ConversionMesh& mesh, const std::vector<VertexFit>& vertices,
                const std::vector<uint32_t>& ring_position, int nodes, int grid, int k, LightFieldMaps* maps) {
  const uint32_t triangles = mesh.triangleCount(), vertex_count = mesh.vertexCount();
  for (uint32_t t = 0; t < triangles; ++t) {
    for (uint32_t c = 0; c < 3; ++c) {
      const VertexFit& r = vertices[mesh.geometry.indices[size_t(t) * 3 + c]];
      if (k >= r.terms) continue;
      const size_t row0 = size_t(ring_position[size_t(t) * 3 + c]) * nodes;
      maps->surface_map[(size_t(k) * triangles + t) * 3 + c] =
          int32_t(maps->surface_texels.size() / (size_t(nodes) * 3));
      const float* src = &r.u[(size_t(k) * r.rows + row0) * 3];
      maps->surface_texels.insert(maps->surface_texels.end(), src, src + size_t(nodes) * 3);
    }
  }
  for (uint32_t v = 0; v < vertex_count; ++v) {
    const VertexFit& r = vertices[v];
    if (k >= r.terms) continue;
    maps->view_map[size_t(k) * vertex_count + v] = int32_t(maps->view_texels.size() / (size_t(grid) * 3));
    const float* src = &r.v[size_t(k) * grid * 3];
    maps->view_texels.insert(maps->view_texels.end(), src, src + size_t(grid) * 3);
  }
}

}  // namespace

LightFieldMaps assembleMaps(const ConversionMesh& mesh, const std::vector<VertexFit>& vertices,
                            const MapAssemblyOptions& options) {
  const int nodes = surfaceNodeCount(options.surface_resolution);
  const int grid = options.view_resolution * options.view_resolution;
  LightFieldMaps maps;
  maps.method = options.method;
  maps.surface_resolution = options.surface_resolution;
  maps.view_resolution = options.view_resolution;
  maps.precision = options.precision;
  for (const VertexFit& r : vertices) maps.term_count = std::max(maps.term_count, r.terms);
  const int terms = maps.term_count;

  const std::vector<uint32_t> ring_position = ringPositionOfCorner(mesh);
  gatherDiffuse(mesh, vertices, ring_position, nodes, &maps);
  maps.surface_map.assign(size_t(terms) * mesh.triangleCount() * 3, -1);
  maps.view_map.assign(size_t(terms) * mesh.vertexCount(), -1);
  for (int k = 0; k < terms; ++k) gatherTerm(mesh, vertices, ring_position, nodes, grid, k, &maps);
  return maps;
}

}  // namespace lfm
