// compressLightFieldMaps' rate–distortion mode (CompressionOptions::rate) and the RGBA8 atlases
// it may choose: budgets met, bytes never over the limit, forms chosen by price.

#include <gtest/gtest.h>

#include <cmath>

#include "lfmformat/validate.h"
#include "lfmformat/writer.h"
#include "map_test_maps.h"
#include "offline/compress/compress_maps.h"
#include "offline/compress/map_atlas.h"
#include "offline/compress/map_error.h"
#include "offline/compress/rgba8_encode.h"

namespace lfm {
namespace {

// Maps with structure VQ can use: 4 distinct view maps and 6 surface maps, plus small noise,
// so that the error falls with codebook size and no form is free.
LightFieldMaps clusteredMaps(const Geometry& g, int s, int n, int k, uint64_t seed) {
  LightFieldMaps m = randomMaps(g, s, n, k, seed);
  SplitMix rng{seed + 1};
  const size_t nodes = size_t(surfaceNodeCount(s)) * 3, view = size_t(n) * n * 3;
  for (size_t i = 0; i < m.surface_texels.size(); ++i)
    m.surface_texels[i] = roundHalf(m.surface_texels[(i / nodes) % 6 * nodes + i % nodes] + rng.uniform(-0.05f, 0.05f));
  for (size_t i = 0; i < m.view_texels.size(); ++i)
    m.view_texels[i] = roundHalf(m.view_texels[(i / view) % 4 * view + i % view] + rng.uniform(-0.05f, 0.05f));
  return m;
}

struct RateRun {
  Result<LfmFile> file = invalidArgument("not run");
  CompressionReport report;
  double entries = 0;
};

RateRun runAtBudget(const Geometry& g, const LightFieldMaps& m, double mse, uint64_t max_bytes,
                    const std::vector<double>& weights) {
  RateRun run;
  const MapDifference none = compareMaps(g, m, m, 1);
  run.entries = none.entries;
  CompressionOptions options;
  options.bc1_quality = Bc1Quality::StbDxt;
  options.threads = 1;
  options.rate.energy_budget = mse * none.entries;
  options.rate.max_bytes = max_bytes;
  options.rate.vertex_weight = &weights;
  options.rate.entries = none.entries;
  run.file = compressLightFieldMaps(g, axisFrames(g), m, options, &run.report);
  return run;
}

TEST(RateDistortion, MeetsTheBudgetAndTighterBudgetsCostMoreBytes) {
  const Geometry g = gridMesh(8, 6);
  const LightFieldMaps m = clusteredMaps(g, 6, 8, 2, 5);
  const std::vector<double> weights(g.vertexCount(), 1.0);
  uint64_t previous_bytes = 0, first_bytes = 0;
  for (const double mse : {1e-1, 1e-2, 1e-3}) {
    RateRun run = runAtBudget(g, m, mse, 0, weights);
    ASSERT_TRUE(run.file.isOk()) << run.file.status().toString();
    EXPECT_TRUE(validateModel(run.file.value()).isOk());
    ASSERT_GE(run.report.chosen_point, 0);
    const RatePoint& chosen = run.report.rate_points[size_t(run.report.chosen_point)];
    EXPECT_TRUE(chosen.meets_quality) << mse;
    // The reported energy is what the written file decodes to.
    Result<LightFieldMaps> back = readLightFieldMaps(run.file.value());
    ASSERT_TRUE(back.isOk());
    const MapDifference d = compareMaps(g, m, back.value(), 1);
    EXPECT_NEAR(d.term_energy + d.diffuse_energy, chosen.added_energy, 1e-9 * run.entries + 1e-6 * chosen.added_energy);
    EXPECT_LE(chosen.added_energy, mse * run.entries);
    EXPECT_EQ(serializeLfm(run.file.value()).value().size(), chosen.file_bytes);
    EXPECT_GE(chosen.file_bytes, previous_bytes) << "a tighter budget must not be cheaper";
    previous_bytes = chosen.file_bytes;
    if (!first_bytes) first_bytes = chosen.file_bytes;
    EXPECT_EQ(run.report.forms.size(), 5u);  // diffuse, surface/view × 2
  }
  EXPECT_GT(previous_bytes, first_bytes) << "100× less error must cost bytes";
}

TEST(RateDistortion, TheByteLimitWinsAndIsNeverExceeded) {
  const Geometry g = gridMesh(8, 6);
  const LightFieldMaps m = clusteredMaps(g, 6, 8, 2, 7);
  const std::vector<double> weights(g.vertexCount(), 1.0);
  RateRun exact = runAtBudget(g, m, 1e-6, 0, weights);
  ASSERT_TRUE(exact.file.isOk());
  const uint64_t full = exact.report.rate_points[size_t(exact.report.chosen_point)].file_bytes;
  const uint64_t limit = full / 3;
  RateRun run = runAtBudget(g, m, 1e-6, limit, weights);
  ASSERT_TRUE(run.file.isOk()) << run.file.status().toString();
  const RatePoint& chosen = run.report.rate_points[size_t(run.report.chosen_point)];
  EXPECT_TRUE(chosen.within_bytes);
  EXPECT_LE(chosen.file_bytes, limit);
  EXPECT_LE(serializeLfm(run.file.value()).value().size(), limit);
  EXPECT_FALSE(chosen.meets_quality);  // 1e-6 is out of reach at a third of the bytes
}

TEST(RateDistortion, WeightsMoveBytesToWhereErrorCounts) {
  // The same maps; weighting every vertex 100× makes each unit of map error cost 100× more,
  // which must buy a file at least as large.
  const Geometry g = gridMesh(8, 6);
  const LightFieldMaps m = clusteredMaps(g, 6, 8, 2, 9);
  RateRun light = runAtBudget(g, m, 1e-2, 0, std::vector<double>(g.vertexCount(), 1.0));
  RateRun heavy = runAtBudget(g, m, 1e-2, 0, std::vector<double>(g.vertexCount(), 100.0));
  ASSERT_TRUE(light.file.isOk() && heavy.file.isOk());
  EXPECT_GT(heavy.report.rate_points[size_t(heavy.report.chosen_point)].file_bytes,
            light.report.rate_points[size_t(light.report.chosen_point)].file_bytes);
}

TEST(RateDistortion, RefusesAMissingWeightTable) {
  const Geometry g = gridMesh(2, 2);
  const LightFieldMaps m = randomMaps(g, 6, 8, 1, 3);
  CompressionOptions options;
  options.rate.energy_budget = 1;
  EXPECT_FALSE(compressLightFieldMaps(g, axisFrames(g), m, options, nullptr).isOk());
}

TEST(Rgba8Atlas, DecodesWithinHalfAStepOfEachTilesRange) {
  const Geometry g = gridMesh(3, 2);
  const LightFieldMaps m = randomMaps(g, 6, 8, 1, 13);
  AtlasOptions options;
  options.tile_alignment = 4;
  Result<LfmFile> file = packLightFieldMaps(g, axisFrames(g), m, options);
  ASSERT_TRUE(file.isOk());
  for (const Atlas& atlas : file.value().atlases) {
    Result<Atlas> r8 = compressAtlasRgba8(atlas, ScaleBias{});
    ASSERT_TRUE(r8.isOk()) << r8.status().toString();
    EXPECT_EQ(r8.value().format, TexelFormat::Rgba8);
    ASSERT_EQ(r8.value().tile_scale_bias.size(), atlas.tile_count);
    Result<std::vector<double>> errors = tileSquaredErrors(atlas, r8.value(), ScaleBias{});
    ASSERT_TRUE(errors.isOk());
    for (uint32_t t = 0; t < atlas.tile_count; ++t) {
      // Rounding to 256 steps of the tile's range: each texel within half a step, per channel.
      double worst_step = 0;
      for (int c = 0; c < 3; ++c) worst_step = std::max(worst_step, double(r8.value().tile_scale_bias[t].scale[c]) / 255);
      const double texels = double(atlas.tile_width) * atlas.tile_height * 3;
      EXPECT_LE(errors.value()[t], texels * 0.25 * worst_step * worst_step * (1 + 1e-5)) << t;
    }
  }
}

TEST(Rgba8Atlas, ConstantTilesAreExactAndBadAtlasesRefused) {
  Atlas atlas;
  atlas.usage = AtlasUsage::Diffuse;
  atlas.format = TexelFormat::Rgba8;
  atlas.width = atlas.height = 8;
  atlas.tile_width = atlas.tile_height = 4;
  atlas.tile_count = 4;
  atlas.texels.assign(texelBytes(TexelFormat::Rgba8, 8, 8), 77);
  Result<Atlas> r8 = compressAtlasRgba8(atlas, ScaleBias{});
  ASSERT_TRUE(r8.isOk());
  Result<std::vector<double>> errors = tileSquaredErrors(atlas, r8.value(), ScaleBias{});
  ASSERT_TRUE(errors.isOk());
  for (const double e : errors.value()) EXPECT_EQ(e, 0.0);
  EXPECT_EQ(r8.value().tile_scale_bias[0].scale[0], 0.0f);
  atlas.tile_count = 5;  // more tiles than the grid holds
  EXPECT_FALSE(compressAtlasRgba8(atlas, ScaleBias{}).isOk());
  atlas.tile_count = 4;
  atlas.texels.pop_back();
  EXPECT_FALSE(compressAtlasRgba8(atlas, ScaleBias{}).isOk());
}

}  // namespace
}  // namespace lfm
