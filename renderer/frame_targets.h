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

// Bytes the targets of a width × height frame take: the accumulation, depth and output images and
// the two readback buffers, at their formats' texel sizes (the driver's alignment comes on top).
uint64_t frameTargetBytes(uint32_t width, uint32_t height);

// Whether `device` can take a width × height frame. Each side must be 1 … maxImageDimension2D and
// maxFramebufferWidth / Height, and frameTargetBytes at most half the largest device-local heap:
// the scene's textures and the driver need the rest, and a frame far beyond what the device can
// hold ends in a GPU timeout or a lost device (lavapipe) instead of an allocation failure.
// Error: InvalidArgument naming the size, the limit and why.
Status checkFrameSize(const Device& device, uint32_t width, uint32_t height);

// width, height: as checkFrameSize accepts (its InvalidArgument otherwise).
Result<FrameTargets> createFrameTargets(const Device& device, const Pipelines& pipelines, uint32_t width,
                                        uint32_t height);
void destroyFrameTargets(const Device& device, FrameTargets* targets);

}  // namespace lfm::renderer
