#include "app/window_surface.h"

#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>

#include <algorithm>
#include <cstdlib>

#include "renderer/present_target.h"

namespace lfm::app {

namespace {

std::string g_last_glfw_error;  // GLFW reports errors through a callback, on the main thread
bool g_failed_for_display = false;

void recordGlfwError(int, const char* description) { g_last_glfw_error = description ? description : "(unknown)"; }

bool hasDisplayVariable() {
  const char* display = std::getenv("DISPLAY");
  return display && *display;
}

VkSurfaceFormatKHR chooseFormat(const renderer::Device& device, const std::vector<VkSurfaceFormatKHR>& offered,
                                bool* found) {
  // sRGB swapchains show the renderer's sRGB-encoded bytes as they are; RGBA8 UNORM does too
  // (copied bits), B8G8R8A8_UNORM would need a shader pass.
  const VkFormat preferred[] = {VK_FORMAT_B8G8R8A8_SRGB, VK_FORMAT_R8G8B8A8_SRGB, VK_FORMAT_R8G8B8A8_UNORM};
  for (VkFormat format : preferred)
    for (const VkSurfaceFormatKHR& f : offered)
      if (f.format == format && f.colorSpace == VK_COLOR_SPACE_SRGB_NONLINEAR_KHR &&
          renderer::presentFormatSupported(device, format)) {
        *found = true;
        return f;
      }
  *found = false;
  return {};
}

Status createSemaphore(const renderer::Device& device, VkSemaphore* semaphore) {
  VkSemaphoreCreateInfo info{};
  info.sType = VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO;
  LFM_VK_RETURN_IF_ERROR(vkCreateSemaphore(device.device, &info, nullptr, semaphore));
  return Status::ok();
}

Status createSwapchainObjects(const renderer::Device& device, VkSurfaceKHR surface, bool vsync, VkSwapchainKHR old,
                              Swapchain* out) {
  VkSurfaceCapabilitiesKHR caps;
  LFM_VK_RETURN_IF_ERROR(vkGetPhysicalDeviceSurfaceCapabilitiesKHR(device.physical, surface, &caps));
  out->extent = chooseExtent(caps, out->framebuffer_width, out->framebuffer_height);
  if (out->extent.width == 0 || out->extent.height == 0) return Status::ok();  // minimised
  if (!(caps.supportedUsageFlags & VK_IMAGE_USAGE_TRANSFER_DST_BIT))
    return {StatusCode::MissingFeature,
            "the window's swapchain images cannot be transfer destinations, which the renderer copies into"};
  out->can_capture = caps.supportedUsageFlags & VK_IMAGE_USAGE_TRANSFER_SRC_BIT;

  uint32_t count = 0;
  LFM_VK_RETURN_IF_ERROR(vkGetPhysicalDeviceSurfaceFormatsKHR(device.physical, surface, &count, nullptr));
  std::vector<VkSurfaceFormatKHR> formats(count);
  LFM_VK_RETURN_IF_ERROR(vkGetPhysicalDeviceSurfaceFormatsKHR(device.physical, surface, &count, formats.data()));
  bool found = false;
  const VkSurfaceFormatKHR format = chooseFormat(device, formats, &found);
  if (!found)
    return {StatusCode::MissingFeature,
            "the window offers no B8G8R8A8_SRGB, R8G8B8A8_SRGB or R8G8B8A8_UNORM swapchain format the renderer can "
            "present"};
  out->format = format.format;
  LFM_VK_RETURN_IF_ERROR(vkGetPhysicalDeviceSurfacePresentModesKHR(device.physical, surface, &count, nullptr));
  std::vector<VkPresentModeKHR> modes(count);
  LFM_VK_RETURN_IF_ERROR(vkGetPhysicalDeviceSurfacePresentModesKHR(device.physical, surface, &count, modes.data()));
  out->present_mode = choosePresentMode(modes, vsync);

  VkSwapchainCreateInfoKHR info{};
  info.sType = VK_STRUCTURE_TYPE_SWAPCHAIN_CREATE_INFO_KHR;
  info.surface = surface;
  info.minImageCount =
      caps.maxImageCount ? std::min(caps.minImageCount + 1, caps.maxImageCount) : caps.minImageCount + 1;
  info.imageFormat = format.format;
  info.imageColorSpace = format.colorSpace;
  info.imageExtent = out->extent;
  info.imageArrayLayers = 1;
  info.imageUsage = VK_IMAGE_USAGE_TRANSFER_DST_BIT;
  if (out->can_capture) info.imageUsage |= VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
  info.imageSharingMode = VK_SHARING_MODE_EXCLUSIVE;
  info.preTransform = caps.currentTransform;
  info.compositeAlpha = (caps.supportedCompositeAlpha & VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR)
                            ? VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR
                            : VkCompositeAlphaFlagBitsKHR(caps.supportedCompositeAlpha & -caps.supportedCompositeAlpha);
  info.presentMode = out->present_mode;
  info.clipped = VK_TRUE;
  info.oldSwapchain = old;
  LFM_VK_RETURN_IF_ERROR(vkCreateSwapchainKHR(device.device, &info, nullptr, &out->swapchain));
  LFM_VK_RETURN_IF_ERROR(vkGetSwapchainImagesKHR(device.device, out->swapchain, &count, nullptr));
  out->images.resize(count);
  LFM_VK_RETURN_IF_ERROR(vkGetSwapchainImagesKHR(device.device, out->swapchain, &count, out->images.data()));
  out->render_done.assign(count, VK_NULL_HANDLE);
  for (VkSemaphore& semaphore : out->render_done) LFM_RETURN_IF_ERROR(createSemaphore(device, &semaphore));
  out->acquired.assign(renderer::kFramesInFlight, VK_NULL_HANDLE);
  for (VkSemaphore& semaphore : out->acquired) LFM_RETURN_IF_ERROR(createSemaphore(device, &semaphore));
  return Status::ok();
}

Result<SwapchainState> stateOf(VkResult result, const char* what) {
  switch (result) {
    case VK_SUCCESS: return SwapchainState::Ok;
    case VK_SUBOPTIMAL_KHR: return SwapchainState::Suboptimal;
    case VK_ERROR_OUT_OF_DATE_KHR: return SwapchainState::OutOfDate;
    default: return renderer::statusFromVk(result, what);
  }
}

}  // namespace

Status initGlfw() {
  g_failed_for_display = false;
  glfwSetErrorCallback(recordGlfwError);
  // GLFW 3.3 on Debian is X11 only: without DISPLAY it cannot open a window.
  if (!hasDisplayVariable()) {
    g_failed_for_display = true;
    return {StatusCode::Unsupported, "DISPLAY is not set"};
  }
  if (!glfwInit()) {
    g_failed_for_display = true;
    return {StatusCode::Unsupported, "GLFW could not start: " + g_last_glfw_error};
  }
  if (!glfwVulkanSupported()) {
    glfwTerminate();
    return {StatusCode::Unsupported, "GLFW found no Vulkan loader: " + g_last_glfw_error};
  }
  return Status::ok();
}

void terminateGlfw() { glfwTerminate(); }

bool glfwFailedForDisplay() { return g_failed_for_display; }

Result<GLFWwindow*> openWindow(uint32_t width, uint32_t height, const std::string& title) {
  glfwDefaultWindowHints();
  glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);
  glfwWindowHint(GLFW_RESIZABLE, GLFW_TRUE);
  GLFWwindow* window = glfwCreateWindow(int(width), int(height), title.c_str(), nullptr, nullptr);
  if (!window) return Status(StatusCode::Internal, "cannot open a window: " + g_last_glfw_error);
  return window;
}

std::vector<std::string> requiredInstanceExtensions() {
  uint32_t count = 0;
  const char** names = glfwGetRequiredInstanceExtensions(&count);
  std::vector<std::string> out;
  for (uint32_t i = 0; names && i < count; ++i) out.emplace_back(names[i]);
  return out;
}

Result<VkSurfaceKHR> createWindowSurface(VkInstance instance, GLFWwindow* window) {
  VkSurfaceKHR surface = VK_NULL_HANDLE;
  const VkResult result = glfwCreateWindowSurface(instance, window, nullptr, &surface);
  if (result != VK_SUCCESS)
    return renderer::statusFromVk(result, "glfwCreateWindowSurface (" + g_last_glfw_error + ")");
  return surface;
}

VkPresentModeKHR choosePresentMode(const std::vector<VkPresentModeKHR>& offered, bool vsync) {
  if (vsync) return VK_PRESENT_MODE_FIFO_KHR;  // every implementation offers it
  for (VkPresentModeKHR wanted : {VK_PRESENT_MODE_MAILBOX_KHR, VK_PRESENT_MODE_IMMEDIATE_KHR})
    if (std::find(offered.begin(), offered.end(), wanted) != offered.end()) return wanted;
  return VK_PRESENT_MODE_FIFO_KHR;
}

VkExtent2D chooseExtent(const VkSurfaceCapabilitiesKHR& caps, int framebuffer_width, int framebuffer_height) {
  if (framebuffer_width <= 0 || framebuffer_height <= 0) return {0, 0};
  if (caps.currentExtent.width != UINT32_MAX) return caps.currentExtent;  // may be 0 × 0 while minimised
  return {std::clamp(uint32_t(framebuffer_width), caps.minImageExtent.width, caps.maxImageExtent.width),
          std::clamp(uint32_t(framebuffer_height), caps.minImageExtent.height, caps.maxImageExtent.height)};
}

Result<Swapchain> createSwapchain(const renderer::Device& device, VkSurfaceKHR surface, GLFWwindow* window, bool vsync,
                                  Swapchain* old) {
  Swapchain out;
  glfwGetFramebufferSize(window, &out.framebuffer_width, &out.framebuffer_height);
  const Status status = createSwapchainObjects(device, surface, vsync, old ? old->swapchain : VK_NULL_HANDLE, &out);
  if (old) destroySwapchain(device, old);  // retired either way
  if (!status.isOk()) {
    destroySwapchain(device, &out);
    return status;
  }
  return out;
}

void destroySwapchain(const renderer::Device& device, Swapchain* swapchain) {
  for (VkSemaphore semaphore : swapchain->acquired)
    if (semaphore != VK_NULL_HANDLE) vkDestroySemaphore(device.device, semaphore, nullptr);
  for (VkSemaphore semaphore : swapchain->render_done)
    if (semaphore != VK_NULL_HANDLE) vkDestroySemaphore(device.device, semaphore, nullptr);
  if (swapchain->swapchain != VK_NULL_HANDLE) vkDestroySwapchainKHR(device.device, swapchain->swapchain, nullptr);
  *swapchain = Swapchain{};
}

Result<SwapchainState> acquireImage(const renderer::Device& device, const Swapchain& swapchain, uint32_t slot,
                                    uint64_t timeout_ns, uint32_t* image_index) {
  const VkResult result = vkAcquireNextImageKHR(device.device, swapchain.swapchain, timeout_ns, swapchain.acquired[slot],
                                                VK_NULL_HANDLE, image_index);
  if (result == VK_TIMEOUT || result == VK_NOT_READY)
    return Status(StatusCode::Timeout,
                  "no swapchain image became available within " + std::to_string(timeout_ns / 1000000) + " ms");
  return stateOf(result, "vkAcquireNextImageKHR");
}

Result<SwapchainState> presentImage(const renderer::Device& device, const Swapchain& swapchain, uint32_t image_index) {
  VkPresentInfoKHR info{};
  info.sType = VK_STRUCTURE_TYPE_PRESENT_INFO_KHR;
  info.waitSemaphoreCount = 1;
  info.pWaitSemaphores = &swapchain.render_done[image_index];
  info.swapchainCount = 1;
  info.pSwapchains = &swapchain.swapchain;
  info.pImageIndices = &image_index;
  return stateOf(vkQueuePresentKHR(device.queue, &info), "vkQueuePresentKHR");
}

}  // namespace lfm::app
