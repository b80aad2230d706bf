#include "lfmformat/mesh_closure.h"

#include <algorithm>
#include <array>
#include <cstring>
#include <numeric>
#include <unordered_map>
#include <vector>

namespace lfm {
namespace {

using PositionKey = std::array<uint32_t, 3>;

struct PositionKeyHash {
  size_t operator()(const PositionKey& k) const {
    uint64_t h = 1469598103934665603ull;
    for (uint32_t v : k) h = (h ^ v) * 1099511628211ull;
    return size_t(h);
  }
};

uint32_t floatBits(float f) {
  if (f == 0.0f) f = 0.0f;  // -0 and +0 are one position
  uint32_t bits;
  std::memcpy(&bits, &f, 4);
  return bits;
}

// One id per distinct position, so that faces split at creases still share their edges.
std::vector<uint32_t> positionIds(const Geometry& g) {
  std::unordered_map<PositionKey, uint32_t, PositionKeyHash> ids;
  ids.reserve(g.vertexCount());
  std::vector<uint32_t> id_of_vertex(g.vertexCount());
  for (uint32_t v = 0; v < g.vertexCount(); ++v) {
    const float* p = &g.positions[size_t(v) * 3];
    const PositionKey key = {floatBits(p[0]), floatBits(p[1]), floatBits(p[2])};
    id_of_vertex[v] = ids.emplace(key, uint32_t(ids.size())).first->second;
  }
  return id_of_vertex;
}

// Undirected edge (lo, hi) and whether the triangle walks it lo → hi, packed so that one sort
// groups each edge's uses. Ids are below 2^26 (the format's vertex limit), so 27 bits each fit.
uint64_t edgeKey(uint32_t from, uint32_t to) {
  const uint64_t lo = std::min(from, to), hi = std::max(from, to);
  return (lo << 28 | hi) << 1 | (from < to ? 1u : 0u);
}

void classifyEdges(std::vector<uint64_t>& keys, MeshClosure* out) {
  std::sort(keys.begin(), keys.end());
  for (size_t i = 0; i < keys.size();) {
    size_t j = i;
    uint32_t forward = 0;
    while (j < keys.size() && keys[j] >> 1 == keys[i] >> 1) forward += uint32_t(keys[j++] & 1);
    const size_t uses = j - i;
    if (uses == 1)
      ++out->boundary_edges;
    else if (uses > 2)
      ++out->non_manifold_edges;
    else if (forward != 1)
      ++out->misoriented_edges;
    i = j;
  }
}

uint32_t findRoot(std::vector<uint32_t>& parent, uint32_t x) {
  while (parent[x] != x) x = parent[x] = parent[parent[x]];
  return x;
}

// Signed volume per edge-connected piece, about the bounding-box centre so that a mesh far
// from the origin does not lose its volume to cancellation.
std::vector<double> pieceVolumes(const Geometry& g, const std::vector<uint32_t>& ids, uint32_t id_count) {
  std::vector<uint32_t> parent(id_count);
  std::iota(parent.begin(), parent.end(), 0u);
  for (uint32_t t = 0; t < g.triangleCount(); ++t)
    for (int c = 1; c < 3; ++c) {
      const uint32_t a = findRoot(parent, ids[g.indices[size_t(t) * 3]]);
      const uint32_t b = findRoot(parent, ids[g.indices[size_t(t) * 3 + c]]);
      if (a != b) parent[a] = b;
    }
  double lo[3], hi[3];
  for (int a = 0; a < 3; ++a) lo[a] = hi[a] = g.positions[a];
  for (size_t i = 0; i < g.positions.size(); ++i) {
    lo[i % 3] = std::min(lo[i % 3], double(g.positions[i]));
    hi[i % 3] = std::max(hi[i % 3], double(g.positions[i]));
  }
  // Pieces are numbered by the triangles that have them, so unreferenced vertices make none.
  std::unordered_map<uint32_t, uint32_t> piece_of_root;
  std::vector<double> volumes;
  for (uint32_t t = 0; t < g.triangleCount(); ++t) {
    const uint32_t root = findRoot(parent, ids[g.indices[size_t(t) * 3]]);
    const uint32_t piece = piece_of_root.emplace(root, uint32_t(piece_of_root.size())).first->second;
    if (piece == volumes.size()) volumes.push_back(0.0);
    double p[3][3];
    for (int c = 0; c < 3; ++c)
      for (int a = 0; a < 3; ++a)
        p[c][a] = g.positions[size_t(g.indices[size_t(t) * 3 + c]) * 3 + a] - (lo[a] + hi[a]) / 2;
    const double det = p[0][0] * (p[1][1] * p[2][2] - p[1][2] * p[2][1]) -
                       p[0][1] * (p[1][0] * p[2][2] - p[1][2] * p[2][0]) +
                       p[0][2] * (p[1][0] * p[2][1] - p[1][1] * p[2][0]);
    volumes[piece] += det / 6;
  }
  return volumes;
}

std::string firstReason(const MeshClosure& m) {
  if (m.degenerate_triangles)
    return std::to_string(m.degenerate_triangles) + " triangles with two corners at one position";
  if (m.boundary_edges) return std::to_string(m.boundary_edges) + " boundary edges (holes)";
  if (m.non_manifold_edges) return std::to_string(m.non_manifold_edges) + " edges shared by more than two triangles";
  if (m.misoriented_edges)
    return std::to_string(m.misoriented_edges) + " edges whose two triangles wind the same way (flipped neighbour)";
  if (m.non_positive_components)
    return std::to_string(m.non_positive_components) + " of " + std::to_string(m.components) +
           " pieces have signed volume <= 0 (inside out: triangles must be counter-clockwise seen from outside)";
  return "";
}

}  // namespace

MeshClosure analyseClosure(const Geometry& g) {
  MeshClosure out;
  if (g.vertexCount() == 0 || g.triangleCount() == 0) {
    out.reason = "empty mesh";
    return out;
  }
  const std::vector<uint32_t> ids = positionIds(g);
  const uint32_t id_count = ids.empty() ? 0 : *std::max_element(ids.begin(), ids.end()) + 1;
  std::vector<uint64_t> keys;
  keys.reserve(size_t(g.triangleCount()) * 3);
  for (uint32_t t = 0; t < g.triangleCount(); ++t) {
    const uint32_t c[3] = {ids[g.indices[size_t(t) * 3]], ids[g.indices[size_t(t) * 3 + 1]],
                           ids[g.indices[size_t(t) * 3 + 2]]};
    if (c[0] == c[1] || c[1] == c[2] || c[2] == c[0]) {
      ++out.degenerate_triangles;
      continue;
    }
    for (int e = 0; e < 3; ++e) keys.push_back(edgeKey(c[e], c[(e + 1) % 3]));
  }
  classifyEdges(keys, &out);
  const std::vector<double> volumes = pieceVolumes(g, ids, id_count);
  out.components = uint32_t(volumes.size());
  for (double v : volumes) {
    out.signed_volume += v;
    if (!(v > 0)) ++out.non_positive_components;
  }
  out.reason = firstReason(out);
  out.closed_oriented = out.reason.empty();
  return out;
}

}  // namespace lfm
