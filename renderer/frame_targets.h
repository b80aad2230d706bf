#pragma once
// The offscreen images of one frame size: RGBA16F accumulation, D32 depth, RGBA8 sRGB output,
// host-visible readback buffers for the first and last, and the resolve pass's descriptor set.

#include <cstdint>

#include "renderer/gpu_memory.h"
#include "renderer/pipelines.h"

namespace lfm::renderer {

struct FrameTargets {
  uint32_t width = 0, height = 0;
  Image accumulation, depth, output;
  Buffer accumulation_readback;        // width × height × 8 bytes (RGBA16F)
  Buffer output_readback;              // width × height × 4 bytes (RGBA8, sRGB-encoded)
  VkSampler sampler = VK_NULL_HANDLE;  // nearest; the resolve reads texels with texelFetch
  VkDescriptorPool pool = VK_NULL_HANDLE;
  VkDescriptorSet resolve_set = VK_NULL_HANDLE;
};

// width, height: 1 … the device's maxImageDimension2D (InvalidArgument otherwise).
Result<FrameTargets> createFrameTargets(const Device& device, const Pipelines& pipelines, uint32_t width,
                                        uint32_t height);
void destroyFrameTargets(const Device& device, FrameTargets* targets);

}  // namespace lfm::renderer
