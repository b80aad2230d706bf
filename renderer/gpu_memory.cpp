#include "renderer/gpu_memory.h"

namespace lfm::renderer {

namespace {

Result<uint32_t> memoryType(const Device& device, uint32_t allowed, VkMemoryPropertyFlags wanted) {
  for (uint32_t i = 0; i < device.memory.memoryTypeCount; ++i)
    if ((allowed & (1u << i)) && (device.memory.memoryTypes[i].propertyFlags & wanted) == wanted) return i;
  return Status(StatusCode::MissingFeature, "no memory type with properties " + std::to_string(wanted));
}

Result<VkDeviceMemory> allocate(const Device& device, const VkMemoryRequirements& needs, VkMemoryPropertyFlags wanted) {
  LFM_ASSIGN_OR_RETURN(uint32_t type, memoryType(device, needs.memoryTypeBits, wanted));
  VkMemoryAllocateInfo info{};
  info.sType = VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO;
  info.allocationSize = needs.size;
  info.memoryTypeIndex = type;
  VkDeviceMemory memory = VK_NULL_HANDLE;
  LFM_VK_RETURN_IF_ERROR(vkAllocateMemory(device.device, &info, nullptr, &memory));
  return memory;
}

bool isDepth(VkFormat format) { return format == VK_FORMAT_D32_SFLOAT; }

}  // namespace

Result<Buffer> createBuffer(const Device& device, VkDeviceSize size, VkBufferUsageFlags usage, bool host_visible) {
  Buffer out;
  out.size = size;
  VkBufferCreateInfo info{};
  info.sType = VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO;
  info.size = size;
  info.usage = usage;
  info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
  LFM_VK_RETURN_IF_ERROR(vkCreateBuffer(device.device, &info, nullptr, &out.buffer));
  VkMemoryRequirements needs;
  vkGetBufferMemoryRequirements(device.device, out.buffer, &needs);
  const VkMemoryPropertyFlags wanted = host_visible
                                           ? VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT
                                           : VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT;
  Result<VkDeviceMemory> memory = allocate(device, needs, wanted);
  if (!memory.isOk()) {
    destroyBuffer(device, &out);
    return memory.status();
  }
  out.memory = memory.value();
  VkResult result = vkBindBufferMemory(device.device, out.buffer, out.memory, 0);
  if (result == VK_SUCCESS && host_visible) result = vkMapMemory(device.device, out.memory, 0, size, 0, &out.mapped);
  if (result != VK_SUCCESS) {
    destroyBuffer(device, &out);
    return statusFromVk(result, "binding or mapping buffer memory");
  }
  return out;
}

void destroyBuffer(const Device& device, Buffer* buffer) {
  if (buffer->buffer != VK_NULL_HANDLE) vkDestroyBuffer(device.device, buffer->buffer, nullptr);
  if (buffer->memory != VK_NULL_HANDLE) vkFreeMemory(device.device, buffer->memory, nullptr);  // unmaps
  *buffer = Buffer{};
}

Result<Image> createImage(const Device& device, uint32_t width, uint32_t height, VkFormat format,
                          VkImageUsageFlags usage) {
  Image out;
  out.format = format;
  out.width = width;
  out.height = height;
  VkImageCreateInfo info{};
  info.sType = VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO;
  info.imageType = VK_IMAGE_TYPE_2D;
  info.format = format;
  info.extent = {width, height, 1};
  info.mipLevels = 1;
  info.arrayLayers = 1;
  info.samples = VK_SAMPLE_COUNT_1_BIT;
  info.tiling = VK_IMAGE_TILING_OPTIMAL;
  info.usage = usage;
  info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
  info.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
  LFM_VK_RETURN_IF_ERROR(vkCreateImage(device.device, &info, nullptr, &out.image));
  VkMemoryRequirements needs;
  vkGetImageMemoryRequirements(device.device, out.image, &needs);
  Result<VkDeviceMemory> memory = allocate(device, needs, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
  if (!memory.isOk()) {
    destroyImage(device, &out);
    return memory.status();
  }
  out.memory = memory.value();
  out.bytes = needs.size;
  VkResult result = vkBindImageMemory(device.device, out.image, out.memory, 0);
  if (result == VK_SUCCESS) {
    VkImageViewCreateInfo view{};
    view.sType = VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO;
    view.image = out.image;
    view.viewType = VK_IMAGE_VIEW_TYPE_2D;
    view.format = format;
    view.subresourceRange = {
        isDepth(format) ? VkImageAspectFlags(VK_IMAGE_ASPECT_DEPTH_BIT) : VkImageAspectFlags(VK_IMAGE_ASPECT_COLOR_BIT),
        0, 1, 0, 1};
    result = vkCreateImageView(device.device, &view, nullptr, &out.view);
  }
  if (result != VK_SUCCESS) {
    destroyImage(device, &out);
    return statusFromVk(result, "binding image memory or creating its view");
  }
  return out;
}

void destroyImage(const Device& device, Image* image) {
  if (image->view != VK_NULL_HANDLE) vkDestroyImageView(device.device, image->view, nullptr);
  if (image->image != VK_NULL_HANDLE) vkDestroyImage(device.device, image->image, nullptr);
  if (image->memory != VK_NULL_HANDLE) vkFreeMemory(device.device, image->memory, nullptr);
  *image = Image{};
}

Result<CommandContext> createCommandContext(const Device& device) {
  CommandContext out;
  VkCommandPoolCreateInfo pool{};
  pool.sType = VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO;
  pool.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
  pool.queueFamilyIndex = device.queue_family;
  LFM_VK_RETURN_IF_ERROR(vkCreateCommandPool(device.device, &pool, nullptr, &out.pool));
  VkCommandBufferAllocateInfo alloc{};
  alloc.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO;
  alloc.commandPool = out.pool;
  alloc.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
  alloc.commandBufferCount = 1;
  VkResult result = vkAllocateCommandBuffers(device.device, &alloc, &out.commands);
  if (result == VK_SUCCESS) {
    VkFenceCreateInfo fence{};
    fence.sType = VK_STRUCTURE_TYPE_FENCE_CREATE_INFO;
    result = vkCreateFence(device.device, &fence, nullptr, &out.fence);
  }
  if (result != VK_SUCCESS) {
    destroyCommandContext(device, &out);
    return statusFromVk(result, "allocating a command buffer or fence");
  }
  return out;
}

void destroyCommandContext(const Device& device, CommandContext* context) {
  if (context->fence != VK_NULL_HANDLE) vkDestroyFence(device.device, context->fence, nullptr);
  if (context->pool != VK_NULL_HANDLE) vkDestroyCommandPool(device.device, context->pool, nullptr);  // frees commands
  *context = CommandContext{};
}

Status beginCommands(const Device&, const CommandContext& context) {
  LFM_VK_RETURN_IF_ERROR(vkResetCommandBuffer(context.commands, 0));
  VkCommandBufferBeginInfo begin{};
  begin.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO;
  begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  LFM_VK_RETURN_IF_ERROR(vkBeginCommandBuffer(context.commands, &begin));
  return Status::ok();
}

Status submitAndWait(const Device& device, const CommandContext& context, uint64_t timeout_ns) {
  LFM_VK_RETURN_IF_ERROR(vkEndCommandBuffer(context.commands));
  LFM_VK_RETURN_IF_ERROR(vkResetFences(device.device, 1, &context.fence));
  VkCommandBufferSubmitInfo commands{};
  commands.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO;
  commands.commandBuffer = context.commands;
  VkSubmitInfo2 submit{};
  submit.sType = VK_STRUCTURE_TYPE_SUBMIT_INFO_2;
  submit.commandBufferInfoCount = 1;
  submit.pCommandBufferInfos = &commands;
  LFM_VK_RETURN_IF_ERROR(vkQueueSubmit2(device.queue, 1, &submit, context.fence));
  const VkResult waited = vkWaitForFences(device.device, 1, &context.fence, VK_TRUE, timeout_ns);
  if (waited == VK_TIMEOUT)
    return {StatusCode::Timeout,
            "the GPU did not finish a submission within " + std::to_string(timeout_ns / 1000000) + " ms"};
  if (waited != VK_SUCCESS) return statusFromVk(waited, "vkWaitForFences");
  return Status::ok();
}

void hostReadBarrier(VkCommandBuffer commands, VkPipelineStageFlags2 src_stage) {
  VkMemoryBarrier2 host{};
  host.sType = VK_STRUCTURE_TYPE_MEMORY_BARRIER_2;
  host.srcStageMask = src_stage;
  host.srcAccessMask = VK_ACCESS_2_TRANSFER_WRITE_BIT;
  host.dstStageMask = VK_PIPELINE_STAGE_2_HOST_BIT;
  host.dstAccessMask = VK_ACCESS_2_HOST_READ_BIT;
  VkDependencyInfo dependency{};
  dependency.sType = VK_STRUCTURE_TYPE_DEPENDENCY_INFO;
  dependency.memoryBarrierCount = 1;
  dependency.pMemoryBarriers = &host;
  vkCmdPipelineBarrier2(commands, &dependency);
}

void transitionImage(VkCommandBuffer commands, VkImage image, VkImageAspectFlags aspect, VkImageLayout from,
                     VkImageLayout to, VkPipelineStageFlags2 src_stage, VkAccessFlags2 src_access,
                     VkPipelineStageFlags2 dst_stage, VkAccessFlags2 dst_access) {
  VkImageMemoryBarrier2 barrier{};
  barrier.sType = VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER_2;
  barrier.srcStageMask = src_stage;
  barrier.srcAccessMask = src_access;
  barrier.dstStageMask = dst_stage;
  barrier.dstAccessMask = dst_access;
  barrier.oldLayout = from;
  barrier.newLayout = to;
  barrier.srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  barrier.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  barrier.image = image;
  barrier.subresourceRange = {aspect, 0, 1, 0, 1};
  VkDependencyInfo dependency{};
  dependency.sType = VK_STRUCTURE_TYPE_DEPENDENCY_INFO;
  dependency.imageMemoryBarrierCount = 1;
  dependency.pImageMemoryBarriers = &barrier;
  vkCmdPipelineBarrier2(commands, &dependency);
}

}  // namespace lfm::renderer
