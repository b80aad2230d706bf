#pragma once
// Buffers, images and one-shot command submission: plain structs with paired create/destroy
// functions. Each resource has its own allocation (the renderer makes a few dozen at most).

#include <cstdint>

#include <vulkan/vulkan.h>

#include "renderer/device.h"
#include "renderer/vk_status.h"

namespace lfm::renderer {

struct Buffer {
  VkBuffer buffer = VK_NULL_HANDLE;
  VkDeviceMemory memory = VK_NULL_HANDLE;
  VkDeviceSize size = 0;
  void* mapped = nullptr;  // host-visible buffers stay mapped for their lifetime
};

// host_visible: HOST_VISIBLE | HOST_COHERENT memory, mapped; else DEVICE_LOCAL. size > 0.
Result<Buffer> createBuffer(const Device& device, VkDeviceSize size, VkBufferUsageFlags usage, bool host_visible);
void destroyBuffer(const Device& device, Buffer* buffer);

struct Image {
  VkImage image = VK_NULL_HANDLE;
  VkDeviceMemory memory = VK_NULL_HANDLE;
  VkImageView view = VK_NULL_HANDLE;
  VkFormat format = VK_FORMAT_UNDEFINED;
  uint32_t width = 0, height = 0;
  VkDeviceSize bytes = 0;  // the memory allocated for it
};

// A device-local 2D image with one mip level and layer, and a view of it (colour or depth aspect
// by format), in layout UNDEFINED.
Result<Image> createImage(const Device& device, uint32_t width, uint32_t height, VkFormat format,
                          VkImageUsageFlags usage);
void destroyImage(const Device& device, Image* image);

// A command pool, one primary command buffer and a fence, for recording and waiting on one
// submission at a time.
struct CommandContext {
  VkCommandPool pool = VK_NULL_HANDLE;
  VkCommandBuffer commands = VK_NULL_HANDLE;
  VkFence fence = VK_NULL_HANDLE;
};

Result<CommandContext> createCommandContext(const Device& device);
void destroyCommandContext(const Device& device, CommandContext* context);

// Resets the command buffer and begins recording (one-time submit).
Status beginCommands(const Device& device, const CommandContext& context);
// Ends recording, submits, and waits for the fence at most timeout_ns (Timeout when it passes,
// DeviceLost when the driver says so). The fence is reset before the submission.
Status submitAndWait(const Device& device, const CommandContext& context, uint64_t timeout_ns);

// Makes transfer writes of `src_stage` visible to host reads (after a copy into a readback buffer).
void hostReadBarrier(VkCommandBuffer commands, VkPipelineStageFlags2 src_stage);

// A synchronization2 image layout transition of the whole image (one dependency).
void transitionImage(VkCommandBuffer commands, VkImage image, VkImageAspectFlags aspect, VkImageLayout from,
                     VkImageLayout to, VkPipelineStageFlags2 src_stage, VkAccessFlags2 src_access,
                     VkPipelineStageFlags2 dst_stage, VkAccessFlags2 dst_access);

}  // namespace lfm::renderer
