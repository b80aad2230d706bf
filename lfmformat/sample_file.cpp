#include "lfmformat/sample_file.h"

#include "lfmformat/frame_codec.h"
#include "lfmformat/half_float.h"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace lfm {
namespace {

Vec3 normalize(Vec3 v) {
  float n = std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z);
  return {v.x / n, v.y / n, v.z / n};
}
Vec3 cross(Vec3 a, Vec3 b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }

// Normal = direction from the centre; tangent from the world axis least aligned with it. As
// the file stores it (storedFrame), so that the sample reads back as it was made.
VertexFrame frameFor(Vec3 p) {
  Vec3 n = normalize(p);
  Vec3 up = std::fabs(n.z) < 0.9f ? Vec3{0, 0, 1} : Vec3{1, 0, 0};
  Vec3 x = normalize(cross(up, n));
  return storedFrame({x, cross(n, x), n});
}

Atlas makeAtlas(AtlasUsage usage, TexelFormat format, uint32_t size, uint32_t tile, uint32_t tiles) {
  Atlas a;
  a.usage = usage;
  a.format = format;
  a.width = a.height = size;
  a.tile_width = a.tile_height = tile;
  a.tile_count = tiles;
  a.gutter = 1;
  a.texels.resize(texelBytes(format, size, size));
  for (size_t i = 0; i < a.texels.size(); ++i) a.texels[i] = uint8_t((i * 37 + 11) & 0xFF);
  if (format == TexelFormat::Rgba16f)
    for (size_t i = 0; i + 1 < a.texels.size(); i += 2) {
      uint16_t h = floatToHalf(float(int(i / 2 % 17) - 8) / 16.0f);
      std::memcpy(&a.texels[i], &h, 2);
    }
  return a;
}

}  // namespace

LfmFile makeSampleLfm() {
  LfmFile f;
  const Vec3 corners[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  for (const Vec3& p : corners) {
    f.geometry.positions.insert(f.geometry.positions.end(), {p.x, p.y, p.z});
    f.frames.push_back(frameFor(p));
  }
  // Upper four faces (around +Z) then lower four, counter-clockwise seen from outside.
  f.geometry.indices = {0, 2, 4, 2, 1, 4, 1, 3, 4, 3, 0, 4, 2, 0, 5, 1, 2, 5, 3, 1, 5, 0, 3, 5};
  f.segments = {{0, 4, 2, {-1, -1, 0}, {1, 1, 1}}, {4, 4, 1, {-1, -1, -1}, {1, 1, 0}}};

  TermRecord pca;
  // Resolutions that fill the 8-texel tiles below with their 1-texel gutters, so that a renderer
  // can sample the file as docs/light-field-maps.md says.
  pca.view_resolution = 6;
  pca.surface_resolution = 6;
  pca.surface = {{2, 2, 2}, {-1, -1, -1}};  // signed maps stored in [0, 1]
  pca.view = {{1.5f, 1.5f, 1.5f}, {-0.75f, -0.75f, -0.75f}};
  f.terms = {pca, pca};

  f.atlases.push_back(makeAtlas(AtlasUsage::Diffuse, TexelFormat::Rgba8, 16, 4, 8));
  f.atlases.push_back(makeAtlas(AtlasUsage::Surface, TexelFormat::Bc1Rgb, 32, 8, 16));
  f.atlases.push_back(makeAtlas(AtlasUsage::View, TexelFormat::Rgba16f, 16, 8, 4));
  f.atlases[1].tile_scale_bias.resize(16);
  for (uint32_t i = 0; i < 16; ++i) f.atlases[1].tile_scale_bias[i] = {{1.0f + i, 1, 1}, {-0.5f, 0, 0.25f}};

  for (uint32_t t = 0; t < 8; ++t) f.diffuse.push_back({0, t});
  const uint32_t triangles = f.geometry.triangleCount(), vertices = f.geometry.vertexCount();
  for (uint32_t k = 0; k < 2; ++k) {
    for (uint32_t t = 0; t < triangles; ++t)
      for (uint32_t c = 0; c < 3; ++c) {
        // The lower segment is matte: it needs only the first term.
        bool used = k == 0 || t < 4;
        f.surface_refs.push_back(used ? TileRef{1, (t * 3 + c + k) % 16} : TileRef{});
      }
    for (uint32_t v = 0; v < vertices; ++v) f.view_refs.push_back(v == 5 && k == 1 ? TileRef{} : TileRef{2, v % 4});
  }
  f.metadata_json =
      "{\"provenance\": {\"tool\": \"lfmsample\", \"note\": \"synthetic maps, not a fitted light field\"}, "
      "\"stats\": {\"terms\": 2, \"triangles\": 8}}";
  return f;
}

}  // namespace lfm
