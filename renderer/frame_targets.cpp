#include "renderer/frame_targets.h"

#include <string>

#include "renderer/gpu_layout.h"

namespace lfm::renderer {

namespace {

Status createAll(const Device& device, const Pipelines& pipelines, FrameTargets* t) {
  LFM_ASSIGN_OR_RETURN(t->accumulation, createImage(device, t->width, t->height, kAccumulationFormat,
                                                    VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT |
                                                        VK_IMAGE_USAGE_TRANSFER_SRC_BIT));
  LFM_ASSIGN_OR_RETURN(
      t->depth, createImage(device, t->width, t->height, kDepthFormat, VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT));
  LFM_ASSIGN_OR_RETURN(t->output, createImage(device, t->width, t->height, kOutputFormat,
                                              VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT));
  const VkDeviceSize pixels = VkDeviceSize(t->width) * t->height;
  LFM_ASSIGN_OR_RETURN(t->accumulation_readback,
                       createBuffer(device, pixels * 8, VK_BUFFER_USAGE_TRANSFER_DST_BIT, true));
  LFM_ASSIGN_OR_RETURN(t->output_readback, createBuffer(device, pixels * 4, VK_BUFFER_USAGE_TRANSFER_DST_BIT, true));

  VkSamplerCreateInfo sampler{};
  sampler.sType = VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO;
  sampler.magFilter = sampler.minFilter = VK_FILTER_NEAREST;
  sampler.addressModeU = sampler.addressModeV = sampler.addressModeW = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
  LFM_VK_RETURN_IF_ERROR(vkCreateSampler(device.device, &sampler, nullptr, &t->sampler));
  const VkDescriptorPoolSize size{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1};
  VkDescriptorPoolCreateInfo pool{};
  pool.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO;
  pool.maxSets = 1;
  pool.poolSizeCount = 1;
  pool.pPoolSizes = &size;
  LFM_VK_RETURN_IF_ERROR(vkCreateDescriptorPool(device.device, &pool, nullptr, &t->pool));
  VkDescriptorSetAllocateInfo alloc{};
  alloc.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO;
  alloc.descriptorPool = t->pool;
  alloc.descriptorSetCount = 1;
  alloc.pSetLayouts = &pipelines.resolve_set_layout;
  LFM_VK_RETURN_IF_ERROR(vkAllocateDescriptorSets(device.device, &alloc, &t->resolve_set));
  const VkDescriptorImageInfo image{t->sampler, t->accumulation.view, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
  VkWriteDescriptorSet write{};
  write.sType = VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET;
  write.dstSet = t->resolve_set;
  write.dstBinding = LFM_BINDING_ACCUMULATION;
  write.descriptorCount = 1;
  write.descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
  write.pImageInfo = &image;
  vkUpdateDescriptorSets(device.device, 1, &write, 0, nullptr);
  return Status::ok();
}

}  // namespace

Result<FrameTargets> createFrameTargets(const Device& device, const Pipelines& pipelines, uint32_t width,
                                        uint32_t height) {
  const uint32_t limit = device.properties.limits.maxImageDimension2D;
  if (width == 0 || height == 0 || width > limit || height > limit)
    return Status(StatusCode::InvalidArgument, "frame size " + std::to_string(width) + "x" + std::to_string(height) +
                                                   " is outside 1 … " + std::to_string(limit));
  FrameTargets t;
  t.width = width;
  t.height = height;
  const Status status = createAll(device, pipelines, &t);
  if (!status.isOk()) {
    destroyFrameTargets(device, &t);
    return status;
  }
  return t;
}

void destroyFrameTargets(const Device& device, FrameTargets* t) {
  if (t->pool != VK_NULL_HANDLE) vkDestroyDescriptorPool(device.device, t->pool, nullptr);
  if (t->sampler != VK_NULL_HANDLE) vkDestroySampler(device.device, t->sampler, nullptr);
  destroyBuffer(device, &t->output_readback);
  destroyBuffer(device, &t->accumulation_readback);
  destroyImage(device, &t->output);
  destroyImage(device, &t->depth);
  destroyImage(device, &t->accumulation);
  *t = FrameTargets{};
}

}  // namespace lfm::renderer
