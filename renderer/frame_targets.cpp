#include "renderer/frame_targets.h"

#include <algorithm>
#include <cstdio>
#include <string>

#include "renderer/gpu_layout.h"

namespace lfm::renderer {

namespace {

// Bytes per texel of the formats the targets use.
constexpr uint64_t texelBytes(VkFormat format) {
  switch (format) {
    case VK_FORMAT_R16G16B16A16_SFLOAT: return 8;
    case VK_FORMAT_D32_SFLOAT:
    case VK_FORMAT_R8G8B8A8_SRGB: return 4;
    default: return 0;
  }
}
static_assert(texelBytes(kAccumulationFormat) && texelBytes(kDepthFormat) && texelBytes(kOutputFormat),
              "texelBytes must know every target format");

// Images, then the accumulation and output readback buffers.
constexpr uint64_t kTargetBytesPerPixel = texelBytes(kAccumulationFormat) + texelBytes(kDepthFormat) +
                                          texelBytes(kOutputFormat) + texelBytes(kAccumulationFormat) +
                                          texelBytes(kOutputFormat);

std::string gib(uint64_t bytes) {
  char text[32];
  std::snprintf(text, sizeof text, "%.2f GiB", double(bytes) / double(1ull << 30));
  return text;
}

std::string sizeText(uint32_t width, uint32_t height) { return std::to_string(width) + "x" + std::to_string(height); }

uint64_t largestDeviceLocalHeap(const VkPhysicalDeviceMemoryProperties& memory) {
  uint64_t largest = 0;
  for (uint32_t i = 0; i < memory.memoryHeapCount; ++i) {
    if (memory.memoryHeaps[i].flags & VK_MEMORY_HEAP_DEVICE_LOCAL_BIT)
      largest = std::max<uint64_t>(largest, memory.memoryHeaps[i].size);
  }
  return largest;
}

Status checkFrameSides(const Device& device, uint32_t width, uint32_t height) {
  const VkPhysicalDeviceLimits& limits = device.properties.limits;
  const uint32_t max_width = std::min(limits.maxImageDimension2D, limits.maxFramebufferWidth);
  const uint32_t max_height = std::min(limits.maxImageDimension2D, limits.maxFramebufferHeight);
  if (width >= 1 && height >= 1 && width <= max_width && height <= max_height) return Status::ok();
  return Status(StatusCode::InvalidArgument,
                "frame size " + sizeText(width, height) + " is outside 1x1 … " + sizeText(max_width, max_height) +
                    ", the largest image \"" + device.properties.deviceName + "\" renders into (maxImageDimension2D " +
                    std::to_string(limits.maxImageDimension2D) + ", maxFramebufferWidth " +
                    std::to_string(limits.maxFramebufferWidth) + ", maxFramebufferHeight " +
                    std::to_string(limits.maxFramebufferHeight) + ")");
}

Status checkFrameMemory(const Device& device, uint32_t width, uint32_t height) {
  const uint64_t heap = largestDeviceLocalHeap(device.memory);
  const uint64_t share = heap / 2;
  const uint64_t needed = frameTargetBytes(width, height);
  if (needed <= share) return Status::ok();
  const std::string what = std::to_string(kTargetBytesPerPixel) +
                           " bytes per pixel: RGBA16F accumulation, D32 depth, RGBA8 output and their readback buffers";
  const std::string limit = "half the largest device-local heap of \"" + std::string(device.properties.deviceName) +
                            "\" (" + gib(share) + " of " + gib(heap) + "; the scene and the driver need the rest)";
  const std::string fits = std::to_string(share / kTargetBytesPerPixel / 1000000) + " million pixels";
  return Status(StatusCode::InvalidArgument, "frame size " + sizeText(width, height) + " needs " + gib(needed) +
                                                 " of device memory for its targets (" + what + "), more than " +
                                                 limit + "; at most " + fits + " fit");
}

Status createAll(const Device& device, const Pipelines& pipelines, FrameTargets* t) {
  LFM_ASSIGN_OR_RETURN(t->accumulation, createImage(device, t->width, t->height, kAccumulationFormat,
                                                    VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT |
                                                        VK_IMAGE_USAGE_TRANSFER_SRC_BIT));
  LFM_ASSIGN_OR_RETURN(
      t->depth, createImage(device, t->width, t->height, kDepthFormat, VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT));
  LFM_ASSIGN_OR_RETURN(t->output, createImage(device, t->width, t->height, kOutputFormat,
                                              VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT));
  const VkDeviceSize pixels = VkDeviceSize(t->width) * t->height;
  LFM_ASSIGN_OR_RETURN(t->accumulation_readback, createBuffer(device, pixels * texelBytes(kAccumulationFormat),
                                                              VK_BUFFER_USAGE_TRANSFER_DST_BIT, true));
  LFM_ASSIGN_OR_RETURN(t->output_readback, createBuffer(device, pixels * texelBytes(kOutputFormat),
                                                        VK_BUFFER_USAGE_TRANSFER_DST_BIT, true));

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

uint64_t frameTargetBytes(uint32_t width, uint32_t height) { return uint64_t(width) * height * kTargetBytesPerPixel; }

Status checkFrameSize(const Device& device, uint32_t width, uint32_t height) {
  LFM_RETURN_IF_ERROR(checkFrameSides(device, width, height));
  return checkFrameMemory(device, width, height);
}

Result<FrameTargets> createFrameTargets(const Device& device, const Pipelines& pipelines, uint32_t width,
                                        uint32_t height) {
  LFM_RETURN_IF_ERROR(checkFrameSize(device, width, height));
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
