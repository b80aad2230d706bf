// Packing per segment and with BC1 alignment, reading maps back from atlases, the compression
// error measure, map VQ and the compression stage end to end.
#include "offline/compress/compress_maps.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <set>

#include "lfmformat/validate.h"
#include "offline/compress/map_atlas.h"
#include "offline/compress/map_error.h"
#include "offline/compress/map_quantization.h"
#include "offline/decode/reference_decoder.h"
#include "offline/map_test_maps.h"

namespace lfm {
namespace {

// Two grids side by side that share no vertex, so each can be a segment of its own.
Geometry twoGrids() {
  Geometry a = gridMesh(3, 2), b = gridMesh(2, 2);
  const uint32_t offset = a.vertexCount();
  for (size_t i = 0; i < b.positions.size(); i += 3) {
    a.positions.insert(a.positions.end(), {b.positions[i] + 10, b.positions[i + 1], b.positions[i + 2]});
  }
  for (const uint32_t index : b.indices) a.indices.push_back(index + offset);
  return a;
}

std::vector<Segment> twoGridSegments() {
  Segment first, second;
  first.first_triangle = 0;
  first.triangle_count = 12;
  second.first_triangle = 12;
  second.triangle_count = 8;
  return {first, second};
}

LfmFile packOrFail(const Geometry& g, const LightFieldMaps& m, const AtlasOptions& options) {
  Result<LfmFile> packed = packLightFieldMaps(g, axisFrames(g), m, options);
  EXPECT_TRUE(packed.isOk()) << packed.status().toString();
  return packed.isOk() ? std::move(packed).value() : LfmFile{};
}

TEST(MapAtlas, PerSegmentAtlasesServeOneSegmentEach) {
  const Geometry g = twoGrids();
  const LightFieldMaps m = randomMaps(g, 4, 6, 2, 3);
  AtlasOptions options;
  options.segments = twoGridSegments();
  options.atlases_per_segment = true;
  const LfmFile f = packOrFail(g, m, options);
  ASSERT_EQ(f.segments.size(), 2u);
  // diffuse ×2 segments, then per term (surface, view) ×2 segments.
  EXPECT_EQ(f.atlases.size(), 2u + 2u * 4u);
  auto segmentOf = [](uint32_t triangle) { return triangle < 12 ? 0 : 1; };
  std::vector<std::set<int>> users(f.atlases.size());
  for (uint32_t t = 0; t < g.triangleCount(); ++t) {
    users[f.diffuse[t].atlas].insert(segmentOf(t));
    for (uint32_t k = 0; k < 2; ++k)
      for (uint32_t c = 0; c < 3; ++c) {
        users[f.surfaceRef(k, t, c).atlas].insert(segmentOf(t));
        users[f.viewRef(k, g.indices[t * 3 + c]).atlas].insert(segmentOf(t));
      }
  }
  for (size_t a = 0; a < users.size(); ++a) EXPECT_EQ(users[a].size(), 1u) << "atlas " << a;
  // Bounds are the segment's own.
  EXPECT_EQ(f.segments[1].bounds_min.x, 10.0f);
  EXPECT_EQ(f.segments[0].bounds_max.x, 3.0f);
}

TEST(MapAtlas, PerSegmentAtlasesRejectSharedVerticesAndBadRanges) {
  const Geometry g = gridMesh(3, 2);  // one connected grid: splitting it shares vertices
  const LightFieldMaps m = randomMaps(g, 4, 6, 1, 3);
  AtlasOptions options;
  Segment a, b;
  a.triangle_count = 6;
  b.first_triangle = 6;
  b.triangle_count = 6;
  options.segments = {a, b};
  options.atlases_per_segment = true;
  Result<LfmFile> packed = packLightFieldMaps(g, axisFrames(g), m, options);
  ASSERT_FALSE(packed.isOk());
  EXPECT_NE(packed.status().message().find("border vertices duplicated"), std::string::npos)
      << packed.status().message();
  options.atlases_per_segment = false;  // shared atlases: sharing a vertex is fine
  EXPECT_TRUE(packLightFieldMaps(g, axisFrames(g), m, options).isOk());
  options.segments[1].first_triangle = 5;
  packed = packLightFieldMaps(g, axisFrames(g), m, options);
  ASSERT_FALSE(packed.isOk());
  EXPECT_NE(packed.status().message().find("expected to start at 6"), std::string::npos) << packed.status().message();
}

TEST(MapAtlas, Bc1AlignmentGrowsTheGutterToWholeBlocks) {
  const Geometry g = gridMesh(2, 2);
  AtlasOptions options;
  options.tile_alignment = 4;
  const LfmFile f = packOrFail(g, randomMaps(g, 6, 8, 1, 4), options);
  for (const Atlas& a : f.atlases) {
    EXPECT_EQ(a.tile_width % 4, 0u);
    EXPECT_EQ(a.width % 4, 0u);
    EXPECT_EQ(a.height % 4, 0u);
    // S = 6 → 6 + 2·1 = 8; N = 8 → 8 + 2·2 = 12.
    EXPECT_EQ(a.gutter, a.usage == AtlasUsage::View ? 2u : 1u);
  }
  Result<LfmFile> odd = packLightFieldMaps(g, axisFrames(g), randomMaps(g, 5, 8, 1, 4), options);
  ASSERT_FALSE(odd.isOk());
  EXPECT_NE(odd.status().message().find("even map resolutions"), std::string::npos) << odd.status().message();
}

TEST(MapError, UncompressedMapsReadBackExactly) {
  const Geometry g = twoGrids();
  const LightFieldMaps m = randomMaps(g, 5, 4, 3, 5);
  AtlasOptions options;
  options.segments = twoGridSegments();
  options.atlases_per_segment = true;
  const LfmFile f = packOrFail(g, m, options);
  Result<LightFieldMaps> read = readLightFieldMaps(f);
  ASSERT_TRUE(read.isOk()) << read.status().toString();
  const MapDifference d = compareMaps(g, m, read.value(), 2);
  // Random values are fp16-exact and RGBA16F stores them unchanged: nothing may differ.
  EXPECT_EQ(d.term_energy, 0.0);
  EXPECT_EQ(d.diffuse_energy, 0.0);
  EXPECT_EQ(d.entries, double(g.indices.size()) * surfaceNodeCount(5) * 16 * 3);
}

// ‖Σ_k u_k v_kᵀ − Σ_k u'_k v'_kᵀ‖² summed over vertices, by forming every matrix.
double denseTermEnergy(const Geometry& g, const LightFieldMaps& a, const LightFieldMaps& b) {
  const int nodes = surfaceNodeCount(a.surface_resolution), n2 = a.view_resolution * a.view_resolution;
  const uint32_t triangles = g.triangleCount(), vertices = g.vertexCount();
  auto value = [&](const LightFieldMaps& m, int k, uint32_t corner, uint32_t vertex, int p, int q, int c) {
    const int32_t s = m.surface_map[size_t(k) * triangles * 3 + corner], v = m.view_map[size_t(k) * vertices + vertex];
    if (s < 0 || v < 0) return 0.0;
    return double(m.surface_texels[(size_t(s) * nodes + p) * 3 + c]) * m.view_texels[(size_t(v) * n2 + q) * 3 + c];
  };
  double energy = 0;
  for (uint32_t corner = 0; corner < g.indices.size(); ++corner) {
    const uint32_t vertex = g.indices[corner];
    for (int p = 0; p < nodes; ++p)
      for (int q = 0; q < n2; ++q)
        for (int c = 0; c < 3; ++c) {
          double diff = 0;
          for (int k = 0; k < a.term_count; ++k)
            diff += value(a, k, corner, vertex, p, q, c) - value(b, k, corner, vertex, p, q, c);
          energy += diff * diff;
        }
  }
  return energy;
}

TEST(MapError, TermEnergyMatchesTheDenseMatricesWithMissingMaps) {
  const Geometry g = gridMesh(2, 2);
  const LightFieldMaps a = randomMaps(g, 3, 3, 2, 6);
  LightFieldMaps b = randomMaps(g, 3, 3, 2, 7);
  b.surface_map[4] = -1;  // a corner without a map in one term
  b.view_map[2] = -1;     // a vertex without a view map
  const MapDifference d = compareMaps(g, a, b, 1);
  const double dense = denseTermEnergy(g, a, b);
  EXPECT_NEAR(d.term_energy, dense, 1e-9 * dense);
  // Near-equal maps: cancellation in the Gram form must still give the small difference.
  LightFieldMaps c = a;
  c.view_texels[0] += 1.0f / 1024;
  const double small_dense = denseTermEnergy(g, a, c);
  EXPECT_NEAR(compareMaps(g, a, c, 2).term_energy, small_dense, 1e-6 * small_dense + 1e-12);
}

TEST(MapQuantization, RatioSetsTheCodebookSizes) {
  const Geometry g = gridMesh(6, 5);  // 60 triangles, 42 vertices
  const LightFieldMaps m = randomMaps(g, 4, 4, 2, 8);
  MapVqOptions options;
  options.target_rms = 0;
  options.ratio = 8;
  MapVqReport report;
  Result<LightFieldMaps> q = quantizeMaps(m, g.triangleCount(), g.vertexCount(), options, &report);
  ASSERT_TRUE(q.isOk()) << q.status().toString();
  ASSERT_EQ(report.groups.size(), 5u);         // diffuse; surface, view × 2 terms
  EXPECT_EQ(report.groups[0].codewords, 8u);   // ⌈60 / 8⌉
  EXPECT_EQ(report.groups[1].codewords, 23u);  // ⌈180 / 8⌉
  EXPECT_EQ(report.groups[2].codewords, 6u);   // ⌈42 / 8⌉
  // The pools are the codebooks, and every reference is in range.
  const size_t surface_dim = size_t(surfaceNodeCount(4)) * 3;
  EXPECT_EQ(q.value().diffuse.size(), 8 * surface_dim);
  EXPECT_EQ(q.value().surface_texels.size(), 2 * 23 * surface_dim);
  for (const int32_t id : q.value().surface_map) EXPECT_TRUE(id >= 0 && id < 46);
  for (const int32_t id : q.value().diffuse_map) EXPECT_TRUE(id >= 0 && id < 8);
}

TEST(MapQuantization, WeakerTermsGetSmallerCodebooksAtOneDistortion) {
  const Geometry g = gridMesh(8, 8);
  LightFieldMaps m = randomMaps(g, 3, 4, 2, 9);
  // Term 2 carries a tenth of term 1's amplitude in both factors: a hundredth of its radiance.
  const size_t surface_half = m.surface_texels.size() / 2, view_half = m.view_texels.size() / 2;
  for (size_t i = surface_half; i < m.surface_texels.size(); ++i) m.surface_texels[i] *= 0.1f;
  for (size_t i = view_half; i < m.view_texels.size(); ++i) m.view_texels[i] *= 0.1f;
  MapVqOptions options;
  options.target_rms = 0.5;
  MapVqReport report;
  ASSERT_TRUE(quantizeMaps(m, g.triangleCount(), g.vertexCount(), options, &report).isOk());
  ASSERT_EQ(report.groups.size(), 5u);
  EXPECT_LT(report.groups[3].codewords, report.groups[1].codewords) << "surface 2 vs surface 1";
  EXPECT_LT(report.groups[4].codewords, report.groups[2].codewords) << "view 2 vs view 1";
  for (const MapVqGroup& group : report.groups) EXPECT_LE(group.weighted_rms, options.target_rms * 1.05) << group.name;
}

// A price search reuses runs through MapVqOptions::run_cache: every price must give what a run
// without the cache gives, bit for bit, and some prices must have reused a run.
TEST(MapQuantization, KeptRunsGiveWhatFreshRunsGive) {
  const Geometry g = gridMesh(12, 10);
  const LightFieldMaps m = randomMaps(g, 4, 4, 2, 11);
  const std::vector<double> weights(g.vertexCount(), 1.0);
  MapVqOptions options;
  options.vertex_weight = &weights;
  options.indices = &g.indices;
  options.max_codewords = 48;  // below the maps of every group but view 2: some runs end capped
  options.threads = 2;
  VqRunCache cache;
  int reused = 0;
  for (double price : {1e4, 1e3, 300.0, 100.0, 60.0, 30.0, 20.0, 10.0, 3.0, 1.0}) {
    SCOPED_TRACE("price " + std::to_string(price));
    options.price = price;
    options.run_cache = nullptr;
    MapVqReport fresh_report, kept_report;
    Result<LightFieldMaps> fresh = quantizeMaps(m, g.triangleCount(), g.vertexCount(), options, &fresh_report);
    options.run_cache = &cache;
    Result<LightFieldMaps> kept = quantizeMaps(m, g.triangleCount(), g.vertexCount(), options, &kept_report);
    ASSERT_TRUE(fresh.isOk() && kept.isOk());
    EXPECT_EQ(fresh.value().diffuse, kept.value().diffuse);
    EXPECT_EQ(fresh.value().surface_texels, kept.value().surface_texels);
    EXPECT_EQ(fresh.value().view_texels, kept.value().view_texels);
    EXPECT_EQ(fresh.value().diffuse_map, kept.value().diffuse_map);
    EXPECT_EQ(fresh.value().surface_map, kept.value().surface_map);
    EXPECT_EQ(fresh.value().view_map, kept.value().view_map);
    ASSERT_EQ(fresh_report.groups.size(), kept_report.groups.size());
    for (size_t i = 0; i < kept_report.groups.size(); ++i) {
      EXPECT_EQ(fresh_report.groups[i].choice, kept_report.groups[i].choice);
      EXPECT_EQ(fresh_report.groups[i].weighted_energy, kept_report.groups[i].weighted_energy);
      EXPECT_FALSE(fresh_report.groups[i].reused);
      reused += kept_report.groups[i].reused;
    }
  }
  EXPECT_GT(reused, 0);
}

TEST(MapQuantization, IdenticalMapsNeedOneCodeVector) {
  const Geometry g = gridMesh(4, 4);
  LightFieldMaps m = randomMaps(g, 3, 4, 1, 10);
  const size_t dim = size_t(surfaceNodeCount(3)) * 3;
  for (size_t i = dim; i < m.diffuse.size(); ++i) m.diffuse[i] = m.diffuse[i % dim];
  MapVqReport report;
  Result<LightFieldMaps> q = quantizeMaps(m, g.triangleCount(), g.vertexCount(), MapVqOptions{}, &report);
  ASSERT_TRUE(q.isOk()) << q.status().toString();
  EXPECT_EQ(report.groups[0].codewords, 1u);
  EXPECT_EQ(report.groups[0].rms, 0.0);
  MapVqOptions none;
  none.target_rms = 0;
  EXPECT_FALSE(quantizeMaps(m, g.triangleCount(), g.vertexCount(), none, nullptr).isOk());
}

TEST(CompressMaps, BuildsEveryConfigurationAndWritesTheAskedOneFirst) {
  const Geometry g = gridMesh(10, 8);
  const LightFieldMaps m = randomMaps(g, 6, 8, 2, 11);
  CompressionOptions options;
  options.compare = true;
  options.max_atlas_size = 64;  // a small budget: several segments
  options.vq_options.target_rms = 0.3;
  CompressionReport report;
  Result<LfmFile> file = compressLightFieldMaps(g, axisFrames(g), m, options, &report);
  ASSERT_TRUE(file.isOk()) << file.status().toString();
  EXPECT_TRUE(validateModel(file.value()).isOk());
  ASSERT_EQ(report.configs.size(), 4u);
  EXPECT_EQ(report.configs[0].name, "VQ+BC1");
  EXPECT_GT(report.segments, 1u);
  EXPECT_EQ(file.value().segments.size(), report.segments);
  for (const Atlas& a : file.value().atlases) {
    EXPECT_EQ(a.format, TexelFormat::Bc1Rgb);
    EXPECT_EQ(a.tile_scale_bias.size(), a.tile_count);
  }
  for (const CompressionConfig& c : report.configs) {
    if (!c.vq && !c.bc1) {
      EXPECT_EQ(c.compression_energy, 0.0);  // RGBA16F keeps fp16 maps exactly
    } else {
      EXPECT_GT(c.compression_energy, 0.0) << c.name;
    }
    // Independent uniform noise in [−2, 2] is BC1's worst case (about 16 dB, bc1_encode_test);
    // here the figure only has to be reported and sane. BC1's accuracy is tested there.
    if (c.bc1) {
      EXPECT_GT(c.bc1_median_psnr_db, 12.0) << c.name;
      EXPECT_LT(c.bc1_median_psnr_db, 40.0) << c.name;
    }
  }
  auto config = [&](const char* name) {
    return *std::find_if(report.configs.begin(), report.configs.end(),
                         [&](const CompressionConfig& c) { return c.name == name; });
  };
  EXPECT_LT(config("VQ+BC1").atlas_bytes, config("VQ").atlas_bytes);
  EXPECT_LT(config("BC1").atlas_bytes, config("maps").atlas_bytes);
  EXPECT_LT(config("VQ").map_texel_bytes, config("maps").map_texel_bytes);
}

// Segmentation reorders triangles and copies border vertices; the uncompressed result must decode
// to exactly what the unsegmented maps decode to, triangle for triangle (matched by position).
TEST(CompressMaps, SegmentedMapsDecodeLikeTheUnsegmentedOnes) {
  const Geometry g = gridMesh(10, 8);
  const LightFieldMaps m = randomMaps(g, 4, 6, 2, 12);
  CompressionOptions options;
  options.vq = options.bc1 = false;
  options.max_atlas_size = 24;  // 4 view tiles (8²) per atlas: segments of at most 4 vertices
  CompressionReport report;
  Result<LfmFile> segmented = compressLightFieldMaps(g, axisFrames(g), m, options, &report);
  ASSERT_TRUE(segmented.isOk()) << segmented.status().toString();
  ASSERT_GT(report.segments, 10u);
  EXPECT_GT(segmented.value().geometry.vertexCount(), g.vertexCount());  // border copies
  Result<LfmFile> whole = packLightFieldMaps(g, axisFrames(g), m);
  ASSERT_TRUE(whole.isOk()) << whole.status().toString();
  Result<ReferenceDecoder> a = ReferenceDecoder::create(whole.value());
  Result<ReferenceDecoder> b = ReferenceDecoder::create(segmented.value());
  ASSERT_TRUE(a.isOk() && b.isOk());
  auto key = [](const Geometry& geometry, uint32_t t) {
    std::array<float, 9> k;
    for (size_t i = 0; i < 9; ++i) k[i] = geometry.positions[size_t(geometry.indices[t * 3 + i / 3]) * 3 + i % 3];
    return k;
  };
  std::map<std::array<float, 9>, uint32_t> original;
  for (uint32_t t = 0; t < g.triangleCount(); ++t) original[key(g, t)] = t;
  const Geometry& sg = segmented.value().geometry;
  ASSERT_EQ(sg.triangleCount(), g.triangleCount());
  for (uint32_t t = 0; t < sg.triangleCount(); ++t) {
    auto it = original.find(key(sg, t));
    ASSERT_NE(it, original.end()) << "triangle " << t << " has no source";
    for (const Vec3& eye : {Vec3{0.3f, 0.2f, 2}, Vec3{-2, 5, 1}})
      for (const auto& [b1, b2] : {std::pair{0.2f, 0.3f}, std::pair{0.0f, 1.0f}, std::pair{0.5f, 0.5f}}) {
        const Rgb want = a.value().evaluate(it->second, b1, b2, eye, 2);
        const Rgb got = b.value().evaluate(t, b1, b2, eye, 2);
        // Same texels, but at other atlas positions: the texel coordinates round differently
        // (an ulp of a coordinate near 100 is 8e-6 texel), so bilinear weights differ by ~1e-5
        // and the sum of 6 products of values ≤ 2 by ≤ 1e-4. A wrong map would differ by ~1.
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(got[c], want[c], 1e-4f) << "triangle " << t << " channel " << c;
      }
  }
}

}  // namespace
}  // namespace lfm
