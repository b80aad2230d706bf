#include "renderer/direct_atlases.h"

namespace lfm::renderer {

namespace {

// Puts `atlas` into `*slot`; false when the slot already holds another atlas.
bool claimSlot(uint32_t atlas, uint32_t* slot) {
  if (atlas == LFM_NO_ATLAS || *slot == atlas) return true;
  if (*slot != LFM_NO_ATLAS) return false;
  *slot = atlas;
  return true;
}

}  // namespace

std::optional<std::vector<uint32_t>> directAtlasSlots(const SceneTables& tables) {
  if (tables.term_count > LFM_DIRECT_MAX_TERMS) return std::nullopt;
  std::vector<uint32_t> slots(LFM_DIRECT_SLOTS, LFM_NO_ATLAS);
  for (const gpu::GpuMapRef& ref : tables.diffuse_refs)
    if (!claimSlot(ref.atlas, &slots[0])) return std::nullopt;
  const size_t surface_per_term = tables.triangles.size() * 3, view_per_term = tables.vertices.size();
  for (uint32_t k = 0; k < tables.term_count; ++k) {
    for (size_t i = 0; i < surface_per_term; ++i)
      if (!claimSlot(tables.surface_refs[k * surface_per_term + i].atlas, &slots[1 + 2 * k])) return std::nullopt;
    for (size_t i = 0; i < view_per_term; ++i)
      if (!claimSlot(tables.view_refs[k * view_per_term + i].atlas, &slots[2 + 2 * k])) return std::nullopt;
  }
  return slots;
}

}  // namespace lfm::renderer
