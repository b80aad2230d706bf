#include "renderer/pipelines.h"

#include "renderer/gpu_layout.h"
#include "renderer/shader_library.h"

namespace lfm::renderer {

namespace {

RenderResult<VkShaderModule> createModule(const Device& device, ShaderId id) {
  const std::span<const uint32_t> words = shaderSpirv(id);
  VkShaderModuleCreateInfo info{};
  info.sType = VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO;
  info.codeSize = words.size_bytes();
  info.pCode = words.data();
  VkShaderModule module = VK_NULL_HANDLE;
  LFM_VK_RETURN_IF_ERROR(vkCreateShaderModule(device.device, &info, nullptr, &module));
  return module;
}

struct PipelineDesc {
  ShaderId vertex, fragment;
  VkFormat colour_format;
  bool depth = false;  // test against the depth attachment
  VkCompareOp depth_compare = VK_COMPARE_OP_LESS_OR_EQUAL;
  bool depth_write = false;
  bool additive = false;  // blend ONE + ONE
  VkPipelineLayout layout = VK_NULL_HANDLE;
};

RenderResult<VkPipeline> createPipeline(const Device& device, const PipelineDesc& desc) {
  LFM_RENDER_ASSIGN_OR_RETURN(VkShaderModule vertex, createModule(device, desc.vertex));
  RenderResult<VkShaderModule> fragment = createModule(device, desc.fragment);
  if (!fragment.isOk()) {
    vkDestroyShaderModule(device.device, vertex, nullptr);
    return fragment.status();
  }
  VkPipelineShaderStageCreateInfo stages[2] = {};
  stages[0].sType = stages[1].sType = VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO;
  stages[0].stage = VK_SHADER_STAGE_VERTEX_BIT;
  stages[0].module = vertex;
  stages[0].pName = "main";
  stages[1].stage = VK_SHADER_STAGE_FRAGMENT_BIT;
  stages[1].module = fragment.value();
  stages[1].pName = "main";

  VkPipelineVertexInputStateCreateInfo input{};
  input.sType = VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO;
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
  raster.frontFace = VK_FRONT_FACE_COUNTER_CLOCKWISE;
  raster.lineWidth = 1.0f;
  VkPipelineMultisampleStateCreateInfo multisample{};
  multisample.sType = VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO;
  multisample.rasterizationSamples = VK_SAMPLE_COUNT_1_BIT;
  VkPipelineDepthStencilStateCreateInfo depth{};
  depth.sType = VK_STRUCTURE_TYPE_PIPELINE_DEPTH_STENCIL_STATE_CREATE_INFO;
  depth.depthTestEnable = desc.depth;
  depth.depthWriteEnable = desc.depth_write;
  depth.depthCompareOp = desc.depth_compare;
  VkPipelineColorBlendAttachmentState blend{};
  blend.colorWriteMask =
      VK_COLOR_COMPONENT_R_BIT | VK_COLOR_COMPONENT_G_BIT | VK_COLOR_COMPONENT_B_BIT | VK_COLOR_COMPONENT_A_BIT;
  if (desc.additive) {
    blend.blendEnable = VK_TRUE;
    blend.srcColorBlendFactor = blend.dstColorBlendFactor = VK_BLEND_FACTOR_ONE;
    blend.srcAlphaBlendFactor = blend.dstAlphaBlendFactor = VK_BLEND_FACTOR_ONE;
    blend.colorBlendOp = blend.alphaBlendOp = VK_BLEND_OP_ADD;
  }
  VkPipelineColorBlendStateCreateInfo colour{};
  colour.sType = VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO;
  colour.attachmentCount = 1;
  colour.pAttachments = &blend;
  const VkDynamicState dynamic_states[] = {VK_DYNAMIC_STATE_VIEWPORT, VK_DYNAMIC_STATE_SCISSOR};
  VkPipelineDynamicStateCreateInfo dynamic{};
  dynamic.sType = VK_STRUCTURE_TYPE_PIPELINE_DYNAMIC_STATE_CREATE_INFO;
  dynamic.dynamicStateCount = 2;
  dynamic.pDynamicStates = dynamic_states;
  VkPipelineRenderingCreateInfo rendering{};
  rendering.sType = VK_STRUCTURE_TYPE_PIPELINE_RENDERING_CREATE_INFO;
  rendering.colorAttachmentCount = 1;
  rendering.pColorAttachmentFormats = &desc.colour_format;
  rendering.depthAttachmentFormat = desc.depth ? kDepthFormat : VK_FORMAT_UNDEFINED;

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
  const VkResult result = vkCreateGraphicsPipelines(device.device, VK_NULL_HANDLE, 1, &info, nullptr, &pipeline);
  vkDestroyShaderModule(device.device, fragment.value(), nullptr);
  vkDestroyShaderModule(device.device, vertex, nullptr);
  if (result != VK_SUCCESS) return statusFromVk(result, "vkCreateGraphicsPipelines");
  return pipeline;
}

VkDescriptorSetLayoutBinding samplerBinding(uint32_t binding, uint32_t count) {
  VkDescriptorSetLayoutBinding out{};
  out.binding = binding;
  out.descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
  out.descriptorCount = count;
  out.stageFlags = VK_SHADER_STAGE_FRAGMENT_BIT;
  return out;
}

RenderResult<VkDescriptorSetLayout> createSetLayout(const Device& device, const VkDescriptorSetLayoutBinding* bindings,
                                                    uint32_t count) {
  VkDescriptorSetLayoutCreateInfo info{};
  info.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO;
  info.bindingCount = count;
  info.pBindings = bindings;
  VkDescriptorSetLayout layout = VK_NULL_HANDLE;
  LFM_VK_RETURN_IF_ERROR(vkCreateDescriptorSetLayout(device.device, &info, nullptr, &layout));
  return layout;
}

RenderResult<VkPipelineLayout> createLayout(const Device& device, const VkDescriptorSetLayout* sets, uint32_t count) {
  const VkPushConstantRange push{VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof(gpu::GpuPush)};
  VkPipelineLayoutCreateInfo info{};
  info.sType = VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO;
  info.setLayoutCount = count;
  info.pSetLayouts = sets;
  info.pushConstantRangeCount = 1;
  info.pPushConstantRanges = &push;
  VkPipelineLayout layout = VK_NULL_HANDLE;
  LFM_VK_RETURN_IF_ERROR(vkCreatePipelineLayout(device.device, &info, nullptr, &layout));
  return layout;
}

RenderStatus createLayouts(const Device& device, Pipelines* out) {
  VkDescriptorSetLayoutBinding scene[LFM_SCENE_BINDING_COUNT] = {};
  for (uint32_t b = 0; b < LFM_SCENE_BINDING_COUNT; ++b) {
    scene[b].binding = b;  // LFM_BINDING_VERTICES … LFM_BINDING_ATLAS_TEXEL_SIZE are 0 … 6
    scene[b].descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
    scene[b].descriptorCount = 1;
    scene[b].stageFlags = VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT;
  }
  LFM_RENDER_ASSIGN_OR_RETURN(out->scene_set_layout, createSetLayout(device, scene, LFM_SCENE_BINDING_COUNT));
  const VkDescriptorSetLayoutBinding pair[2] = {samplerBinding(LFM_BINDING_SURFACE_ATLAS, 1),
                                                samplerBinding(LFM_BINDING_VIEW_ATLAS, 1)};
  LFM_RENDER_ASSIGN_OR_RETURN(out->pair_set_layout, createSetLayout(device, pair, 2));
  const VkDescriptorSetLayoutBinding all = samplerBinding(LFM_BINDING_ALL_ATLASES, LFM_FUSED_MAX_ATLASES);
  LFM_RENDER_ASSIGN_OR_RETURN(out->all_atlases_set_layout, createSetLayout(device, &all, 1));
  const VkDescriptorSetLayoutBinding accumulation = samplerBinding(LFM_BINDING_ACCUMULATION, 1);
  LFM_RENDER_ASSIGN_OR_RETURN(out->resolve_set_layout, createSetLayout(device, &accumulation, 1));

  const VkDescriptorSetLayout pair_sets[2] = {out->scene_set_layout, out->pair_set_layout};
  LFM_RENDER_ASSIGN_OR_RETURN(out->pair_layout, createLayout(device, pair_sets, 2));
  const VkDescriptorSetLayout fused_sets[2] = {out->scene_set_layout, out->all_atlases_set_layout};
  LFM_RENDER_ASSIGN_OR_RETURN(out->fused_layout, createLayout(device, fused_sets, 2));
  LFM_RENDER_ASSIGN_OR_RETURN(out->resolve_layout, createLayout(device, &out->resolve_set_layout, 1));
  return RenderStatus::ok();
}

static_assert(LFM_SET_SCENE == 0 && LFM_SET_ATLASES == 1);
static_assert(LFM_BINDING_VERTICES == 0 && LFM_BINDING_TRIANGLES == 1 && LFM_BINDING_DIFFUSE_REFS == 2 &&
              LFM_BINDING_SURFACE_REFS == 3 && LFM_BINDING_VIEW_REFS == 4 && LFM_BINDING_DRAW_TRIANGLES == 5 &&
              LFM_BINDING_ATLAS_TEXEL_SIZE == 6 && LFM_SCENE_BINDING_COUNT == 7);

RenderStatus createAll(const Device& device, Pipelines* out) {
  LFM_RENDER_RETURN_IF_ERROR(createLayouts(device, out));
  PipelineDesc diffuse{ShaderId::TriangleVertex, ShaderId::DiffuseFragment, kAccumulationFormat};
  diffuse.depth = true;
  diffuse.depth_compare = VK_COMPARE_OP_LESS_OR_EQUAL;
  diffuse.depth_write = true;
  diffuse.layout = out->pair_layout;
  LFM_RENDER_ASSIGN_OR_RETURN(out->diffuse, createPipeline(device, diffuse));

  PipelineDesc term = diffuse;
  term.fragment = ShaderId::TermFragment;
  term.depth_compare = VK_COMPARE_OP_EQUAL;
  term.depth_write = false;
  term.additive = true;
  LFM_RENDER_ASSIGN_OR_RETURN(out->term, createPipeline(device, term));

  if (device.capabilities.fused_mode) {
    PipelineDesc fused = diffuse;
    fused.fragment = ShaderId::FusedFragment;
    fused.layout = out->fused_layout;
    LFM_RENDER_ASSIGN_OR_RETURN(out->fused, createPipeline(device, fused));
  }

  PipelineDesc resolve{ShaderId::ResolveVertex, ShaderId::ResolveFragment, kOutputFormat};
  resolve.layout = out->resolve_layout;
  LFM_RENDER_ASSIGN_OR_RETURN(out->resolve, createPipeline(device, resolve));
  return RenderStatus::ok();
}

}  // namespace

RenderResult<Pipelines> createPipelines(const Device& device) {
  Pipelines out;
  const RenderStatus status = createAll(device, &out);
  if (!status.isOk()) {
    destroyPipelines(device, &out);
    return status;
  }
  return out;
}

void destroyPipelines(const Device& device, Pipelines* p) {
  for (VkPipeline pipeline : {p->resolve, p->fused, p->term, p->diffuse})
    if (pipeline != VK_NULL_HANDLE) vkDestroyPipeline(device.device, pipeline, nullptr);
  for (VkPipelineLayout layout : {p->resolve_layout, p->fused_layout, p->pair_layout})
    if (layout != VK_NULL_HANDLE) vkDestroyPipelineLayout(device.device, layout, nullptr);
  for (VkDescriptorSetLayout layout :
       {p->resolve_set_layout, p->all_atlases_set_layout, p->pair_set_layout, p->scene_set_layout})
    if (layout != VK_NULL_HANDLE) vkDestroyDescriptorSetLayout(device.device, layout, nullptr);
  *p = Pipelines{};
}

}  // namespace lfm::renderer
