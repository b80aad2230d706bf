#pragma once
// Small meshes and random light-field maps for the packing and compression tests.

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "lfmformat/model.h"
#include "offline/fit/light_field.h"

namespace lfm {

inline float roundHalf(float v) { return float(Eigen::half(v)); }

// Deterministic values on every platform (std:: distributions are not specified bit for bit).
struct SplitMix {
  uint64_t state;
  float uniform(float lo, float hi) {  // fp16-exact, as the caller of the packer guarantees
    uint64_t z = (state += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    z ^= z >> 31;
    return roundHalf(lo + (hi - lo) * float(z >> 40) / float(1 << 24));
  }
};

// cols × rows unit quads in the z = 0 plane, two triangles each.
inline Geometry gridMesh(int cols, int rows) {
  Geometry g;
  for (int y = 0; y <= rows; ++y)
    for (int x = 0; x <= cols; ++x) g.positions.insert(g.positions.end(), {float(x), float(y), 0.5f * float(x % 2)});
  for (int y = 0; y < rows; ++y)
    for (int x = 0; x < cols; ++x) {
      const uint32_t a = uint32_t(y * (cols + 1) + x), b = a + 1, c = a + uint32_t(cols) + 1, d = c + 1;
      g.indices.insert(g.indices.end(), {a, b, d, a, d, c});
    }
  return g;
}

inline std::vector<VertexFrame> axisFrames(const Geometry& g) {
  return std::vector<VertexFrame>(g.vertexCount(), VertexFrame{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}});
}

// Every corner and vertex has its own map for every term; values random in [-2, 2].
inline LightFieldMaps randomMaps(const Geometry& g, int s, int n, int k, uint64_t seed) {
  SplitMix rng{seed};
  LightFieldMaps m;
  m.surface_resolution = s;
  m.view_resolution = n;
  m.term_count = k;
  const size_t triangles = g.triangleCount(), vertices = g.vertexCount(), nodes = size_t(surfaceNodeCount(s));
  m.diffuse.resize(triangles * nodes * 3);
  for (float& v : m.diffuse) v = rng.uniform(-2, 2);
  for (size_t i = 0; i < size_t(k) * triangles * 3; ++i) m.surface_map.push_back(int32_t(i));
  m.surface_texels.resize(m.surface_map.size() * nodes * 3);
  for (float& v : m.surface_texels) v = rng.uniform(-2, 2);
  for (size_t i = 0; i < size_t(k) * vertices; ++i) m.view_map.push_back(int32_t(i));
  m.view_texels.resize(m.view_map.size() * size_t(n) * n * 3);
  for (float& v : m.view_texels) v = rng.uniform(-2, 2);
  return m;
}

}  // namespace lfm
