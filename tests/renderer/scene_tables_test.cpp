#include "renderer/scene_tables.h"

#include <gtest/gtest.h>

#include <cmath>

#include <algorithm>

#include "renderer/render_test_scenes.h"

namespace lfm::renderer {
namespace {

using render_testing::makeWavyGrid;
using render_testing::toRgba8Atlases;
using render_testing::WavyGridOptions;

// docs/light-field-maps.md: node (0, 0) of a tile is the texel centre tile_x + g + 0.5; surface
// maps scale b by S − 1, view maps X + 1 by (N − 1) / 2, diffuse maps by tile_width − 2g − 1.
TEST(SceneTables, MapRefsAddressTheTileNodeGrid) {
  const LfmFile file = makeWavyGrid();
  auto tables = buildSceneTables(file);
  ASSERT_TRUE(tables.isOk()) << tables.status().toString();
  const SceneTables& t = tables.value();
  const uint32_t triangles = file.geometry.triangleCount();
  ASSERT_EQ(t.surface_refs.size(), size_t(file.terms.size()) * triangles * 3);
  ASSERT_EQ(t.view_refs.size(), size_t(file.terms.size()) * file.geometry.vertexCount());
  for (uint32_t k = 0; k < file.terms.size(); ++k)
    for (uint32_t tri = 0; tri < triangles; ++tri)
      for (uint32_t c = 0; c < 3; ++c) {
        const TileRef& ref = file.surfaceRef(k, tri, c);
        const gpu::GpuMapRef& g = t.surface_refs[(size_t(k) * triangles + tri) * 3 + c];
        if (ref.isNone()) {
          EXPECT_EQ(g.atlas, LFM_NO_ATLAS);
          continue;
        }
        const Atlas& a = file.atlases[ref.atlas];
        EXPECT_EQ(g.atlas, ref.atlas);
        EXPECT_EQ(g.origin.x, float((ref.tile % a.tileColumns()) * a.tile_width + a.gutter) + 0.5f);
        EXPECT_EQ(g.origin.y, float((ref.tile / a.tileColumns()) * a.tile_height + a.gutter) + 0.5f);
        EXPECT_EQ(g.node_scale, float(file.terms[k].surface_resolution - 1));
      }
  for (uint32_t v = 0; v < file.geometry.vertexCount(); ++v)
    EXPECT_EQ(t.view_refs[v].node_scale, (float(file.terms[0].view_resolution) - 1.0f) * 0.5f);
  const Atlas& diffuse = file.atlases[file.diffuse[0].atlas];
  EXPECT_EQ(t.diffuse_refs[0].node_scale, float(diffuse.tile_width - 2 * diffuse.gutter) - 1.0f);
}

TEST(SceneTables, PerTileScaleBiasWinsOverTheTerms) {
  const LfmFile file = toRgba8Atlases(makeWavyGrid());
  auto tables = buildSceneTables(file);
  ASSERT_TRUE(tables.isOk()) << tables.status().toString();
  const TileRef& ref = file.surfaceRef(1, 5, 2);
  const ScaleBias& sb = file.atlases[ref.atlas].tile_scale_bias[ref.tile];
  const gpu::GpuMapRef& g = tables.value().surface_refs[(size_t(1) * file.geometry.triangleCount() + 5) * 3 + 2];
  EXPECT_EQ(g.scale.x, sb.scale[0]);
  EXPECT_EQ(g.scale.z, sb.scale[2]);
  EXPECT_EQ(g.bias.y, sb.bias[1]);
}

// The last term exists on the first half of the triangles only: the others draw two terms, and
// the segments know it.
TEST(SceneTables, TriangleAndSegmentTermCounts) {
  const LfmFile file = makeWavyGrid();
  auto tables = buildSceneTables(file);
  ASSERT_TRUE(tables.isOk());
  const SceneTables& t = tables.value();
  for (uint32_t tri = 0; tri < t.triangles.size(); ++tri)
    EXPECT_EQ(t.triangles[tri].term_count, tri < t.triangles.size() / 2 ? 3u : 2u) << tri;
  ASSERT_EQ(t.segments.size(), 4u);
  EXPECT_EQ(t.segments[0].term_count, 3u);
  EXPECT_EQ(t.segments[3].term_count, 2u);
}

// Every corner with both maps is drawn by exactly one pair of its segment's list.
TEST(SceneTables, AtlasPairsCoverEveryCornerOnce) {
  const LfmFile file = makeWavyGrid();
  auto tables = buildSceneTables(file);
  ASSERT_TRUE(tables.isOk());
  const SceneTables& t = tables.value();
  const uint32_t triangles = file.geometry.triangleCount();
  size_t pairs = 0;
  for (uint32_t k = 0; k < t.term_count; ++k)
    for (size_t s = 0; s < t.segments.size(); ++s) {
      const std::vector<AtlasPair>& list = t.atlas_pairs[k][s];
      pairs += list.size();
      for (uint32_t tri = t.segments[s].first_triangle;
           tri < t.segments[s].first_triangle + t.segments[s].triangle_count; ++tri)
        for (uint32_t c = 0; c < 3; ++c) {
          const uint32_t sa = t.surface_refs[(size_t(k) * triangles + tri) * 3 + c].atlas;
          const uint32_t va =
              t.view_refs[size_t(k) * file.geometry.vertexCount() + file.geometry.indices[tri * 3 + c]].atlas;
          if (sa == LFM_NO_ATLAS || va == LFM_NO_ATLAS) continue;
          EXPECT_EQ(std::count(list.begin(), list.end(), AtlasPair{sa, va}), 1);
        }
    }
  EXPECT_GT(pairs, t.term_count * t.segments.size()) << "the test scene should need several pairs per draw list";
  const std::vector<AtlasPair> bound = boundAtlasPairs(t);
  EXPECT_EQ(bound.front(), (AtlasPair{file.diffuse[0].atlas, file.diffuse[0].atlas}));
}

std::vector<uint32_t> heldBy(const SceneTables& t, const DrawList& list) {
  return {t.draw_triangles.begin() + list.first, t.draw_triangles.begin() + list.first + list.count};
}

// A list's triangles in the converter's (ascending) order, whatever order the tables hold.
std::vector<uint32_t> ascending(std::vector<uint32_t> triangles) {
  std::sort(triangles.begin(), triangles.end());
  return triangles;
}

// Each term draw runs the vertex stage only for its triangles: exactly those of the segment with
// a corner in the draw's pair (ascending in the converter's order; the same set, reordered, in
// the clustered one). The diffuse lists partition the segment (unmapped triangles with the
// first), and the fused pass's lists are the segments.
class DrawListsTest : public ::testing::TestWithParam<TriangleOrder> {};

TEST_P(DrawListsTest, HoldExactlyTheTrianglesEachDrawCovers) {
  WavyGridOptions options;
  options.quads = 24;  // 1152 triangles: lists longer than a chunk, which clustering reorders
  const LfmFile file = makeWavyGrid(options);
  auto tables = buildSceneTables(file, GetParam());
  ASSERT_TRUE(tables.isOk());
  const SceneTables& t = tables.value();
  size_t reordered = 0;
  auto listed = [&](const DrawList& list) {
    const std::vector<uint32_t> held = heldBy(t, list);
    reordered += held != ascending(held);
    return GetParam() == TriangleOrder::Converter ? held : ascending(held);
  };
  const uint32_t triangles = file.geometry.triangleCount(), vertices = file.geometry.vertexCount();
  size_t shorter = 0;
  for (size_t s = 0; s < t.segments.size(); ++s) {
    const DrawSegment& seg = t.segments[s];
    std::vector<uint32_t> all(seg.triangle_count);
    for (uint32_t i = 0; i < seg.triangle_count; ++i) all[i] = seg.first_triangle + i;
    EXPECT_EQ(listed(t.segment_lists[s]), all);
    for (uint32_t k = 0; k < t.term_count; ++k) {
      ASSERT_EQ(t.term_lists[k][s].size(), t.atlas_pairs[k][s].size());
      for (size_t i = 0; i < t.atlas_pairs[k][s].size(); ++i) {
        std::vector<uint32_t> expected;
        for (uint32_t tri : all)
          for (uint32_t c = 0; c < 3; ++c) {
            const AtlasPair pair{t.surface_refs[(size_t(k) * triangles + tri) * 3 + c].atlas,
                                 t.view_refs[size_t(k) * vertices + file.geometry.indices[tri * 3 + c]].atlas};
            if (pair == t.atlas_pairs[k][s][i]) {
              expected.push_back(tri);
              break;
            }
          }
        EXPECT_EQ(listed(t.term_lists[k][s][i]), expected) << "term " << k << " segment " << s << " pair " << i;
        shorter += expected.size() < all.size();
      }
    }
    ASSERT_EQ(t.diffuse_lists[s].size(), std::max<size_t>(t.diffuse_atlases[s].size(), 1));
    std::vector<uint32_t> union_of_lists;
    for (size_t i = 0; i < t.diffuse_lists[s].size(); ++i)
      for (uint32_t tri : listed(t.diffuse_lists[s][i])) {
        const uint32_t atlas = t.diffuse_refs[tri].atlas;
        EXPECT_TRUE(atlas == t.diffuse_atlases[s][i] || (i == 0 && atlas == LFM_NO_ATLAS)) << tri;
        union_of_lists.push_back(tri);
      }
    std::sort(union_of_lists.begin(), union_of_lists.end());
    EXPECT_EQ(union_of_lists, all);
  }
  EXPECT_GT(shorter, 0u) << "the test scene should have draws that skip triangles";
  if (GetParam() == TriangleOrder::Converter) {
    EXPECT_EQ(reordered, 0u);
  } else {
    EXPECT_GT(reordered, 0u) << "clustering should reorder long lists";
  }
  ASSERT_EQ(t.atlas_texel_size.size(), file.atlases.size());
  EXPECT_EQ(t.atlas_texel_size[1].x, 1.0f / float(file.atlases[1].width));
  EXPECT_EQ(t.atlas_texel_size[1].y, 1.0f / float(file.atlases[1].height));
}

INSTANTIATE_TEST_SUITE_P(SceneTables, DrawListsTest,
                         ::testing::Values(TriangleOrder::Converter, TriangleOrder::Clustered));

// The culling chunks tile draw_triangles, each within one draw list (every list starts one) and
// at most kCullChunkTriangles long, and each chunk's box is exactly the bounds of the corners of
// its triangles (known answer from the file's positions): culling a chunk whose box is outside
// the view then drops only triangles outside it. In both orders.
class CullingChunksTest : public ::testing::TestWithParam<TriangleOrder> {};

TEST_P(CullingChunksTest, TileTheListsAndBoundTheirTriangles) {
  WavyGridOptions options;
  options.quads = 24;  // 1152 triangles: several chunks per segment
  const LfmFile file = makeWavyGrid(options);
  auto tables = buildSceneTables(file, GetParam());
  ASSERT_TRUE(tables.isOk());
  const SceneTables& t = tables.value();
  const std::vector<uint32_t>& first = t.chunk_first;
  ASSERT_GE(first.size(), 2u);
  const size_t chunks = first.size() - 1;
  ASSERT_GT(chunks, t.segments.size());
  ASSERT_EQ(t.chunk_bounds_min.size(), chunks);
  ASSERT_EQ(t.chunk_bounds_max.size(), chunks);
  EXPECT_EQ(first.front(), 0u);
  EXPECT_EQ(first.back(), t.draw_triangles.size());
  for (size_t c = 0; c < chunks; ++c) {
    EXPECT_LT(first[c], first[c + 1]) << c;
    EXPECT_LE(first[c + 1] - first[c], kCullChunkTriangles) << c;
  }
  std::vector<DrawList> lists = t.segment_lists;
  for (const auto& segment : t.diffuse_lists) lists.insert(lists.end(), segment.begin(), segment.end());
  for (const auto& term : t.term_lists)
    for (const auto& segment : term) lists.insert(lists.end(), segment.begin(), segment.end());
  for (const DrawList& list : lists) {
    if (list.count == 0) continue;
    EXPECT_TRUE(std::binary_search(first.begin(), first.end(), list.first)) << "a list starts inside a chunk";
    EXPECT_TRUE(std::binary_search(first.begin(), first.end(), list.first + list.count)) << "a chunk spans lists";
  }
  for (size_t c = 0; c < chunks; ++c) {
    float lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
    for (size_t i = first[c]; i < first[c + 1]; ++i)
      for (uint32_t corner = 0; corner < 3; ++corner)
        for (int a = 0; a < 3; ++a) {
          const float v = file.geometry.positions[file.geometry.indices[t.draw_triangles[i] * 3 + corner] * 3 + a];
          lo[a] = std::min(lo[a], v);
          hi[a] = std::max(hi[a], v);
        }
    EXPECT_EQ(t.chunk_bounds_min[c].x, lo[0]) << c;
    EXPECT_EQ(t.chunk_bounds_min[c].y, lo[1]) << c;
    EXPECT_EQ(t.chunk_bounds_min[c].z, lo[2]) << c;
    EXPECT_EQ(t.chunk_bounds_max[c].x, hi[0]) << c;
    EXPECT_EQ(t.chunk_bounds_max[c].y, hi[1]) << c;
    EXPECT_EQ(t.chunk_bounds_max[c].z, hi[2]) << c;
  }
}

INSTANTIATE_TEST_SUITE_P(SceneTables, CullingChunksTest,
                         ::testing::Values(TriangleOrder::Converter, TriangleOrder::Clustered));

// Each term's view_parameterisation becomes its bit of reflected_terms; the normals the vertex
// stage reflects the view direction about are tabled only for a file with a reflected term (the
// View shaders never read them).
TEST(SceneTables, ReflectedTermsAndVertexNormals) {
  LfmFile file = makeWavyGrid();
  ASSERT_EQ(file.terms.size(), 3u);
  auto tables = buildSceneTables(file);
  ASSERT_TRUE(tables.isOk()) << tables.status().toString();
  EXPECT_EQ(tables.value().reflected_terms, 0u);
  EXPECT_TRUE(tables.value().normals.empty());
  file.terms[0].view_parameterisation = ViewParameterisation::ReflectedAboutNormal;
  file.terms[2].view_parameterisation = ViewParameterisation::ReflectedAboutNormal;
  tables = buildSceneTables(file);
  ASSERT_TRUE(tables.isOk()) << tables.status().toString();
  EXPECT_EQ(tables.value().reflected_terms, 0b101u);
  ASSERT_EQ(tables.value().normals.size(), file.frames.size());
  for (size_t v = 0; v < file.frames.size(); ++v) {
    const gpu::vec4& n = tables.value().normals[v];
    EXPECT_EQ(n.x, file.frames[v].normal.x);
    EXPECT_EQ(n.y, file.frames[v].normal.y);
    EXPECT_EQ(n.z, file.frames[v].normal.z);
  }
}

TEST(SceneTables, RejectsAFileTheValidatorRejects) {
  LfmFile file = makeWavyGrid();
  file.frames.pop_back();
  auto tables = buildSceneTables(file);
  ASSERT_FALSE(tables.isOk());
  EXPECT_EQ(tables.status().code(), StatusCode::InvalidData);
}

// The shaders look view maps up as XY maps only; other projections are refused, whatever the
// parameterisation.
TEST(SceneTables, RefusesViewMappingsTheShadersDoNotEvaluate) {
  LfmFile file = makeWavyGrid();
  ASSERT_GE(file.terms.size(), 2u);
  file.terms[1].view_parameterisation = ViewParameterisation::ReflectedAboutNormal;
  file.terms[1].view_projection = ViewProjection::HemiOctahedral;
  auto tables = buildSceneTables(file);
  ASSERT_FALSE(tables.isOk());
  EXPECT_EQ(tables.status().code(), StatusCode::Unsupported);
  const std::string of = " of " + std::to_string(file.terms.size()) + " has ";
  EXPECT_NE(tables.status().message().find("term 2" + of + "view_projection 1"), std::string::npos)
      << tables.status().message();

  file = makeWavyGrid();
  file.terms[0].view_projection = ViewProjection::Concentric;
  tables = buildSceneTables(file);
  ASSERT_FALSE(tables.isOk());
  EXPECT_EQ(tables.status().code(), StatusCode::Unsupported);
  EXPECT_NE(tables.status().message().find("term 1" + of + "view_projection 2"), std::string::npos)
      << tables.status().message();
}

TEST(SceneTables, RejectsTilesTooSmallForTheTermsMaps) {
  LfmFile file = makeWavyGrid();
  file.terms[0].surface_resolution += 4;  // the tiles were packed for the old S
  auto tables = buildSceneTables(file);
  ASSERT_FALSE(tables.isOk());
  EXPECT_EQ(tables.status().code(), StatusCode::InvalidData);
}

}  // namespace
}  // namespace lfm::renderer
