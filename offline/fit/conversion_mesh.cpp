#include "offline/fit/conversion_mesh.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <unordered_map>

#include "lfmformat/frame_codec.h"
#include "lfmformat/geometry_codec.h"

namespace lfm {
namespace {

struct PositionHash {
  size_t operator()(const std::array<uint32_t, 3>& key) const {
    uint64_t h = 1469598103934665603ull;
    for (uint32_t word : key) h = (h ^ word) * 1099511628211ull;
    return size_t(h);
  }
};

// Adding +0 folds -0 into +0 so that the two zeros weld.
std::array<uint32_t, 3> positionKey(const float* p) {
  std::array<uint32_t, 3> key;
  for (int i = 0; i < 3; ++i) {
    const float value = p[i] + 0.0f;
    std::memcpy(&key[i], &value, 4);
  }
  return key;
}

using Dvec = std::array<double, 3>;
Dvec sub(const float* a, const float* b) { return {double(a[0]) - b[0], double(a[1]) - b[1], double(a[2]) - b[2]}; }
Dvec cross(const Dvec& a, const Dvec& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
double dot(const Dvec& a, const Dvec& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
double norm(const Dvec& a) { return std::sqrt(dot(a, a)); }

// Angle of the triangle at corner `at` between the edges towards the other two corners.
double cornerAngle(const float* at, const float* b, const float* c) {
  const Dvec e1 = sub(b, at), e2 = sub(c, at);
  return std::atan2(norm(cross(e1, e2)), dot(e1, e2));
}

}  // namespace

VertexFrame frameFromNormal(const Vec3& z) { return referenceFrame(z); }

namespace {

// Welds vertices at bit-identical positions, drops the triangles welding collapsed and the
// vertices no triangle uses; survivors keep their relative order.
void weld(const std::vector<float>& positions, const std::vector<uint32_t>& indices, ConversionMesh* out) {
  const uint32_t input_vertices = uint32_t(positions.size() / 3);
  // Weld: the first vertex at a position represents it.
  std::unordered_map<std::array<uint32_t, 3>, uint32_t, PositionHash> first_at;
  first_at.reserve(input_vertices);
  std::vector<uint32_t> representative(input_vertices);
  for (uint32_t v = 0; v < input_vertices; ++v) {
    auto [it, inserted] = first_at.emplace(positionKey(&positions[size_t(v) * 3]), v);
    representative[v] = it->second;
    if (!inserted) ++out->vertices_welded;
  }

  std::vector<uint32_t> kept_indices;
  kept_indices.reserve(indices.size());
  for (size_t t = 0; t < indices.size(); t += 3) {
    const uint32_t a = representative[indices[t]], b = representative[indices[t + 1]],
                   c = representative[indices[t + 2]];
    if (a == b || b == c || a == c) {
      ++out->triangles_dropped;
      continue;
    }
    kept_indices.insert(kept_indices.end(), {a, b, c});
  }

  // Compact the vertices that survive, in input order.
  std::vector<uint32_t> new_id(input_vertices, UINT32_MAX);
  for (uint32_t index : kept_indices) new_id[index] = 0;
  uint32_t vertex_count = 0;
  for (uint32_t v = 0; v < input_vertices; ++v) {
    if (new_id[v] == 0) new_id[v] = vertex_count++;
  }
  std::vector<float> kept_positions(size_t(vertex_count) * 3);
  for (uint32_t v = 0; v < input_vertices; ++v) {
    if (new_id[v] == UINT32_MAX) continue;
    std::copy_n(&positions[size_t(v) * 3], 3, &kept_positions[size_t(new_id[v]) * 3]);
  }
  out->geometry.positions = std::move(kept_positions);
  out->geometry.indices.resize(kept_indices.size());
  for (size_t i = 0; i < kept_indices.size(); ++i) out->geometry.indices[i] = new_id[kept_indices[i]];
}

// Moves the welded vertices onto the grid the .lfm file stores (storedGeometry), so that the
// fit sees the positions the renderer will draw. Snapping can bring two vertices together;
// they are welded again and the result snapped again, until nothing moves. Without a grid
// Draco can hold (degenerate or extreme ranges) the positions stay lossless.
void snapToStoredGrid(uint32_t position_bits, ConversionMesh* out) {
  if (position_bits == 0 || out->geometry.positions.empty()) return;
  for (int pass = 0; pass < 4; ++pass) {
    Geometry quantised = out->geometry;
    quantised.position_quantization_bits = position_bits;
    Result<Geometry> stored = storedGeometry(quantised);
    if (!stored.isOk()) break;
    if (stored.value().positions == out->geometry.positions) {
      out->geometry.position_quantization_bits = position_bits;
      return;
    }
    weld(stored.value().positions, stored.value().indices, out);
  }
  // No fixed point after welding: keep the last positions, stored lossless (they are exact).
  out->geometry.position_quantization_bits = 0;
}

}  // namespace

ConversionMesh prepareConversionMesh(const TriangleMesh& mesh, uint32_t position_bits) {
  ConversionMesh out;
  weld(mesh.positions, mesh.indices, &out);
  snapToStoredGrid(position_bits, &out);
  const uint32_t vertex_count = out.geometry.vertexCount();

  const uint32_t triangle_count = out.geometry.triangleCount();
  const float* p = out.geometry.positions.data();
  const uint32_t* tri = out.geometry.indices.data();

  // Face normals and angle-weighted vertex normals.
  out.face_normals.assign(size_t(triangle_count) * 3, 0.0f);
  std::vector<Dvec> vertex_normal(vertex_count, Dvec{0, 0, 0});
  for (uint32_t t = 0; t < triangle_count; ++t) {
    const float* c[3] = {p + tri[3 * t] * 3, p + tri[3 * t + 1] * 3, p + tri[3 * t + 2] * 3};
    const Dvec n = cross(sub(c[1], c[0]), sub(c[2], c[0]));
    const double length = norm(n);
    if (!(length > 0)) continue;
    const Dvec unit = {n[0] / length, n[1] / length, n[2] / length};
    for (int i = 0; i < 3; ++i) out.face_normals[size_t(t) * 3 + i] = float(unit[i]);
    for (int k = 0; k < 3; ++k) {
      const double angle = cornerAngle(c[k], c[(k + 1) % 3], c[(k + 2) % 3]);
      for (int i = 0; i < 3; ++i) vertex_normal[tri[3 * t + k]][i] += angle * unit[i];
    }
  }
  out.frames.resize(vertex_count);
  for (uint32_t v = 0; v < vertex_count; ++v) {
    const double length = norm(vertex_normal[v]);
    // A vertex whose ring normals cancel (a fin, or only zero-area triangles) has no surface
    // orientation; any frame is as good as another, so take +z.
    const Vec3 z = length > 1e-12 ? Vec3{float(vertex_normal[v][0] / length), float(vertex_normal[v][1] / length),
                                         float(vertex_normal[v][2] / length)}
                                  : Vec3{0, 0, 1};
    // The frame the file stores (FRMC is lossy): the maps are fitted in exactly that frame.
    out.frames[v] = storedFrame(frameFromNormal(z));
  }

  // Rings, in triangle order.
  out.ring_offsets.assign(vertex_count + 1, 0);
  for (uint32_t index : out.geometry.indices) ++out.ring_offsets[index + 1];
  for (uint32_t v = 0; v < vertex_count; ++v) out.ring_offsets[v + 1] += out.ring_offsets[v];
  out.ring.resize(out.geometry.indices.size());
  std::vector<uint32_t> fill(out.ring_offsets.begin(), out.ring_offsets.end() - 1);
  for (uint32_t t = 0; t < triangle_count; ++t) {
    for (uint32_t k = 0; k < 3; ++k) out.ring[fill[tri[3 * t + k]]++] = {t, k};
  }
  return out;
}

}  // namespace lfm
