#include "renderer/atlas_textures.h"

#include <cstring>
#include <string>

#include "lfmformat/bc1_decode.h"

namespace lfm::renderer {

Bc1Upload preferredBc1Upload(const Device& device) {
  // Measured (docs/results.md): lavapipe decodes a BC1 block per fetch in the shader, so RGBA8
  // renders 1.3-1.8x faster there; GPUs sample BC1 in hardware and save bandwidth.
  const bool cpu = device.properties.deviceType == VK_PHYSICAL_DEVICE_TYPE_CPU;
  return device.capabilities.bc1_sampling && !cpu ? Bc1Upload::Native : Bc1Upload::DecodeToRgba8;
}

namespace {

bool nativeBc1(const Device& device, Bc1Upload bc1) {
  return bc1 == Bc1Upload::Native || (bc1 == Bc1Upload::Auto && preferredBc1Upload(device) == Bc1Upload::Native);
}

Result<VkFormat> vulkanFormat(const Device& device, const Atlas& atlas, size_t index, Bc1Upload bc1) {
  switch (atlas.format) {
    case TexelFormat::Rgba16f: return VK_FORMAT_R16G16B16A16_SFLOAT;
    case TexelFormat::Rgba8: return VK_FORMAT_R8G8B8A8_UNORM;
    case TexelFormat::Bc1Rgb:
      if (!nativeBc1(device, bc1)) return VK_FORMAT_R8G8B8A8_UNORM;
      if (!device.capabilities.bc1_sampling)
        return Status(StatusCode::MissingFeature,
                      std::string("atlas ") + std::to_string(index) + " is BC1 and \"" + device.properties.deviceName +
                          "\" cannot sample BC1_RGB_UNORM_BLOCK (textureCompressionBC); upload it decoded");
      return VK_FORMAT_BC1_RGB_UNORM_BLOCK;
  }
  return Status(StatusCode::InvalidData, "atlas " + std::to_string(index) + " has an unknown format");
}

// Copies texels from a staging buffer into a fresh image and leaves it ready for sampling.
Status uploadImage(const Device& device, const CommandContext& commands, const void* texels, VkDeviceSize bytes,
                   Image* image, uint64_t timeout_ns) {
  LFM_ASSIGN_OR_RETURN(Buffer staging, createBuffer(device, bytes, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, true));
  std::memcpy(staging.mapped, texels, bytes);
  Status status = beginCommands(device, commands);
  if (status.isOk()) {
    transitionImage(commands.commands, image->image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                    VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_PIPELINE_STAGE_2_NONE, VK_ACCESS_2_NONE,
                    VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT);
    VkBufferImageCopy region{};
    region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    region.imageExtent = {image->width, image->height, 1};
    vkCmdCopyBufferToImage(commands.commands, staging.buffer, image->image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1,
                           &region);
    transitionImage(commands.commands, image->image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                    VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_PIPELINE_STAGE_2_COPY_BIT,
                    VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                    VK_ACCESS_2_SHADER_SAMPLED_READ_BIT);
    status = submitAndWait(device, commands, timeout_ns);
  }
  destroyBuffer(device, &staging);
  return status;
}

Result<Image> uploadAtlas(const Device& device, const CommandContext& commands, VkFormat format, uint32_t width,
                          uint32_t height, const void* texels, VkDeviceSize bytes, uint64_t timeout_ns) {
  LFM_ASSIGN_OR_RETURN(Image image, createImage(device, width, height, format,
                                                VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT));
  const Status status = uploadImage(device, commands, texels, bytes, &image, timeout_ns);
  if (!status.isOk()) {
    destroyImage(device, &image);
    return status;
  }
  return image;
}

}  // namespace

Result<AtlasTextures> uploadAtlases(const Device& device, const CommandContext& commands,
                                    const std::vector<Atlas>& atlases, Bc1Upload bc1, uint64_t timeout_ns) {
  AtlasTextures out;
  auto fail = [&](const Status& status) {
    destroyAtlasTextures(device, &out);
    return status;
  };
  VkSamplerCreateInfo sampler{};
  sampler.sType = VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO;
  sampler.magFilter = sampler.minFilter = VK_FILTER_LINEAR;
  sampler.mipmapMode = VK_SAMPLER_MIPMAP_MODE_NEAREST;
  sampler.addressModeU = sampler.addressModeV = sampler.addressModeW = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
  sampler.maxLod = 0.0f;
  const VkResult created = vkCreateSampler(device.device, &sampler, nullptr, &out.sampler);
  if (created != VK_SUCCESS) return fail(statusFromVk(created, "vkCreateSampler"));

  const uint8_t black[4] = {0, 0, 0, 255};
  Result<Image> placeholder =
      uploadAtlas(device, commands, VK_FORMAT_R8G8B8A8_UNORM, 1, 1, black, sizeof(black), timeout_ns);
  if (!placeholder.isOk()) return fail(placeholder.status());
  out.placeholder = placeholder.value();
  for (size_t i = 0; i < atlases.size(); ++i) {
    const Atlas& atlas = atlases[i];
    Result<VkFormat> format = vulkanFormat(device, atlas, i, bc1);
    if (!format.isOk()) return fail(format.status());
    std::vector<uint8_t> decoded;
    if (atlas.format == TexelFormat::Bc1Rgb && format.value() == VK_FORMAT_R8G8B8A8_UNORM)
      decoded = decodeBc1ToRgba8(atlas.texels, atlas.width, atlas.height);
    const std::vector<uint8_t>& texels = decoded.empty() ? atlas.texels : decoded;
    Result<Image> image = uploadAtlas(device, commands, format.value(), atlas.width, atlas.height, texels.data(),
                                      texels.size(), timeout_ns);
    if (!image.isOk()) return fail(image.status());
    out.atlases.push_back(image.value());
  }
  return out;
}

void destroyAtlasTextures(const Device& device, AtlasTextures* textures) {
  for (size_t i = textures->atlases.size(); i-- > 0;) destroyImage(device, &textures->atlases[i]);
  destroyImage(device, &textures->placeholder);
  if (textures->sampler != VK_NULL_HANDLE) vkDestroySampler(device.device, textures->sampler, nullptr);
  *textures = AtlasTextures{};
}

Result<Buffer> uploadBuffer(const Device& device, const CommandContext& commands, const void* bytes, VkDeviceSize size,
                            VkBufferUsageFlags usage, uint64_t timeout_ns) {
  LFM_ASSIGN_OR_RETURN(Buffer staging, createBuffer(device, size, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, true));
  std::memcpy(staging.mapped, bytes, size);
  Result<Buffer> target = createBuffer(device, size, usage | VK_BUFFER_USAGE_TRANSFER_DST_BIT, false);
  Status status = target.isOk() ? beginCommands(device, commands) : target.status();
  if (status.isOk()) {
    const VkBufferCopy region{0, 0, size};
    vkCmdCopyBuffer(commands.commands, staging.buffer, target.value().buffer, 1, &region);
    VkMemoryBarrier2 barrier{};
    barrier.sType = VK_STRUCTURE_TYPE_MEMORY_BARRIER_2;
    barrier.srcStageMask = VK_PIPELINE_STAGE_2_COPY_BIT;
    barrier.srcAccessMask = VK_ACCESS_2_TRANSFER_WRITE_BIT;
    barrier.dstStageMask = VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT | VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT;
    barrier.dstAccessMask = VK_ACCESS_2_SHADER_STORAGE_READ_BIT;
    VkDependencyInfo dependency{};
    dependency.sType = VK_STRUCTURE_TYPE_DEPENDENCY_INFO;
    dependency.memoryBarrierCount = 1;
    dependency.pMemoryBarriers = &barrier;
    vkCmdPipelineBarrier2(commands.commands, &dependency);
    status = submitAndWait(device, commands, timeout_ns);
  }
  destroyBuffer(device, &staging);
  if (!status.isOk()) {
    if (target.isOk()) destroyBuffer(device, &target.value());
    return status;
  }
  return target.value();
}

}  // namespace lfm::renderer
