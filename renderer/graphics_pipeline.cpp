#include "renderer/graphics_pipeline.h"

#include "lfmformat/check.h"

namespace lfm::renderer {

namespace {

VkPipelineColorBlendAttachmentState blendState(Blend blend) {
  VkPipelineColorBlendAttachmentState out{};
  out.colorWriteMask =
      VK_COLOR_COMPONENT_R_BIT | VK_COLOR_COMPONENT_G_BIT | VK_COLOR_COMPONENT_B_BIT | VK_COLOR_COMPONENT_A_BIT;
  switch (blend) {
    case Blend::None: break;
    case Blend::Additive:
      out.blendEnable = VK_TRUE;
      out.srcColorBlendFactor = out.dstColorBlendFactor = VK_BLEND_FACTOR_ONE;
      out.srcAlphaBlendFactor = out.dstAlphaBlendFactor = VK_BLEND_FACTOR_ONE;
      out.colorBlendOp = out.alphaBlendOp = VK_BLEND_OP_ADD;
      break;
    case Blend::Alpha:
      out.blendEnable = VK_TRUE;
      out.srcColorBlendFactor = VK_BLEND_FACTOR_SRC_ALPHA;
      out.dstColorBlendFactor = VK_BLEND_FACTOR_ONE_MINUS_SRC_ALPHA;
      out.srcAlphaBlendFactor = VK_BLEND_FACTOR_ONE;
      out.dstAlphaBlendFactor = VK_BLEND_FACTOR_ONE_MINUS_SRC_ALPHA;
      out.colorBlendOp = out.alphaBlendOp = VK_BLEND_OP_ADD;
      break;
  }
  return out;
}

Result<VkPipeline> createWithModules(const Device& device, const GraphicsPipelineDesc& desc, VkShaderModule vertex,
                                     VkShaderModule fragment) {
  VkPipelineShaderStageCreateInfo stages[2] = {};
  stages[0].sType = stages[1].sType = VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO;
  stages[0].stage = VK_SHADER_STAGE_VERTEX_BIT;
  stages[0].module = vertex;
  stages[0].pName = "main";
  stages[1].stage = VK_SHADER_STAGE_FRAGMENT_BIT;
  stages[1].module = fragment;
  stages[1].pName = "main";
  stages[1].pSpecializationInfo = desc.fragment_specialization;

  VkPipelineVertexInputStateCreateInfo input{};
  input.sType = VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO;
  input.vertexBindingDescriptionCount = uint32_t(desc.vertex_bindings.size());
  input.pVertexBindingDescriptions = desc.vertex_bindings.data();
  input.vertexAttributeDescriptionCount = uint32_t(desc.vertex_attributes.size());
  input.pVertexAttributeDescriptions = desc.vertex_attributes.data();
  VkPipelineInputAssemblyStateCreateInfo assembly{};
  assembly.sType = VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO;
  assembly.topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
  VkPipelineViewportStateCreateInfo viewport{};
  viewport.sType = VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_STATE_CREATE_INFO;
  viewport.viewportCount = 1;
  viewport.scissorCount = 1;
  VkPipelineRasterizationStateCreateInfo raster{};
  raster.sType = VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_STATE_CREATE_INFO;
  raster.polygonMode = VK_POLYGON_MODE_FILL;
  raster.cullMode = VK_CULL_MODE_NONE;  // the reference renders whichever face is nearest
  // GEOM winds counter-clockwise from outside and clipFromWorld keeps the image upright (clip y
  // down = pixel y down), so a front face is counter-clockwise on screen too. Checked by
  // BackFaceCulling tests: culling a closed mesh's back faces changes no pixel.
  raster.frontFace = VK_FRONT_FACE_COUNTER_CLOCKWISE;
  raster.lineWidth = 1.0f;
  VkPipelineMultisampleStateCreateInfo multisample{};
  multisample.sType = VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO;
  multisample.rasterizationSamples = VK_SAMPLE_COUNT_1_BIT;
  VkPipelineDepthStencilStateCreateInfo depth{};
  depth.sType = VK_STRUCTURE_TYPE_PIPELINE_DEPTH_STENCIL_STATE_CREATE_INFO;
  depth.depthTestEnable = desc.depth;
  depth.depthWriteEnable = desc.depth && desc.depth_write;
  depth.depthCompareOp = desc.depth_compare;
  const VkPipelineColorBlendAttachmentState blend = blendState(desc.blend);
  VkPipelineColorBlendStateCreateInfo colour{};
  colour.sType = VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO;
  colour.attachmentCount = 1;
  colour.pAttachments = &blend;
  const VkDynamicState dynamic_states[] = {VK_DYNAMIC_STATE_VIEWPORT, VK_DYNAMIC_STATE_SCISSOR,
                                           VK_DYNAMIC_STATE_CULL_MODE};
  VkPipelineDynamicStateCreateInfo dynamic{};
  dynamic.sType = VK_STRUCTURE_TYPE_PIPELINE_DYNAMIC_STATE_CREATE_INFO;
  dynamic.dynamicStateCount = desc.dynamic_cull_mode ? 3 : 2;
  dynamic.pDynamicStates = dynamic_states;
  VkPipelineRenderingCreateInfo rendering{};
  rendering.sType = VK_STRUCTURE_TYPE_PIPELINE_RENDERING_CREATE_INFO;
  rendering.colorAttachmentCount = 1;
  rendering.pColorAttachmentFormats = &desc.colour_format;
  rendering.depthAttachmentFormat = desc.depth ? desc.depth_format : VK_FORMAT_UNDEFINED;

  VkGraphicsPipelineCreateInfo info{};
  info.sType = VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO;
  info.pNext = &rendering;
  info.stageCount = 2;
  info.pStages = stages;
  info.pVertexInputState = &input;
  info.pInputAssemblyState = &assembly;
  info.pViewportState = &viewport;
  info.pRasterizationState = &raster;
  info.pMultisampleState = &multisample;
  info.pDepthStencilState = &depth;
  info.pColorBlendState = &colour;
  info.pDynamicState = &dynamic;
  info.layout = desc.layout;
  VkPipeline pipeline = VK_NULL_HANDLE;
  LFM_VK_RETURN_IF_ERROR(vkCreateGraphicsPipelines(device.device, VK_NULL_HANDLE, 1, &info, nullptr, &pipeline));
  return pipeline;
}

}  // namespace

Result<VkShaderModule> createShaderModule(const Device& device, ShaderId id) {
  const std::span<const uint32_t> words = shaderSpirv(id);
  VkShaderModuleCreateInfo info{};
  info.sType = VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO;
  info.codeSize = words.size_bytes();
  info.pCode = words.data();
  VkShaderModule module = VK_NULL_HANDLE;
  LFM_VK_RETURN_IF_ERROR(vkCreateShaderModule(device.device, &info, nullptr, &module));
  return module;
}

Result<VkPipeline> createGraphicsPipeline(const Device& device, const GraphicsPipelineDesc& desc) {
  LFM_CHECK(desc.layout != VK_NULL_HANDLE && desc.colour_format != VK_FORMAT_UNDEFINED);
  LFM_CHECK(desc.vertex_attributes.empty() || !desc.vertex_bindings.empty());
  LFM_ASSIGN_OR_RETURN(VkShaderModule vertex, createShaderModule(device, desc.vertex));
  Result<VkShaderModule> fragment = createShaderModule(device, desc.fragment);
  if (!fragment.isOk()) {
    vkDestroyShaderModule(device.device, vertex, nullptr);
    return fragment.status();
  }
  Result<VkPipeline> pipeline = createWithModules(device, desc, vertex, fragment.value());
  // A pipeline keeps what it needs of its modules.
  vkDestroyShaderModule(device.device, fragment.value(), nullptr);
  vkDestroyShaderModule(device.device, vertex, nullptr);
  return pipeline;
}

}  // namespace lfm::renderer
