#include "renderer/gpu_scene.h"

#include <algorithm>

#include "renderer/direct_atlases.h"

namespace lfm::renderer {

namespace {

// Storage buffers cannot be empty (a file without terms has no SREF/VREF), so an empty table
// uploads one unused element.
template <typename T>
Result<Buffer> uploadTable(const Device& device, const CommandContext& commands, const std::vector<T>& table,
                           uint64_t timeout_ns) {
  const T unused{};
  const void* bytes = table.empty() ? static_cast<const void*>(&unused) : table.data();
  const VkDeviceSize size = sizeof(T) * std::max<size_t>(table.size(), 1);
  return uploadBuffer(device, commands, bytes, size, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, timeout_ns);
}

Result<VkDescriptorSet> allocateSet(const Device& device, VkDescriptorPool pool, VkDescriptorSetLayout layout) {
  VkDescriptorSetAllocateInfo alloc{};
  alloc.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO;
  alloc.descriptorPool = pool;
  alloc.descriptorSetCount = 1;
  alloc.pSetLayouts = &layout;
  VkDescriptorSet set = VK_NULL_HANDLE;
  LFM_VK_RETURN_IF_ERROR(vkAllocateDescriptorSets(device.device, &alloc, &set));
  return set;
}

VkWriteDescriptorSet imageWrite(VkDescriptorSet set, uint32_t binding, uint32_t count,
                                const VkDescriptorImageInfo* images) {
  VkWriteDescriptorSet write{};
  write.sType = VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET;
  write.dstSet = set;
  write.dstBinding = binding;
  write.descriptorCount = count;
  write.descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
  write.pImageInfo = images;
  return write;
}

VkDescriptorImageInfo atlasImage(const AtlasTextures& textures, uint32_t atlas) {
  const Image& image = atlas < textures.atlases.size() ? textures.atlases[atlas] : textures.placeholder;
  return {textures.sampler, image.view, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
}

Status writeSceneSet(const Device& device, GpuScene* scene) {
  // In binding order, LFM_BINDING_VERTICES … LFM_BINDING_NORMALS = 0 … 7 (static_assert in
  // pipelines.cpp).
  const Buffer* buffers[LFM_SCENE_BINDING_COUNT] = {&scene->vertices,         &scene->triangles, &scene->diffuse_refs,
                                                    &scene->surface_refs,     &scene->view_refs, &scene->draw_triangles,
                                                    &scene->atlas_texel_size, &scene->normals};
  // Without a reflected term there are no normals: the View pipelines never use that binding, and
  // a descriptor no bound pipeline statically uses need not be written.
  const uint32_t count = scene->normals.buffer != VK_NULL_HANDLE ? LFM_SCENE_BINDING_COUNT : LFM_BINDING_NORMALS;
  VkDescriptorBufferInfo infos[LFM_SCENE_BINDING_COUNT];
  VkWriteDescriptorSet writes[LFM_SCENE_BINDING_COUNT];
  for (uint32_t b = 0; b < count; ++b) {
    infos[b] = {buffers[b]->buffer, 0, VK_WHOLE_SIZE};
    writes[b] = {};
    writes[b].sType = VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET;
    writes[b].dstSet = scene->scene_set;
    writes[b].dstBinding = b;
    writes[b].descriptorCount = 1;
    writes[b].descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
    writes[b].pBufferInfo = &infos[b];
  }
  vkUpdateDescriptorSets(device.device, count, writes, 0, nullptr);
  return Status::ok();
}

Status createDescriptors(const Device& device, const Pipelines& pipelines, GpuScene* scene) {
  scene->pairs = boundAtlasPairs(scene->tables);
  // Both variants have fused pipelines exactly when View has (the device's fused_mode).
  const bool fused = scene->textures.atlases.size() <= LFM_FUSED_MAX_ATLASES && pipelines.view.fused != VK_NULL_HANDLE;
  const VkDescriptorPoolSize sizes[] = {
      {VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, LFM_SCENE_BINDING_COUNT},
      {VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, uint32_t(2 * scene->pairs.size() + LFM_FUSED_MAX_ATLASES + LFM_DIRECT_SLOTS)}};
  VkDescriptorPoolCreateInfo pool{};
  pool.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO;
  pool.maxSets = uint32_t(scene->pairs.size() + 3);
  pool.poolSizeCount = 2;
  pool.pPoolSizes = sizes;
  LFM_VK_RETURN_IF_ERROR(vkCreateDescriptorPool(device.device, &pool, nullptr, &scene->pool));
  LFM_ASSIGN_OR_RETURN(scene->scene_set, allocateSet(device, scene->pool, pipelines.scene_set_layout));
  LFM_RETURN_IF_ERROR(writeSceneSet(device, scene));
  for (const AtlasPair& pair : scene->pairs) {
    LFM_ASSIGN_OR_RETURN(VkDescriptorSet set, allocateSet(device, scene->pool, pipelines.pair_set_layout));
    const VkDescriptorImageInfo images[2] = {atlasImage(scene->textures, pair.surface_atlas),
                                             atlasImage(scene->textures, pair.view_atlas)};
    const VkWriteDescriptorSet writes[2] = {imageWrite(set, LFM_BINDING_SURFACE_ATLAS, 1, &images[0]),
                                            imageWrite(set, LFM_BINDING_VIEW_ATLAS, 1, &images[1])};
    vkUpdateDescriptorSets(device.device, 2, writes, 0, nullptr);
    scene->pair_sets.push_back(set);
  }
  if (fused) {
    LFM_ASSIGN_OR_RETURN(scene->all_atlases_set, allocateSet(device, scene->pool, pipelines.all_atlases_set_layout));
    // Slots past the file's atlases hold the placeholder; the shader never reads them.
    VkDescriptorImageInfo images[LFM_FUSED_MAX_ATLASES];
    for (uint32_t i = 0; i < LFM_FUSED_MAX_ATLASES; ++i) images[i] = atlasImage(scene->textures, i);
    const VkWriteDescriptorSet write =
        imageWrite(scene->all_atlases_set, LFM_BINDING_ALL_ATLASES, LFM_FUSED_MAX_ATLASES, images);
    vkUpdateDescriptorSets(device.device, 1, &write, 0, nullptr);
  }
  const std::optional<std::vector<uint32_t>> slots = directAtlasSlots(scene->tables);
  if (slots && pipelines.view.fused_direct[0] != VK_NULL_HANDLE) {
    LFM_ASSIGN_OR_RETURN(scene->direct_set, allocateSet(device, scene->pool, pipelines.direct_set_layout));
    // A slot no map reads (LFM_NO_ATLAS) gets the placeholder, as atlasImage gives for any id past the atlases.
    VkDescriptorImageInfo images[LFM_DIRECT_SLOTS];
    for (uint32_t i = 0; i < LFM_DIRECT_SLOTS; ++i) images[i] = atlasImage(scene->textures, (*slots)[i]);
    const VkWriteDescriptorSet write = imageWrite(scene->direct_set, LFM_BINDING_DIRECT_ATLASES, LFM_DIRECT_SLOTS, images);
    vkUpdateDescriptorSets(device.device, 1, &write, 0, nullptr);
  }
  return Status::ok();
}

}  // namespace

VkDescriptorSet pairSet(const GpuScene& scene, const AtlasPair& pair) {
  for (size_t i = 0; i < scene.pairs.size(); ++i)
    if (scene.pairs[i] == pair) return scene.pair_sets[i];
  return VK_NULL_HANDLE;
}

namespace {

Status uploadAll(const Device& device, const CommandContext& commands, const Pipelines& pipelines, const LfmFile& file,
                 Bc1Upload bc1, uint64_t timeout_ns, GpuScene* scene) {
  const SceneTables& t = scene->tables;
  LFM_ASSIGN_OR_RETURN(scene->vertices, uploadTable(device, commands, t.vertices, timeout_ns));
  LFM_ASSIGN_OR_RETURN(scene->triangles, uploadTable(device, commands, t.triangles, timeout_ns));
  LFM_ASSIGN_OR_RETURN(scene->diffuse_refs, uploadTable(device, commands, t.diffuse_refs, timeout_ns));
  LFM_ASSIGN_OR_RETURN(scene->surface_refs, uploadTable(device, commands, t.surface_refs, timeout_ns));
  LFM_ASSIGN_OR_RETURN(scene->view_refs, uploadTable(device, commands, t.view_refs, timeout_ns));
  LFM_ASSIGN_OR_RETURN(scene->draw_triangles, uploadTable(device, commands, t.draw_triangles, timeout_ns));
  LFM_ASSIGN_OR_RETURN(scene->atlas_texel_size, uploadTable(device, commands, t.atlas_texel_size, timeout_ns));
  if (!t.normals.empty()) {
    LFM_ASSIGN_OR_RETURN(scene->normals, uploadTable(device, commands, t.normals, timeout_ns));
  }
  LFM_ASSIGN_OR_RETURN(scene->textures, uploadAtlases(device, commands, file.atlases, bc1, timeout_ns));
  return createDescriptors(device, pipelines, scene);
}

}  // namespace

Result<GpuScene> uploadScene(const Device& device, const CommandContext& commands, const Pipelines& pipelines,
                             const LfmFile& file, Bc1Upload bc1, TriangleOrder order, uint64_t timeout_ns) {
  GpuScene scene;
  LFM_ASSIGN_OR_RETURN(scene.tables, buildSceneTables(file, order));
  scene.variant = scene.tables.reflected_terms != 0 ? SceneVariant::Reflect : SceneVariant::View;
  const Status status = uploadAll(device, commands, pipelines, file, bc1, timeout_ns, &scene);
  if (!status.isOk()) {
    destroyScene(device, &scene);
    return status;
  }
  return scene;
}

void destroyScene(const Device& device, GpuScene* scene) {
  if (scene->pool != VK_NULL_HANDLE) vkDestroyDescriptorPool(device.device, scene->pool, nullptr);
  destroyAtlasTextures(device, &scene->textures);
  for (Buffer* b : {&scene->normals, &scene->atlas_texel_size, &scene->draw_triangles, &scene->view_refs,
                    &scene->surface_refs, &scene->diffuse_refs, &scene->triangles, &scene->vertices})
    destroyBuffer(device, b);
  *scene = GpuScene{};
}

}  // namespace lfm::renderer
