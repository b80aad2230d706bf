#pragma once
// The .lfm's atlases as sampled images, uploaded once, plus the sampler of
// docs/light-field-maps.md (linear, no mips, clamp to edge).

#include <vector>

#include "lfmformat/model.h"
#include "renderer/gpu_memory.h"

namespace lfm::renderer {

struct AtlasTextures {
  std::vector<Image> atlases;  // atlas-id order, SHADER_READ_ONLY_OPTIMAL
  Image placeholder;           // 1 × 1, bound to the descriptor slots no atlas fills
  VkSampler sampler = VK_NULL_HANDLE;
};

enum class Bc1Upload {
  Auto,           // preferredBc1Upload(device)
  Native,         // BC1_RGB_UNORM_BLOCK; MissingFeature when the device cannot sample it
  DecodeToRgba8,  // decodeBc1ToRgba8 on the CPU, uploaded as R8G8B8A8_UNORM
};

// Native on a GPU that samples BC1 (DeviceCapabilities::bc1_sampling); DecodeToRgba8 on CPU
// rasterisers, where sampling BC1 is slower than RGBA8, and on devices without BC1 sampling.
Bc1Upload preferredBc1Upload(const Device& device);

// RGBA16F → R16G16B16A16_SFLOAT, RGBA8 → R8G8B8A8_UNORM, BC1 per `bc1` (texels as stored; the
// scale/bias are applied in the shader).
Result<AtlasTextures> uploadAtlases(const Device& device, const CommandContext& commands,
                                    const std::vector<Atlas>& atlases, Bc1Upload bc1, uint64_t timeout_ns);
void destroyAtlasTextures(const Device& device, AtlasTextures* textures);

// Copies `bytes` into a new device-local buffer with `usage` (plus TRANSFER_DST) through a
// staging buffer, waiting for the copy. size > 0.
Result<Buffer> uploadBuffer(const Device& device, const CommandContext& commands, const void* bytes, VkDeviceSize size,
                            VkBufferUsageFlags usage, uint64_t timeout_ns);

}  // namespace lfm::renderer
