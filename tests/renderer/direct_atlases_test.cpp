#include "renderer/direct_atlases.h"

#include <gtest/gtest.h>

#include <set>

#include "renderer/render_test_scenes.h"

namespace lfm::renderer {
namespace {

using render_testing::makeWavyGrid;
using render_testing::WavyGridOptions;

// Atlases large enough that each term's surface maps share one atlas and its view maps another.
LfmFile oneAtlasPerTermAndKind() {
  WavyGridOptions options;
  options.max_atlas_size = 1024;
  return makeWavyGrid(options);
}

SceneTables tablesOf(const LfmFile& file) {
  auto tables = buildSceneTables(file);
  EXPECT_TRUE(tables.isOk()) << tables.status().toString();
  return tables.isOk() ? std::move(tables).value() : SceneTables{};
}

TEST(DirectAtlases, EachSlotHoldsTheOneAtlasItsMapsUse) {
  const SceneTables t = tablesOf(oneAtlasPerTermAndKind());
  ASSERT_EQ(t.term_count, 3u);
  const auto slots = directAtlasSlots(t);
  ASSERT_TRUE(slots.has_value());
  ASSERT_EQ(slots->size(), size_t(LFM_DIRECT_SLOTS));
  for (const gpu::GpuMapRef& ref : t.diffuse_refs)
    EXPECT_TRUE(ref.atlas == LFM_NO_ATLAS || ref.atlas == (*slots)[0]) << ref.atlas;
  const size_t surface_per_term = t.triangles.size() * 3, view_per_term = t.vertices.size();
  for (uint32_t k = 0; k < t.term_count; ++k) {
    // Every term has maps here, so its two slots must be filled, and by different atlases.
    EXPECT_NE((*slots)[1 + 2 * k], LFM_NO_ATLAS) << "term " << k;
    EXPECT_NE((*slots)[2 + 2 * k], LFM_NO_ATLAS) << "term " << k;
    EXPECT_NE((*slots)[1 + 2 * k], (*slots)[2 + 2 * k]) << "term " << k;
    for (size_t i = 0; i < surface_per_term; ++i) {
      const uint32_t atlas = t.surface_refs[k * surface_per_term + i].atlas;
      EXPECT_TRUE(atlas == LFM_NO_ATLAS || atlas == (*slots)[1 + 2 * k]) << "term " << k << " corner " << i;
    }
    for (size_t i = 0; i < view_per_term; ++i) {
      const uint32_t atlas = t.view_refs[k * view_per_term + i].atlas;
      EXPECT_TRUE(atlas == LFM_NO_ATLAS || atlas == (*slots)[2 + 2 * k]) << "term " << k << " vertex " << i;
    }
  }
  for (uint32_t s = 1 + 2 * t.term_count; s < LFM_DIRECT_SLOTS; ++s) EXPECT_EQ((*slots)[s], LFM_NO_ATLAS) << s;
}

TEST(DirectAtlases, ATermSpreadOverSeveralAtlasesTakesTheSwitchPath) {
  const LfmFile file = makeWavyGrid();  // 64-texel atlases: terms span several
  const SceneTables t = tablesOf(file);
  std::set<uint32_t> first_term_surface_atlases;
  for (size_t i = 0; i < t.triangles.size() * 3; ++i)
    if (t.surface_refs[i].atlas != LFM_NO_ATLAS) first_term_surface_atlases.insert(t.surface_refs[i].atlas);
  ASSERT_GT(first_term_surface_atlases.size(), 1u) << "the scene should spread term 0 over several atlases";
  EXPECT_FALSE(directAtlasSlots(t).has_value());
}

TEST(DirectAtlases, ASecondDiffuseAtlasTakesTheSwitchPath) {
  SceneTables t = tablesOf(oneAtlasPerTermAndKind());
  ASSERT_TRUE(directAtlasSlots(t).has_value());
  ASSERT_GE(t.diffuse_refs.size(), 2u);
  t.diffuse_refs.back().atlas = t.diffuse_refs.front().atlas + 1;
  EXPECT_FALSE(directAtlasSlots(t).has_value());
}

TEST(DirectAtlases, MoreTermsThanSlotsTakesTheSwitchPath) {
  WavyGridOptions options;
  options.max_atlas_size = 1024;
  options.terms = LFM_DIRECT_MAX_TERMS + 1;
  const SceneTables t = tablesOf(makeWavyGrid(options));
  ASSERT_EQ(t.term_count, uint32_t(LFM_DIRECT_MAX_TERMS + 1));
  EXPECT_FALSE(directAtlasSlots(t).has_value());
  options.terms = LFM_DIRECT_MAX_TERMS;
  EXPECT_TRUE(directAtlasSlots(tablesOf(makeWavyGrid(options))).has_value());
}

}  // namespace
}  // namespace lfm::renderer
