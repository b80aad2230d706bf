#include "renderer/present_target.h"

#include <algorithm>
#include <cstddef>
#include <cstring>

#include "renderer/graphics_pipeline.h"
#include "renderer/pipelines.h"

namespace lfm::renderer {

// shaders/lfm_overlay.vert reads location 0 = rect at offset 0 and location 1 = colour at 16.
static_assert(offsetof(OverlayRect, x0) == 0 && offsetof(OverlayRect, colour) == 16);
static_assert(sizeof(OverlayRect) == 32);

namespace {

struct OverlayPush {
  float target_size[2];  // lfm_overlay.vert's push.target_size, pixels
};
static_assert(sizeof(OverlayPush) == 8);

constexpr VkDeviceSize kMinOverlayRects = 1024;  // a few lines of text; grows when exceeded

bool isBgra(VkFormat format) { return format == VK_FORMAT_B8G8R8A8_SRGB || format == VK_FORMAT_B8G8R8A8_UNORM; }

// Same channel order as kOutputFormat: a plain copy moves the sRGB-encoded bytes unchanged.
bool copiesDirectly(VkFormat format) { return format == VK_FORMAT_R8G8B8A8_SRGB || format == VK_FORMAT_R8G8B8A8_UNORM; }

bool hasOptimalFeatures(const Device& device, VkFormat format, VkFormatFeatureFlags needed) {
  VkFormatProperties props;
  vkGetPhysicalDeviceFormatProperties(device.physical, format, &props);
  return (props.optimalTilingFeatures & needed) == needed;
}

Status createAll(const Device& device, PresentTarget* out) {
  const VkPushConstantRange push{VK_SHADER_STAGE_VERTEX_BIT, 0, sizeof(OverlayPush)};
  VkPipelineLayoutCreateInfo layout{};
  layout.sType = VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO;
  layout.pushConstantRangeCount = 1;
  layout.pPushConstantRanges = &push;
  LFM_VK_RETURN_IF_ERROR(vkCreatePipelineLayout(device.device, &layout, nullptr, &out->overlay_layout));
  // Instance-rate rectangles, alpha blending, no depth, into kOutputFormat.
  const VkVertexInputBindingDescription binding{0, sizeof(OverlayRect), VK_VERTEX_INPUT_RATE_INSTANCE};
  const VkVertexInputAttributeDescription attributes[2] = {
      {0, 0, VK_FORMAT_R32G32B32A32_SFLOAT, uint32_t(offsetof(OverlayRect, x0))},
      {1, 0, VK_FORMAT_R32G32B32A32_SFLOAT, uint32_t(offsetof(OverlayRect, colour))}};
  GraphicsPipelineDesc overlay;
  overlay.vertex = ShaderId::OverlayVertex;
  overlay.fragment = ShaderId::OverlayFragment;
  overlay.layout = out->overlay_layout;
  overlay.colour_format = kOutputFormat;
  overlay.vertex_bindings = {&binding, 1};
  overlay.vertex_attributes = attributes;
  overlay.blend = Blend::Alpha;
  LFM_ASSIGN_OR_RETURN(out->overlay, createGraphicsPipeline(device, overlay));
  return Status::ok();
}

// Replaces `buffer` by a larger one when it holds fewer than `bytes` (doubling, so a growing
// overlay does not allocate every frame). The caller guarantees the old one is idle.
Status ensureHostBuffer(const Device& device, Buffer* buffer, VkDeviceSize bytes, VkDeviceSize minimum,
                        VkBufferUsageFlags usage) {
  if (buffer->buffer != VK_NULL_HANDLE && buffer->size >= bytes) return Status::ok();
  VkDeviceSize size = std::max(minimum, buffer->size);
  while (size < bytes) size *= 2;
  destroyBuffer(device, buffer);
  LFM_ASSIGN_OR_RETURN(*buffer, createBuffer(device, size, usage, true));
  return Status::ok();
}

void recordOverlay(VkCommandBuffer commands, const PresentTarget& target, const FrameTargets& t, uint32_t rects) {
  // The resolve pass wrote the output; the overlay blends over it.
  transitionImage(commands, t.output.image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                  VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                  VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                  VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT);
  VkRenderingAttachmentInfo output{};
  output.sType = VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO;
  output.imageView = t.output.view;
  output.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
  output.loadOp = VK_ATTACHMENT_LOAD_OP_LOAD;
  output.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
  VkRenderingInfo rendering{};
  rendering.sType = VK_STRUCTURE_TYPE_RENDERING_INFO;
  rendering.renderArea = {{0, 0}, {t.width, t.height}};
  rendering.layerCount = 1;
  rendering.colorAttachmentCount = 1;
  rendering.pColorAttachments = &output;
  vkCmdBeginRendering(commands, &rendering);
  const VkViewport viewport{0, 0, float(t.width), float(t.height), 0, 1};
  const VkRect2D scissor{{0, 0}, {t.width, t.height}};
  vkCmdSetViewport(commands, 0, 1, &viewport);
  vkCmdSetScissor(commands, 0, 1, &scissor);
  vkCmdBindPipeline(commands, VK_PIPELINE_BIND_POINT_GRAPHICS, target.overlay);
  const OverlayPush push{{float(t.width), float(t.height)}};
  vkCmdPushConstants(commands, target.overlay_layout, VK_SHADER_STAGE_VERTEX_BIT, 0, sizeof(push), &push);
  const VkDeviceSize offset = 0;
  vkCmdBindVertexBuffers(commands, 0, 1, &target.overlay_rects.buffer, &offset);
  vkCmdDraw(commands, 6, rects, 0, 0);
  vkCmdEndRendering(commands);
}

void recordOutputToImage(VkCommandBuffer commands, const FrameTargets& t, const PresentImage& image) {
  const VkImageSubresourceLayers layers{VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
  if (copiesDirectly(image.format)) {
    VkImageCopy region{};
    region.srcSubresource = region.dstSubresource = layers;
    region.extent = {t.width, t.height, 1};
    vkCmdCopyImage(commands, t.output.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, image.image,
                   VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region);
    return;
  }
  // Same size, nearest: each texel is decoded from sRGB and encoded again, which returns its bytes.
  VkImageBlit region{};
  region.srcSubresource = region.dstSubresource = layers;
  region.srcOffsets[1] = {int32_t(t.width), int32_t(t.height), 1};
  region.dstOffsets[1] = region.srcOffsets[1];
  vkCmdBlitImage(commands, t.output.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, image.image,
                 VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region, VK_FILTER_NEAREST);
}

void recordCapture(VkCommandBuffer commands, const PresentTarget& target, const PresentImage& image) {
  transitionImage(commands, image.image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                  VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT,
                  VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_READ_BIT);
  VkBufferImageCopy region{};
  region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
  region.imageExtent = {image.extent.width, image.extent.height, 1};
  vkCmdCopyImageToBuffer(commands, image.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, target.capture.buffer, 1,
                         &region);
  hostReadBarrier(commands, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT);
}

}  // namespace

bool presentFormatSupported(const Device& device, VkFormat format) {
  if (copiesDirectly(format)) return hasOptimalFeatures(device, format, VK_FORMAT_FEATURE_TRANSFER_DST_BIT);
  return format == VK_FORMAT_B8G8R8A8_SRGB &&
         hasOptimalFeatures(device, kOutputFormat, VK_FORMAT_FEATURE_BLIT_SRC_BIT) &&
         hasOptimalFeatures(device, format, VK_FORMAT_FEATURE_BLIT_DST_BIT);
}

Result<PresentTarget> createPresentTarget(const Device& device) {
  PresentTarget out;
  const Status status = createAll(device, &out);
  if (!status.isOk()) {
    destroyPresentTarget(device, &out);
    return status;
  }
  return out;
}

void destroyPresentTarget(const Device& device, PresentTarget* target) {
  destroyBuffer(device, &target->capture);
  destroyBuffer(device, &target->overlay_rects);
  if (target->overlay != VK_NULL_HANDLE) vkDestroyPipeline(device.device, target->overlay, nullptr);
  if (target->overlay_layout != VK_NULL_HANDLE) vkDestroyPipelineLayout(device.device, target->overlay_layout, nullptr);
  *target = PresentTarget{};
}

Status recordPresent(VkCommandBuffer commands, const Device& device, PresentTarget* target, const FrameTargets& t,
                     const PresentImage& image) {
  if (!image.overlay.empty()) {
    LFM_RETURN_IF_ERROR(ensureHostBuffer(device, &target->overlay_rects, image.overlay.size_bytes(),
                                         kMinOverlayRects * sizeof(OverlayRect), VK_BUFFER_USAGE_VERTEX_BUFFER_BIT));
    std::memcpy(target->overlay_rects.mapped, image.overlay.data(), image.overlay.size_bytes());
    recordOverlay(commands, *target, t, uint32_t(image.overlay.size()));
  }
  if (image.capture)
    LFM_RETURN_IF_ERROR(ensureHostBuffer(device, &target->capture,
                                         VkDeviceSize(image.extent.width) * image.extent.height * 4, 4,
                                         VK_BUFFER_USAGE_TRANSFER_DST_BIT));

  transitionImage(commands, t.output.image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                  VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                  VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT,
                  VK_ACCESS_2_TRANSFER_READ_BIT);
  // The source stage is the one the acquire semaphore is waited at, so the layout change waits
  // for the presentation engine to release the image.
  transitionImage(commands, image.image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                  VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_NONE,
                  VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT);
  recordOutputToImage(commands, t, image);
  if (image.capture) recordCapture(commands, *target, image);
  const VkImageLayout last =
      image.capture ? VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL : VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL;
  // Presentation is ordered by the signal semaphore, which waits for all commands.
  transitionImage(commands, image.image, VK_IMAGE_ASPECT_COLOR_BIT, last, VK_IMAGE_LAYOUT_PRESENT_SRC_KHR,
                  VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT,
                  image.capture ? VK_ACCESS_2_NONE : VK_ACCESS_2_TRANSFER_WRITE_BIT,
                  VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, VK_ACCESS_2_NONE);
  return Status::ok();
}

Status submitPresent(const Device& device, VkCommandBuffer commands, VkFence fence, const PresentImage& image) {
  LFM_VK_RETURN_IF_ERROR(vkEndCommandBuffer(commands));
  LFM_VK_RETURN_IF_ERROR(vkResetFences(device.device, 1, &fence));
  VkCommandBufferSubmitInfo command_info{};
  command_info.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO;
  command_info.commandBuffer = commands;
  VkSemaphoreSubmitInfo wait{};
  wait.sType = VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO;
  wait.semaphore = image.wait;
  wait.stageMask = VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT;
  VkSemaphoreSubmitInfo signal{};
  signal.sType = VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO;
  signal.semaphore = image.signal;
  signal.stageMask = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT;
  VkSubmitInfo2 submit{};
  submit.sType = VK_STRUCTURE_TYPE_SUBMIT_INFO_2;
  submit.waitSemaphoreInfoCount = image.wait != VK_NULL_HANDLE ? 1 : 0;
  submit.pWaitSemaphoreInfos = &wait;
  submit.commandBufferInfoCount = 1;
  submit.pCommandBufferInfos = &command_info;
  submit.signalSemaphoreInfoCount = image.signal != VK_NULL_HANDLE ? 1 : 0;
  submit.pSignalSemaphoreInfos = &signal;
  LFM_VK_RETURN_IF_ERROR(vkQueueSubmit2(device.queue, 1, &submit, fence));
  return Status::ok();
}

void copyCapturedPixels(const PresentTarget& target, const PresentImage& image, uint8_t* rgba) {
  const size_t pixels = size_t(image.extent.width) * image.extent.height;
  const auto* bytes = static_cast<const uint8_t*>(target.capture.mapped);
  std::memcpy(rgba, bytes, pixels * 4);
  if (isBgra(image.format))
    for (size_t i = 0; i < pixels; ++i) std::swap(rgba[4 * i], rgba[4 * i + 2]);
}

}  // namespace lfm::renderer
