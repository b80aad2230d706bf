#pragma once
// A loaded .lfm on the device: the storage buffers of SceneTables, the atlases, and the scene
// descriptor set that binds them (lfm_scene.glsl's set 0).

#include "lfmformat/model.h"
#include "renderer/atlas_textures.h"
#include "renderer/pipelines.h"
#include "renderer/scene_tables.h"

namespace lfm::renderer {

struct GpuScene {
  SceneTables tables;  // kept for the draw lists and counts
  Buffer vertices, triangles, diffuse_refs, surface_refs, view_refs, draw_triangles, atlas_texel_size;
  // tables.normals; no buffer (and LFM_BINDING_NORMALS left unwritten, which only the Reflect
  // shaders read) when no term reflects.
  Buffer normals;
  SceneVariant variant = SceneVariant::View;  // Reflect when tables.reflected_terms != 0
  AtlasTextures textures;
  VkDescriptorPool pool = VK_NULL_HANDLE;  // the sets below are freed with it
  VkDescriptorSet scene_set = VK_NULL_HANDLE;
  std::vector<AtlasPair> pairs;                      // boundAtlasPairs(tables)
  std::vector<VkDescriptorSet> pair_sets;            // one per entry of pairs
  VkDescriptorSet all_atlases_set = VK_NULL_HANDLE;  // null when the file has > LFM_FUSED_MAX_ATLASES
  // The direct fused pass's slots (directAtlasSlots); null when the file does not qualify. The
  // fused mode prefers it to all_atlases_set.
  VkDescriptorSet direct_set = VK_NULL_HANDLE;
};

// The set binding `pair` (one of scene.pairs).
VkDescriptorSet pairSet(const GpuScene& scene, const AtlasPair& pair);

// Errors: buildSceneTables' (InvalidData, Unsupported), uploadAtlases', and Vulkan failures.
Result<GpuScene> uploadScene(const Device& device, const CommandContext& commands, const Pipelines& pipelines,
                             const LfmFile& file, Bc1Upload bc1, TriangleOrder order, uint64_t timeout_ns);
void destroyScene(const Device& device, GpuScene* scene);

}  // namespace lfm::renderer
