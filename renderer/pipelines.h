#pragma once
// Descriptor set layouts, pipeline layouts and the graphics pipelines of the frame (dynamic
// rendering: no render passes). One push-constant range (GpuPush) for every stage.

#include <vulkan/vulkan.h>

#include "renderer/device.h"
#include "renderer/gpu_layout.h"
#include "renderer/vk_status.h"

namespace lfm::renderer {

inline constexpr VkFormat kAccumulationFormat = VK_FORMAT_R16G16B16A16_SFLOAT;
inline constexpr VkFormat kDepthFormat = VK_FORMAT_D32_SFLOAT;
inline constexpr VkFormat kOutputFormat = VK_FORMAT_R8G8B8A8_SRGB;

// Which build of the scene-pass shaders a scene draws with (lfm_scene.glsl's LFM_REFLECT): View
// when every term is addressed by the view direction, Reflect when some term reflects it about the
// normal. View has no normal fetch, no reflected XY points and no per-term select, so a file
// without reflected terms costs what it did before reflection existed.
enum class SceneVariant { View, Reflect };

// The scene-pass pipelines of one variant, every pass with that variant's vertex shader (the depth
// EQUAL of the term passes needs one vertex shader for diffuse and terms).
struct ScenePipelines {
  VkPipeline diffuse = VK_NULL_HANDLE;  // depth LESS_OR_EQUAL, write; no blending
  VkPipeline term = VK_NULL_HANDLE;     // depth EQUAL, no write; blend ONE + ONE
  VkPipeline fused = VK_NULL_HANDLE;    // as diffuse; VK_NULL_HANDLE when the device lacks fused_mode
  // As fused, direct bindings (lfm_fused_direct.frag), [k]: k terms summed (a specialisation
  // constant, so that no unused term costs anything).
  VkPipeline fused_direct[LFM_DIRECT_MAX_TERMS + 1] = {};
};

struct Pipelines {
  VkDescriptorSetLayout scene_set_layout = VK_NULL_HANDLE;        // lfm_scene.glsl's set 0: the tables
  VkDescriptorSetLayout pair_set_layout = VK_NULL_HANDLE;         // set 1: surface (or diffuse) + view atlas
  VkDescriptorSetLayout all_atlases_set_layout = VK_NULL_HANDLE;  // set 1 of the fused pass
  VkDescriptorSetLayout direct_set_layout = VK_NULL_HANDLE;       // set 1 of the direct fused pass
  VkDescriptorSetLayout resolve_set_layout = VK_NULL_HANDLE;      // the accumulation image
  VkPipelineLayout pair_layout = VK_NULL_HANDLE;                  // diffuse and term pipelines
  VkPipelineLayout fused_layout = VK_NULL_HANDLE;                 // fused pipeline
  VkPipelineLayout direct_layout = VK_NULL_HANDLE;                // fused_direct pipeline
  VkPipelineLayout resolve_layout = VK_NULL_HANDLE;
  ScenePipelines view;                  // SceneVariant::View, made by createPipelines
  ScenePipelines reflect;               // SceneVariant::Reflect: empty until createReflectPipelines
  VkPipeline resolve = VK_NULL_HANDLE;  // full-screen, into kOutputFormat
};

// The layouts, the View scene pipelines and the resolve pipeline.
Result<Pipelines> createPipelines(const Device& device);
// Makes pipelines->reflect if it is still empty (the first scene with a reflected term), so that
// no renderer compiles them unless a file needs them. Errors: Vulkan failures (reflect left empty).
Status createReflectPipelines(const Device& device, Pipelines* pipelines);
// The variant's pipelines (Reflect: empty before createReflectPipelines).
const ScenePipelines& scenePipelines(const Pipelines& pipelines, SceneVariant variant);
void destroyPipelines(const Device& device, Pipelines* pipelines);

}  // namespace lfm::renderer
