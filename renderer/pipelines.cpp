#include "renderer/pipelines.h"

#include "renderer/gpu_layout.h"
#include "renderer/graphics_pipeline.h"

namespace lfm::renderer {

namespace {

VkDescriptorSetLayoutBinding samplerBinding(uint32_t binding, uint32_t count) {
  VkDescriptorSetLayoutBinding out{};
  out.binding = binding;
  out.descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
  out.descriptorCount = count;
  out.stageFlags = VK_SHADER_STAGE_FRAGMENT_BIT;
  return out;
}

Result<VkDescriptorSetLayout> createSetLayout(const Device& device, const VkDescriptorSetLayoutBinding* bindings,
                                              uint32_t count) {
  VkDescriptorSetLayoutCreateInfo info{};
  info.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO;
  info.bindingCount = count;
  info.pBindings = bindings;
  VkDescriptorSetLayout layout = VK_NULL_HANDLE;
  LFM_VK_RETURN_IF_ERROR(vkCreateDescriptorSetLayout(device.device, &info, nullptr, &layout));
  return layout;
}

Result<VkPipelineLayout> createLayout(const Device& device, const VkDescriptorSetLayout* sets, uint32_t count) {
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

// The sets are bound at these indices (pipeline layouts below list them in this order).
static_assert(LFM_SET_SCENE == 0 && LFM_SET_ATLASES == 1);
// The scene set's storage buffers are bindings 0 … LFM_SCENE_BINDING_COUNT − 1, one each, so the
// loop below (and writeSceneSet in gpu_scene.cpp) may number them by index.
static_assert(LFM_BINDING_VERTICES == 0 && LFM_BINDING_TRIANGLES == 1 && LFM_BINDING_DIFFUSE_REFS == 2 &&
              LFM_BINDING_SURFACE_REFS == 3 && LFM_BINDING_VIEW_REFS == 4 && LFM_BINDING_DRAW_TRIANGLES == 5 &&
              LFM_BINDING_ATLAS_TEXEL_SIZE == 6 && LFM_BINDING_NORMALS == 7 && LFM_SCENE_BINDING_COUNT == 8);

Status createLayouts(const Device& device, Pipelines* out) {
  VkDescriptorSetLayoutBinding scene[LFM_SCENE_BINDING_COUNT] = {};
  for (uint32_t b = 0; b < LFM_SCENE_BINDING_COUNT; ++b) {
    scene[b].binding = b;  // LFM_BINDING_VERTICES … LFM_BINDING_NORMALS (static_assert above)
    scene[b].descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
    scene[b].descriptorCount = 1;
    scene[b].stageFlags = VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT;
  }
  LFM_ASSIGN_OR_RETURN(out->scene_set_layout, createSetLayout(device, scene, LFM_SCENE_BINDING_COUNT));
  const VkDescriptorSetLayoutBinding pair[2] = {samplerBinding(LFM_BINDING_SURFACE_ATLAS, 1),
                                                samplerBinding(LFM_BINDING_VIEW_ATLAS, 1)};
  LFM_ASSIGN_OR_RETURN(out->pair_set_layout, createSetLayout(device, pair, 2));
  const VkDescriptorSetLayoutBinding all = samplerBinding(LFM_BINDING_ALL_ATLASES, LFM_FUSED_MAX_ATLASES);
  LFM_ASSIGN_OR_RETURN(out->all_atlases_set_layout, createSetLayout(device, &all, 1));
  const VkDescriptorSetLayoutBinding direct = samplerBinding(LFM_BINDING_DIRECT_ATLASES, LFM_DIRECT_SLOTS);
  LFM_ASSIGN_OR_RETURN(out->direct_set_layout, createSetLayout(device, &direct, 1));
  const VkDescriptorSetLayoutBinding accumulation = samplerBinding(LFM_BINDING_ACCUMULATION, 1);
  LFM_ASSIGN_OR_RETURN(out->resolve_set_layout, createSetLayout(device, &accumulation, 1));

  const VkDescriptorSetLayout pair_sets[2] = {out->scene_set_layout, out->pair_set_layout};
  LFM_ASSIGN_OR_RETURN(out->pair_layout, createLayout(device, pair_sets, 2));
  const VkDescriptorSetLayout fused_sets[2] = {out->scene_set_layout, out->all_atlases_set_layout};
  LFM_ASSIGN_OR_RETURN(out->fused_layout, createLayout(device, fused_sets, 2));
  const VkDescriptorSetLayout direct_sets[2] = {out->scene_set_layout, out->direct_set_layout};
  LFM_ASSIGN_OR_RETURN(out->direct_layout, createLayout(device, direct_sets, 2));
  LFM_ASSIGN_OR_RETURN(out->resolve_layout, createLayout(device, &out->resolve_set_layout, 1));
  return Status::ok();
}

struct SceneShaders {
  ShaderId vertex, diffuse, term, fused, fused_direct;
};

SceneShaders sceneShaders(SceneVariant variant) {
  if (variant == SceneVariant::Reflect)
    return {ShaderId::TriangleVertexReflect, ShaderId::DiffuseFragmentReflect, ShaderId::TermFragmentReflect,
            ShaderId::FusedFragmentReflect, ShaderId::FusedDirectFragmentReflect};
  return {ShaderId::TriangleVertex, ShaderId::DiffuseFragment, ShaderId::TermFragment, ShaderId::FusedFragment,
          ShaderId::FusedDirectFragment};
}

Status createScenePipelines(const Device& device, const Pipelines& layouts, SceneVariant variant, ScenePipelines* out) {
  const SceneShaders shaders = sceneShaders(variant);
  GraphicsPipelineDesc diffuse;
  diffuse.vertex = shaders.vertex;
  diffuse.fragment = shaders.diffuse;
  diffuse.colour_format = kAccumulationFormat;
  diffuse.depth = true;
  diffuse.depth_format = kDepthFormat;
  diffuse.depth_compare = VK_COMPARE_OP_LESS_OR_EQUAL;
  diffuse.depth_write = true;
  diffuse.dynamic_cull_mode = true;  // inherited by term and fused: every scene pass culls alike
  diffuse.layout = layouts.pair_layout;
  LFM_ASSIGN_OR_RETURN(out->diffuse, createGraphicsPipeline(device, diffuse));

  GraphicsPipelineDesc term = diffuse;
  term.fragment = shaders.term;
  term.depth_compare = VK_COMPARE_OP_EQUAL;
  term.depth_write = false;
  term.blend = Blend::Additive;
  LFM_ASSIGN_OR_RETURN(out->term, createGraphicsPipeline(device, term));

  if (device.capabilities.fused_mode) {
    GraphicsPipelineDesc fused = diffuse;
    fused.fragment = shaders.fused;
    fused.layout = layouts.fused_layout;
    LFM_ASSIGN_OR_RETURN(out->fused, createGraphicsPipeline(device, fused));
    static_assert(LFM_DIRECT_SLOTS <= LFM_FUSED_MAX_ATLASES, "fused_mode must cover the direct pass's samplers");
    fused.fragment = shaders.fused_direct;
    fused.layout = layouts.direct_layout;
    for (uint32_t terms = 0; terms <= LFM_DIRECT_MAX_TERMS; ++terms) {
      const VkSpecializationMapEntry entry{LFM_DIRECT_TERMS_CONSTANT_ID, 0, sizeof(uint32_t)};
      const VkSpecializationInfo specialization{1, &entry, sizeof(uint32_t), &terms};
      fused.fragment_specialization = &specialization;
      LFM_ASSIGN_OR_RETURN(out->fused_direct[terms], createGraphicsPipeline(device, fused));
    }
  }
  return Status::ok();
}

void destroyScenePipelines(const Device& device, ScenePipelines* p) {
  for (VkPipeline pipeline : p->fused_direct)
    if (pipeline != VK_NULL_HANDLE) vkDestroyPipeline(device.device, pipeline, nullptr);
  for (VkPipeline pipeline : {p->fused, p->term, p->diffuse})
    if (pipeline != VK_NULL_HANDLE) vkDestroyPipeline(device.device, pipeline, nullptr);
  *p = ScenePipelines{};
}

Status createAll(const Device& device, Pipelines* out) {
  LFM_RETURN_IF_ERROR(createLayouts(device, out));
  LFM_RETURN_IF_ERROR(createScenePipelines(device, *out, SceneVariant::View, &out->view));

  GraphicsPipelineDesc resolve;
  resolve.vertex = ShaderId::ResolveVertex;
  resolve.fragment = ShaderId::ResolveFragment;
  resolve.colour_format = kOutputFormat;
  resolve.layout = out->resolve_layout;
  LFM_ASSIGN_OR_RETURN(out->resolve, createGraphicsPipeline(device, resolve));
  return Status::ok();
}

}  // namespace

Result<Pipelines> createPipelines(const Device& device) {
  Pipelines out;
  const Status status = createAll(device, &out);
  if (!status.isOk()) {
    destroyPipelines(device, &out);
    return status;
  }
  return out;
}

Status createReflectPipelines(const Device& device, Pipelines* pipelines) {
  if (pipelines->reflect.diffuse != VK_NULL_HANDLE) return Status::ok();
  const Status status = createScenePipelines(device, *pipelines, SceneVariant::Reflect, &pipelines->reflect);
  if (!status.isOk()) destroyScenePipelines(device, &pipelines->reflect);
  return status;
}

const ScenePipelines& scenePipelines(const Pipelines& pipelines, SceneVariant variant) {
  return variant == SceneVariant::Reflect ? pipelines.reflect : pipelines.view;
}

void destroyPipelines(const Device& device, Pipelines* p) {
  if (p->resolve != VK_NULL_HANDLE) vkDestroyPipeline(device.device, p->resolve, nullptr);
  destroyScenePipelines(device, &p->reflect);
  destroyScenePipelines(device, &p->view);
  for (VkPipelineLayout layout : {p->resolve_layout, p->direct_layout, p->fused_layout, p->pair_layout})
    if (layout != VK_NULL_HANDLE) vkDestroyPipelineLayout(device.device, layout, nullptr);
  for (VkDescriptorSetLayout layout :
       {p->resolve_set_layout, p->direct_set_layout, p->all_atlases_set_layout, p->pair_set_layout,
        p->scene_set_layout})
    if (layout != VK_NULL_HANDLE) vkDestroyDescriptorSetLayout(device.device, layout, nullptr);
  *p = Pipelines{};
}

}  // namespace lfm::renderer
