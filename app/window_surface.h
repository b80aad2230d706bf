#pragma once
// The viewer's window system side: a GLFW window (X11; Xvfb works), its Vulkan surface and the
// swapchain the renderer draws into (renderer/present_target.h). The renderer owns the surface
// once created (RendererOptions::create_surface); the swapchain and its semaphores are ours.

#include <cstdint>
#include <string>
#include <vector>

#include <vulkan/vulkan.h>

#include "lfmformat/status.h"
#include "renderer/device.h"
#include "renderer/present_target.h"
#include "renderer/vk_status.h"

struct GLFWwindow;

namespace lfm::app {

// glfwInit with an error message a user can act on; "no display" when X11 cannot be opened.
// Pair with terminateGlfw. Errors: Unsupported (no display, or GLFW without Vulkan support).
Status initGlfw();
void terminateGlfw();
// True when the failure of initGlfw was the missing display.
bool glfwFailedForDisplay();

// A resizable window without a client API (Vulkan draws into it). width, height > 0.
Result<GLFWwindow*> openWindow(uint32_t width, uint32_t height, const std::string& title);
// What the instance needs for a surface (glfwGetRequiredInstanceExtensions).
std::vector<std::string> requiredInstanceExtensions();
Result<VkSurfaceKHR> createWindowSurface(VkInstance instance, GLFWwindow* window);

struct Swapchain {
  VkSwapchainKHR swapchain = VK_NULL_HANDLE;  // null while the window is minimised (0 × 0)
  VkFormat format = VK_FORMAT_UNDEFINED;
  VkExtent2D extent{};
  VkPresentModeKHR present_mode = VK_PRESENT_MODE_FIFO_KHR;
  bool can_capture = false;                           // images have TRANSFER_SRC usage (window screenshots)
  std::vector<VkImage> images;                        // owned by the swapchain
  std::vector<VkSemaphore> render_done;               // one per image: reused only once its image is re-acquired
  // One per frame slot (renderer::kFramesInFlight): free again once Renderer::waitForFrameSlot
  // returns that slot, i.e. after the fence of the frame that waited on it.
  std::vector<VkSemaphore> acquired;
  int framebuffer_width = 0, framebuffer_height = 0;  // glfwGetFramebufferSize when created
};

// The present mode: FIFO with vsync; else MAILBOX, then IMMEDIATE, then FIFO, as offered.
VkPresentModeKHR choosePresentMode(const std::vector<VkPresentModeKHR>& offered, bool vsync);
// The extent for a surface's current extent (0xFFFFFFFF: the window decides) and a framebuffer
// size, clamped to the surface's limits; {0, 0} when the framebuffer is empty (minimised).
VkExtent2D chooseExtent(const VkSurfaceCapabilitiesKHR& caps, int framebuffer_width, int framebuffer_height);

// Creates the swapchain for the window's current framebuffer, replacing `old` (which is
// destroyed; the device must be idle). A minimised window gives a Swapchain without handle.
// Errors: MissingFeature (no sRGB 8-bit format the renderer can present, no TRANSFER_DST usage),
// Vulkan failures.
Result<Swapchain> createSwapchain(const renderer::Device& device, VkSurfaceKHR surface, GLFWwindow* window, bool vsync,
                                  Swapchain* old);
void destroySwapchain(const renderer::Device& device, Swapchain* swapchain);

enum class SwapchainState {
  Ok,
  Suboptimal,  // usable for this frame; recreate afterwards
  OutOfDate,   // unusable: recreate before drawing
};

// Acquires the next image, signalling swapchain.acquired[slot] (slot < renderer::kFramesInFlight),
// waiting at most timeout_ns. Errors: Timeout, DeviceLost, Vulkan failures (the state is then
// meaningless).
Result<SwapchainState> acquireImage(const renderer::Device& device, const Swapchain& swapchain, uint32_t slot,
                                    uint64_t timeout_ns, uint32_t* image_index);
// Presents `image_index` once render_done[image_index] is signalled.
Result<SwapchainState> presentImage(const renderer::Device& device, const Swapchain& swapchain, uint32_t image_index);

}  // namespace lfm::app
