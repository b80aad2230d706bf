#pragma once
// The one way the renderer builds a graphics pipeline: a descriptor with the fixed state every
// pipeline here shares as defaults (triangle lists, no culling, one sample, one colour
// attachment, dynamic viewport and scissor, dynamic rendering), and the few things that differ.

#include <span>

#include <vulkan/vulkan.h>

#include "renderer/device.h"
#include "renderer/shader_library.h"
#include "renderer/vk_status.h"

namespace lfm::renderer {

enum class Blend {
  None,      // the fragment replaces the attachment
  Additive,  // ONE + ONE on colour and alpha: the multi-pass terms sum into the accumulation
  Alpha,     // SRC_ALPHA, ONE_MINUS_SRC_ALPHA (alpha: ONE, ONE_MINUS_SRC_ALPHA): the overlay
};

struct GraphicsPipelineDesc {
  ShaderId vertex = ShaderId::TriangleVertex;
  ShaderId fragment = ShaderId::DiffuseFragment;
  VkPipelineLayout layout = VK_NULL_HANDLE;  // not owned; must outlive nothing but the create call
  VkFormat colour_format = VK_FORMAT_UNDEFINED;
  // Vertex buffers; empty: the vertex shader fetches from storage buffers by gl_VertexIndex.
  std::span<const VkVertexInputBindingDescription> vertex_bindings;
  std::span<const VkVertexInputAttributeDescription> vertex_attributes;
  // With a depth attachment in depth_format; false: none, and no depth test.
  bool depth = false;
  VkFormat depth_format = VK_FORMAT_D32_SFLOAT;
  VkCompareOp depth_compare = VK_COMPARE_OP_LESS_OR_EQUAL;
  bool depth_write = false;
  Blend blend = Blend::None;
  // Cull mode set per frame with vkCmdSetCullMode (core in Vulkan 1.3, the device's minimum)
  // instead of the fixed VK_CULL_MODE_NONE, so that back-face culling needs no second pipeline.
  // The caller must set it before drawing.
  bool dynamic_cull_mode = false;
  // The fragment stage's specialisation constants; null: none (the shader's defaults).
  const VkSpecializationInfo* fragment_specialization = nullptr;
};

// The SPIR-V of `id` as a module; the caller destroys it.
Result<VkShaderModule> createShaderModule(const Device& device, ShaderId id);

// Builds the pipeline (its shader modules are made and destroyed here). Errors: Vulkan failures.
Result<VkPipeline> createGraphicsPipeline(const Device& device, const GraphicsPipelineDesc& desc);

}  // namespace lfm::renderer
