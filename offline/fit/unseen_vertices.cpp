#include "offline/fit/unseen_vertices.h"

#include <algorithm>
#include <array>

#include "offline/fit/light_field.h"

namespace lfm {
namespace {

// Radiance at a seen vertex: its base layer at a corner node of its ring, where its hat is 1.
std::array<float, 3> radianceAtVertex(const ConversionMesh& mesh, const VertexFit& r, uint32_t v, int s) {
  const RingCorner& corner = mesh.ring[mesh.ring_offsets[v]];
  const int node = surfaceNodeIndex(corner.corner == 1 ? s - 1 : 0, corner.corner == 2 ? s - 1 : 0, s);
  return {r.base[size_t(node) * 3], r.base[size_t(node) * 3 + 1], r.base[size_t(node) * 3 + 2]};
}

template <typename Fn>
void forEachNeighbour(const ConversionMesh& mesh, uint32_t v, Fn&& fn) {
  for (uint32_t r = mesh.ring_offsets[v]; r < mesh.ring_offsets[v + 1]; ++r) {
    const uint32_t* tri = &mesh.geometry.indices[size_t(mesh.ring[r].triangle) * 3];
    for (int k = 0; k < 3; ++k) {
      if (tri[k] != v) fn(tri[k]);
    }
  }
}

// The vertex's diffuse layer: colour at the vertex, falling off linearly (its hat) across each
// ring triangle.
void paintBase(const ConversionMesh& mesh, uint32_t v, int s, const std::array<float, 3>& colour, VertexFit* r) {
  const int nodes = surfaceNodeCount(s);
  for (uint32_t ring = mesh.ring_offsets[v]; ring < mesh.ring_offsets[v + 1]; ++ring) {
    const uint32_t corner = mesh.ring[ring].corner;
    const size_t row0 = size_t(ring - mesh.ring_offsets[v]) * nodes;
    for (int j = 0; j < s; ++j) {
      for (int i = 0; i + j < s; ++i) {
        const double bary[3] = {1.0 - double(i + j) / (s - 1), double(i) / (s - 1), double(j) / (s - 1)};
        const size_t row = row0 + surfaceNodeIndex(i, j, s);
        for (int c = 0; c < 3; ++c) r->base[row * 3 + c] = float(bary[corner] * colour[c]);
      }
    }
  }
}

}  // namespace

uint32_t fillUnseenVertices(const ConversionMesh& mesh, int s, std::vector<VertexFit>* vertices) {
  const uint32_t vertex_count = mesh.vertexCount();
  std::vector<std::array<float, 3>> colour(vertex_count);
  std::vector<char> known(vertex_count, 0);
  std::vector<uint32_t> frontier;
  for (uint32_t v = 0; v < vertex_count; ++v) {
    if (!(*vertices)[v].seen) continue;
    colour[v] = radianceAtVertex(mesh, (*vertices)[v], v, s);
    known[v] = 1;
    frontier.push_back(v);
  }
  uint32_t filled = 0;
  while (!frontier.empty()) {
    // The next layer: unknown vertices next to known ones, in vertex order (deterministic).
    std::vector<uint32_t> layer;
    for (uint32_t v : frontier)
      forEachNeighbour(mesh, v, [&](uint32_t u) {
        if (!known[u]) layer.push_back(u);
      });
    std::sort(layer.begin(), layer.end());
    layer.erase(std::unique(layer.begin(), layer.end()), layer.end());
    // Colours first, from the layers before this one only; then the layer becomes known.
    for (uint32_t v : layer) {
      std::array<double, 3> sum{0, 0, 0};
      int count = 0;
      forEachNeighbour(mesh, v, [&](uint32_t u) {
        if (known[u] != 1) return;
        for (int c = 0; c < 3; ++c) sum[c] += colour[u][c];
        ++count;
      });
      for (int c = 0; c < 3; ++c) colour[v][c] = float(sum[c] / count);
    }
    for (uint32_t v : layer) {
      known[v] = 1;
      paintBase(mesh, v, s, colour[v], &(*vertices)[v]);
      ++filled;
    }
    frontier = std::move(layer);
  }
  return filled;
}

}  // namespace lfm
