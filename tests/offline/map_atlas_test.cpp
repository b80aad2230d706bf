#include "offline/compress/map_atlas.h"

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <set>
#include <utility>

#include "lfmformat/reader.h"
#include "lfmformat/validate.h"
#include "lfmformat/writer.h"
#include "offline/map_test_maps.h"

namespace lfm {
namespace {

float texel(const Atlas& a, uint32_t x, uint32_t y, int c) {
  const uint8_t* p = &a.texels[(size_t(y) * a.width + x) * 8 + size_t(c) * 2];
  return float(Eigen::numext::bit_cast<Eigen::half>(uint16_t(p[0] | p[1] << 8)));
}

// Texel (i, j) of a tile's map square, i and j from −gutter to side + gutter − 1.
float tileTexel(const Atlas& a, uint32_t tile, int i, int j, int c) {
  const uint32_t x0 = (tile % a.tileColumns()) * a.tile_width, y0 = (tile / a.tileColumns()) * a.tile_height;
  return texel(a, uint32_t(int(x0 + a.gutter) + i), uint32_t(int(y0 + a.gutter) + j), c);
}

LfmFile packOrDie(const Geometry& g, const LightFieldMaps& m, const AtlasOptions& options = {}) {
  Result<LfmFile> packed = packLightFieldMaps(g, axisFrames(g), m, options);
  EXPECT_TRUE(packed.isOk()) << packed.status().toString();
  return packed.isOk() ? std::move(packed).value() : LfmFile{};
}

TEST(MapAtlas, HalfConversionRoundsToNearestEven) {
  // 1 + 2^-11 is halfway between 1 and the next half (1 + 2^-10): ties go to the even mantissa.
  EXPECT_EQ(roundHalf(1.0f + std::ldexp(1.0f, -11)), 1.0f);
  EXPECT_EQ(roundHalf(1.0f + 3 * std::ldexp(1.0f, -11)), 1.0f + 2 * std::ldexp(1.0f, -10));
  EXPECT_EQ(roundHalf(1.0f + std::ldexp(1.0f, -11) + std::ldexp(1.0f, -20)), 1.0f + std::ldexp(1.0f, -10));
}

TEST(MapAtlas, EveryMapGetsItsOwnTileAndManyMapsSpillIntoSeveralAtlases) {
  const Geometry g = gridMesh(5, 4);  // 40 triangles, 30 vertices
  const LightFieldMaps m = randomMaps(g, 4, 3, 2, 1);
  AtlasOptions options;
  options.max_atlas_size = 20;  // 3 × 3 tiles of 6 texels per atlas
  const LfmFile f = packOrDie(g, m, options);

  // Order: diffuse, then per term its surface atlases and then its view atlases.
  std::vector<AtlasUsage> expected_order;
  expected_order.insert(expected_order.end(), 5, AtlasUsage::Diffuse);  // 40 tiles
  for (int k = 0; k < 2; ++k) {
    expected_order.insert(expected_order.end(), 14, AtlasUsage::Surface);  // 120 tiles
    expected_order.insert(expected_order.end(), 2, AtlasUsage::View);      // 30 tiles of 5 texels, 4 × 4
  }
  ASSERT_EQ(f.atlases.size(), expected_order.size());
  for (size_t i = 0; i < f.atlases.size(); ++i) {
    const Atlas& a = f.atlases[i];
    EXPECT_EQ(a.usage, expected_order[i]) << "atlas " << i;
    EXPECT_LE(a.width, options.max_atlas_size);
    EXPECT_LE(a.height, options.max_atlas_size);
    EXPECT_EQ(a.format, TexelFormat::Rgba16f);
    EXPECT_EQ(a.gutter, 1u);
    EXPECT_EQ(a.tile_width, a.usage == AtlasUsage::View ? 5u : 6u);
    EXPECT_LE(a.tile_count, (a.width / a.tile_width) * (a.height / a.tile_height));
    // Square-ish: at most one row fewer than columns, and no empty row.
    EXPECT_LE(a.height, a.width);
    EXPECT_LE(a.width - a.height, a.tile_width);
    EXPECT_GT(a.tile_count, (a.height / a.tile_height - 1) * (a.width / a.tile_width));
  }
  // Surface and view atlases of a term only hold that term's maps.
  std::set<std::pair<uint32_t, uint32_t>> used;
  auto claim = [&](const TileRef& r, AtlasUsage usage, size_t first_atlas, size_t end_atlas) {
    ASSERT_FALSE(r.isNone());
    ASSERT_GE(r.atlas, first_atlas);
    ASSERT_LT(r.atlas, end_atlas);
    EXPECT_EQ(f.atlases[r.atlas].usage, usage);
    EXPECT_LT(r.tile, f.atlases[r.atlas].tile_count);
    EXPECT_TRUE(used.insert({r.atlas, r.tile}).second) << "tile shared: atlas " << r.atlas << " tile " << r.tile;
  };
  for (const TileRef& r : f.diffuse) claim(r, AtlasUsage::Diffuse, 0, 5);
  for (uint32_t k = 0; k < 2; ++k) {
    for (uint32_t t = 0; t < g.triangleCount(); ++t)
      for (uint32_t c = 0; c < 3; ++c) claim(f.surfaceRef(k, t, c), AtlasUsage::Surface, 5 + 16 * k, 19 + 16 * k);
    for (uint32_t v = 0; v < g.vertexCount(); ++v) claim(f.viewRef(k, v), AtlasUsage::View, 19 + 16 * k, 21 + 16 * k);
  }
  EXPECT_EQ(used.size(), 40u + 2 * (120 + 30));
}

TEST(MapAtlas, NodeTexelsHoldTheMapValuesAndAlphaIsOne) {
  const Geometry g = gridMesh(2, 2);
  const int s = 5, n = 4;
  const LightFieldMaps m = randomMaps(g, s, n, 2, 2);
  const LfmFile f = packOrDie(g, m);
  const size_t nodes = size_t(surfaceNodeCount(s));
  // Inputs are fp16 values already, so the stored half must be exactly the input.
  for (uint32_t t = 0; t < g.triangleCount(); ++t)
    for (int j = 0; j < s; ++j)
      for (int i = 0; i + j < s; ++i)
        for (int c = 0; c < 3; ++c) {
          const TileRef& d = f.diffuse[t];
          ASSERT_EQ(tileTexel(f.atlases[d.atlas], d.tile, i, j, c),
                    m.diffuse[(t * nodes + size_t(surfaceNodeIndex(i, j, s))) * 3 + size_t(c)]);
          for (uint32_t k = 0; k < 2; ++k)
            for (uint32_t corner = 0; corner < 3; ++corner) {
              const TileRef& r = f.surfaceRef(k, t, corner);
              const size_t id = size_t(m.surfaceMapId(int(k), int(t), int(corner), int(g.triangleCount())));
              ASSERT_EQ(tileTexel(f.atlases[r.atlas], r.tile, i, j, c),
                        m.surface_texels[(id * nodes + size_t(surfaceNodeIndex(i, j, s))) * 3 + size_t(c)]);
            }
        }
  for (uint32_t k = 0; k < 2; ++k)
    for (uint32_t v = 0; v < g.vertexCount(); ++v)
      for (int b = 0; b < n; ++b)
        for (int a = 0; a < n; ++a)
          for (int c = 0; c < 3; ++c) {
            const TileRef& r = f.viewRef(k, v);
            const size_t id = size_t(m.viewMapId(int(k), int(v), int(g.vertexCount())));
            ASSERT_EQ(tileTexel(f.atlases[r.atlas], r.tile, a, b, c),
                      m.view_texels[((id * n + size_t(b)) * n + size_t(a)) * 3 + size_t(c)]);
          }
  for (const Atlas& a : f.atlases)
    for (uint32_t y = 0; y < a.height; ++y)
      for (uint32_t x = 0; x < a.width; ++x) ASSERT_EQ(texel(a, x, y, 3), 1.0f);
}

TEST(MapAtlas, BeyondHypotenuseTexelsExtrapolateAndUnusedTexelsAreZero) {
  const Geometry g = gridMesh(2, 1);
  const int s = 6;
  const LightFieldMaps m = randomMaps(g, s, 2, 1, 3);
  const LfmFile f = packOrDie(g, m);
  std::vector<std::pair<const Atlas*, uint32_t>> tiles;
  for (const TileRef& r : f.diffuse) tiles.push_back({&f.atlases[r.atlas], r.tile});
  for (const TileRef& r : f.surface_refs) tiles.push_back({&f.atlases[r.atlas], r.tile});
  for (const auto& [atlas, tile] : tiles)
    for (int c = 0; c < 3; ++c) {
      for (int i = 1; i < s; ++i) {
        const int j = s - i;
        // The stored value is the fp16 rounding of the rule applied to the stored nodes: the
        // nodes are exact, so nothing but the one final rounding may differ.
        const float rule = tileTexel(*atlas, tile, i, j - 1, c) + tileTexel(*atlas, tile, i - 1, j, c) -
                           tileTexel(*atlas, tile, i - 1, j - 1, c);
        ASSERT_EQ(tileTexel(*atlas, tile, i, j, c), roundHalf(rule)) << "texel " << i << "," << j;
      }
      for (int j = 0; j < s; ++j)
        for (int i = 0; i < s; ++i)
          if (i + j > s) {
            ASSERT_EQ(tileTexel(*atlas, tile, i, j, c), 0.0f) << "texel " << i << "," << j;
          }
    }
}

TEST(MapAtlas, GutterRepeatsTheNearestSquareTexel) {
  const Geometry g = gridMesh(2, 1);
  const int s = 4, n = 3;
  const LightFieldMaps m = randomMaps(g, s, n, 1, 4);
  AtlasOptions options;
  options.gutter = 2;
  const LfmFile f = packOrDie(g, m, options);
  for (const Atlas& a : f.atlases) {
    ASSERT_EQ(a.gutter, 2u);
    const int side = int(a.tile_width) - 4;
    EXPECT_EQ(side, a.usage == AtlasUsage::View ? n : s);
    for (uint32_t tile = 0; tile < a.tile_count; ++tile)
      for (int j = -2; j < side + 2; ++j)
        for (int i = -2; i < side + 2; ++i)
          for (int c = 0; c < 4; ++c)
            ASSERT_EQ(tileTexel(a, tile, i, j, c),
                      tileTexel(a, tile, std::clamp(i, 0, side - 1), std::clamp(j, 0, side - 1), c))
                << "tile " << tile << " texel " << i << "," << j;
  }
}

TEST(MapAtlas, PackedFileValidatesAndRoundTripsByteExactly) {
  const Geometry g = gridMesh(3, 2);
  LightFieldMaps m = randomMaps(g, 4, 5, 2, 5);
  m.method = TermMethod::Nmf;
  const LfmFile f = packOrDie(g, m);
  ASSERT_TRUE(validateModel(f).isOk()) << validateModel(f).toString();
  Result<std::vector<uint8_t>> bytes = serializeLfm(f);
  ASSERT_TRUE(bytes.isOk()) << bytes.status().toString();
  Result<LfmFile> read = readLfm(bytes.value());
  ASSERT_TRUE(read.isOk()) << read.status().toString();
  EXPECT_TRUE(read.value() == f);
  Result<std::vector<uint8_t>> again = serializeLfm(read.value());
  ASSERT_TRUE(again.isOk());
  EXPECT_EQ(again.value(), bytes.value());
}

TEST(MapAtlas, TermRecordsAndTheSegmentDescribeTheMaps) {
  const Geometry g = gridMesh(3, 2);
  LightFieldMaps m = randomMaps(g, 3, 6, 3, 6);
  m.method = TermMethod::Nmf;
  // Term 2 has view maps but no surface maps: no triangle draws it.
  std::fill(m.surface_map.begin() + 2 * g.triangleCount() * 3, m.surface_map.end(), -1);
  const LfmFile f = packOrDie(g, m);
  ASSERT_EQ(f.terms.size(), 3u);
  for (const TermRecord& t : f.terms) {
    EXPECT_EQ(t.method, TermMethod::Nmf);
    EXPECT_EQ(t.view_parameterisation, ViewParameterisation::VertexFrame);
    EXPECT_EQ(t.view_projection, ViewProjection::OrthographicXY);
    EXPECT_EQ(t.view_resolution, 6u);
    EXPECT_EQ(t.surface_resolution, 3u);
    EXPECT_EQ(t.surface, ScaleBias{});
    EXPECT_EQ(t.view, ScaleBias{});
  }
  ASSERT_EQ(f.segments.size(), 1u);
  EXPECT_EQ(f.segments[0].first_triangle, 0u);
  EXPECT_EQ(f.segments[0].triangle_count, g.triangleCount());
  EXPECT_EQ(f.segments[0].term_count, 2u);
  EXPECT_EQ(f.segments[0].bounds_min, (Vec3{0, 0, 0}));
  EXPECT_EQ(f.segments[0].bounds_max, (Vec3{3, 2, 0.5f}));
  EXPECT_EQ(f.geometry, g);
  EXPECT_EQ(f.frames, axisFrames(g));
  EXPECT_TRUE(f.metadata_json.empty());
}

TEST(MapAtlas, MissingMapsGetNoneReferences) {
  const Geometry g = gridMesh(2, 2);
  LightFieldMaps m = randomMaps(g, 3, 3, 2, 7);
  const int triangles = int(g.triangleCount()), vertices = int(g.vertexCount());
  m.surface_map[size_t(0 * triangles + 3) * 3 + 1] = -1;
  m.surface_map[size_t(1 * triangles + 5) * 3 + 2] = -1;
  m.view_map[size_t(0 * vertices + 4)] = -1;
  for (int v = 0; v < vertices; ++v) m.view_map[size_t(vertices + v)] = v % 2 ? -1 : m.view_map[size_t(vertices + v)];
  // Two corners sharing one map share its tile.
  m.surface_map[size_t(triangles + 1) * 3] = m.surface_map[size_t(triangles) * 3];
  const LfmFile f = packOrDie(g, m);
  for (int k = 0; k < 2; ++k) {
    for (int t = 0; t < triangles; ++t)
      for (int c = 0; c < 3; ++c)
        EXPECT_EQ(f.surfaceRef(uint32_t(k), uint32_t(t), uint32_t(c)).isNone(), m.surfaceMapId(k, t, c, triangles) < 0);
    for (int v = 0; v < vertices; ++v) {
      const TileRef& r = f.viewRef(uint32_t(k), uint32_t(v));
      EXPECT_EQ(r.isNone(), m.viewMapId(k, v, vertices) < 0);
      if (r.isNone()) {
        EXPECT_EQ(r.tile, TileRef::kNone);
      }
    }
  }
  EXPECT_EQ(f.surfaceRef(1, 1, 0), f.surfaceRef(1, 0, 0));
  EXPECT_TRUE(validateModel(f).isOk());
}

TEST(MapAtlas, NoTermsGivesADiffuseOnlyFile) {
  const Geometry g = gridMesh(1, 1);
  const LightFieldMaps m = randomMaps(g, 4, 4, 0, 8);
  const LfmFile f = packOrDie(g, m);
  EXPECT_TRUE(f.terms.empty());
  EXPECT_TRUE(f.surface_refs.empty());
  EXPECT_TRUE(f.view_refs.empty());
  ASSERT_EQ(f.atlases.size(), 1u);
  EXPECT_EQ(f.atlases[0].usage, AtlasUsage::Diffuse);
  EXPECT_EQ(f.segments[0].term_count, 0u);
  EXPECT_TRUE(validateModel(f).isOk());
}

TEST(MapAtlas, ValuesAreRoundedAndClampedToHalfRange) {
  const Geometry g = gridMesh(1, 1);
  LightFieldMaps m = randomMaps(g, 2, 2, 0, 9);
  m.diffuse[0] = 1e6f;
  m.diffuse[1] = -1e6f;
  m.diffuse[2] = 0.1f;  // not a half: rounded to the nearest one
  const LfmFile f = packOrDie(g, m);
  EXPECT_EQ(tileTexel(f.atlases[0], f.diffuse[0].tile, 0, 0, 2), roundHalf(0.1f));
  EXPECT_NE(roundHalf(0.1f), 0.1f);
  EXPECT_EQ(tileTexel(f.atlases[0], f.diffuse[0].tile, 0, 0, 0), 65504.0f);
  EXPECT_EQ(tileTexel(f.atlases[0], f.diffuse[0].tile, 0, 0, 1), -65504.0f);
}

void expectInvalid(const Geometry& g, const std::vector<VertexFrame>& frames, const LightFieldMaps& m,
                   const std::string& needle, const AtlasOptions& options = {}) {
  Result<LfmFile> r = packLightFieldMaps(g, frames, m, options);
  ASSERT_FALSE(r.isOk()) << "expected an error mentioning " << needle;
  EXPECT_EQ(r.status().code(), StatusCode::InvalidArgument);
  EXPECT_NE(r.status().message().find(needle), std::string::npos) << r.status().message();
}

TEST(MapAtlas, RejectsMapsThatDoNotMatchTheGeometry) {
  const Geometry g = gridMesh(2, 1);
  const std::vector<VertexFrame> frames = axisFrames(g);
  const LightFieldMaps good = randomMaps(g, 3, 3, 2, 10);
  ASSERT_TRUE(packLightFieldMaps(g, frames, good).isOk());

  LightFieldMaps m = good;
  m.diffuse.pop_back();
  expectInvalid(g, frames, m, "diffuse has");
  m = good;
  m.surface_map.pop_back();
  expectInvalid(g, frames, m, "surface_map has");
  m = good;
  m.surface_map[3] = int32_t(m.surface_texels.size());
  expectInvalid(g, frames, m, "surface_map entry 3");
  m = good;
  m.surface_map[2] = -2;
  expectInvalid(g, frames, m, "surface_map entry 2");
  m = good;
  m.view_map[1] = int32_t(m.view_map.size());
  expectInvalid(g, frames, m, "view_map entry 1");
  m = good;
  m.view_map.push_back(0);
  expectInvalid(g, frames, m, "view_map has");
  m = good;
  m.view_texels.pop_back();
  expectInvalid(g, frames, m, "view_texels has");
  m = good;
  m.surface_texels.push_back(0);
  expectInvalid(g, frames, m, "surface_texels has");
  m = good;
  m.surface_resolution = 1;
  expectInvalid(g, frames, m, "surface_resolution 1");
  m = good;
  m.view_resolution = 1;
  expectInvalid(g, frames, m, "view_resolution 1");
  m = good;
  m.view_texels[5] = std::nanf("");
  expectInvalid(g, frames, m, "view_texels value 5 is not finite");
  expectInvalid(g, std::vector<VertexFrame>(frames.begin(), frames.end() - 1), good, "vertex frames");
  AtlasOptions tiny;
  tiny.max_atlas_size = 4;
  expectInvalid(g, frames, good, "does not fit max_atlas_size", tiny);
  Geometry bad = g;
  bad.indices[4] = g.vertexCount();
  expectInvalid(bad, frames, good, "triangle 1 index");
}

}  // namespace
}  // namespace lfm
