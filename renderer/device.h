#pragma once
// Choosing a physical device and creating the logical device with the features the renderer
// uses, each checked with a message that names what is missing.

#include <string>
#include <vector>

#include <vulkan/vulkan.h>

#include "renderer/vk_status.h"

namespace lfm::renderer {

struct DeviceOptions {
  // Empty / −1: the best device (discrete GPU, then integrated, then virtual, then CPU such as
  // lavapipe; ties keep enumeration order). A name picks the first device whose name contains
  // it; an index picks that entry of vkEnumeratePhysicalDevices. Both set: both must agree.
  std::string name;
  int index = -1;
  // Further device extensions the caller uses, e.g. VK_KHR_swapchain for a window; a device
  // without one of them is not chosen.
  std::vector<std::string> extensions;
  // A window surface (VK_KHR_surface enabled on the instance) the chosen queue family must be
  // able to present to; VK_NULL_HANDLE: offscreen only. Not owned here.
  VkSurfaceKHR present_surface = VK_NULL_HANDLE;
};

// What the chosen device can do beyond what the renderer requires.
struct DeviceCapabilities {
  bool fused_mode = false;    // LFM_FUSED_MAX_ATLASES samplers per stage: every atlas in one pass
  bool bc1_sampling = false;  // textureCompressionBC and linear filtering of BC1_RGB_UNORM_BLOCK
};

struct Device {
  VkPhysicalDevice physical = VK_NULL_HANDLE;
  VkDevice device = VK_NULL_HANDLE;
  VkQueue queue = VK_NULL_HANDLE;
  uint32_t queue_family = 0;
  uint32_t timestamp_valid_bits = 0;  // of the queue family; 0: no GPU timestamps
  VkPhysicalDeviceProperties properties{};
  VkPhysicalDeviceMemoryProperties memory{};
  DeviceCapabilities capabilities;
};

// One line per device: "index: name (type, Vulkan x.y)"; for a --list-devices option and for the
// NoDevice message.
std::vector<std::string> describePhysicalDevices(VkInstance instance);

// Picks a device by `options` and checks it. The queue is the first family with graphics (and,
// with a present_surface, presentation to it). Errors: NoDevice (none, none matching, or none with
// Vulkan 1.3, a graphics queue, options.extensions and presentation to options.present_surface),
// MissingFeature (the device picked by name or index lacks an extension or cannot present to the
// surface; dynamic rendering, synchronization2, and the formats: RGBA16F colour attachment with
// blending and sampling, RGBA8 sRGB colour attachment, RGBA8 linear sampling, D32 depth attachment).
Result<Device> createDevice(VkInstance instance, const DeviceOptions& options);
void destroyDevice(Device* device);

// "discrete GPU", "integrated GPU", "virtual GPU", "CPU" or "other".
const char* deviceTypeName(VkPhysicalDeviceType type);

// Ranking used by the default choice: higher is preferred.
int deviceTypeRank(VkPhysicalDeviceType type);

}  // namespace lfm::renderer
