#pragma once
// Whether a file can take the fused pass with direct bindings (shaders/lfm_fused_direct.frag),
// and which atlas each of its sampler slots binds. Most VQ files qualify: one diffuse atlas and,
// per term, one surface and one view atlas. CPU only, so the rule is tested without a device.

#include <cstdint>
#include <optional>
#include <vector>

#include "renderer/scene_tables.h"

namespace lfm::renderer {

// LFM_DIRECT_SLOTS atlas ids in slot order (shaders/lfm_layout.h: 0 diffuse, 1 + 2k term k's
// surface atlas, 2 + 2k its view atlas); LFM_NO_ATLAS for a slot no map reads. Empty when the
// file has more than LFM_DIRECT_MAX_TERMS terms, or more than one diffuse atlas, or a term whose
// surface (or view) maps lie in more than one atlas: the fused mode then binds every atlas.
std::optional<std::vector<uint32_t>> directAtlasSlots(const SceneTables& tables);

}  // namespace lfm::renderer
