#include "renderer/device.h"

#include "renderer/gpu_layout.h"

#include <string>

namespace lfm::renderer {

namespace {

std::vector<VkPhysicalDevice> physicalDevices(VkInstance instance) {
  uint32_t count = 0;
  if (vkEnumeratePhysicalDevices(instance, &count, nullptr) != VK_SUCCESS) return {};
  std::vector<VkPhysicalDevice> devices(count);
  if (vkEnumeratePhysicalDevices(instance, &count, devices.data()) != VK_SUCCESS) return {};
  devices.resize(count);
  return devices;
}

// The first queue family with graphics (which implies transfer) that can also present to
// `surface` when one is given, or −1.
int graphicsQueueFamily(VkPhysicalDevice device, VkSurfaceKHR surface) {
  uint32_t count = 0;
  vkGetPhysicalDeviceQueueFamilyProperties(device, &count, nullptr);
  std::vector<VkQueueFamilyProperties> families(count);
  vkGetPhysicalDeviceQueueFamilyProperties(device, &count, families.data());
  for (uint32_t i = 0; i < count; ++i) {
    if (!(families[i].queueFlags & VK_QUEUE_GRAPHICS_BIT)) continue;
    VkBool32 presents = VK_TRUE;
    if (surface != VK_NULL_HANDLE && vkGetPhysicalDeviceSurfaceSupportKHR(device, i, surface, &presents) != VK_SUCCESS)
      presents = VK_FALSE;
    if (presents) return int(i);
  }
  return -1;
}

bool hasDeviceExtension(VkPhysicalDevice device, const std::string& name) {
  uint32_t count = 0;
  if (vkEnumerateDeviceExtensionProperties(device, nullptr, &count, nullptr) != VK_SUCCESS) return false;
  std::vector<VkExtensionProperties> extensions(count);
  if (vkEnumerateDeviceExtensionProperties(device, nullptr, &count, extensions.data()) != VK_SUCCESS) return false;
  for (const VkExtensionProperties& extension : extensions)
    if (name == extension.extensionName) return true;
  return false;
}

// Why `device` cannot be used with `options`, or empty when it can.
std::string unusableBecause(VkPhysicalDevice device, const DeviceOptions& options) {
  VkPhysicalDeviceProperties p;
  vkGetPhysicalDeviceProperties(device, &p);
  if (p.apiVersion < VK_API_VERSION_1_3) return "Vulkan 1.3";
  if (graphicsQueueFamily(device, VK_NULL_HANDLE) < 0) return "a graphics queue";
  for (const std::string& name : options.extensions)
    if (!hasDeviceExtension(device, name)) return "the device extension " + name;
  if (options.present_surface != VK_NULL_HANDLE && graphicsQueueFamily(device, options.present_surface) < 0)
    return "a graphics queue that can present to the window";
  return {};
}

Status noDevice(VkInstance instance, const std::string& why) {
  std::string message = why + "; devices:";
  const std::vector<std::string> lines = describePhysicalDevices(instance);
  if (lines.empty()) message += " none (is a Vulkan driver installed? Debian: mesa-vulkan-drivers)";
  for (const std::string& line : lines) message += "\n  " + line;
  return {StatusCode::NoDevice, message};
}

Result<VkPhysicalDevice> choosePhysicalDevice(VkInstance instance, const DeviceOptions& options) {
  const std::vector<VkPhysicalDevice> devices = physicalDevices(instance);
  if (options.index >= 0) {
    if (size_t(options.index) >= devices.size())
      return noDevice(instance, "device index " + std::to_string(options.index) + " does not exist");
    VkPhysicalDeviceProperties p;
    vkGetPhysicalDeviceProperties(devices[size_t(options.index)], &p);
    if (!options.name.empty() && std::string(p.deviceName).find(options.name) == std::string::npos)
      return noDevice(instance, "device " + std::to_string(options.index) + " is \"" + p.deviceName + "\", not \"" +
                                    options.name + "\"");
    const std::string lacks = unusableBecause(devices[size_t(options.index)], options);
    if (!lacks.empty())
      return Status(StatusCode::MissingFeature,
                    "device " + std::to_string(options.index) + " (\"" + p.deviceName + "\") lacks " + lacks);
    return devices[size_t(options.index)];
  }
  VkPhysicalDevice best = VK_NULL_HANDLE;
  int best_rank = -1;
  std::string last_lack;  // of the last device that matched the name but was unusable
  for (VkPhysicalDevice device : devices) {
    VkPhysicalDeviceProperties p;
    vkGetPhysicalDeviceProperties(device, &p);
    if (!options.name.empty() && std::string(p.deviceName).find(options.name) == std::string::npos) continue;
    const std::string lacks = unusableBecause(device, options);
    if (!lacks.empty()) {
      last_lack = std::string("\"") + p.deviceName + "\" lacks " + lacks;
      continue;
    }
    if (deviceTypeRank(p.deviceType) > best_rank) best = device, best_rank = deviceTypeRank(p.deviceType);
  }
  if (best == VK_NULL_HANDLE && !options.name.empty() && !last_lack.empty())
    return Status(StatusCode::MissingFeature, "device " + last_lack);
  if (best == VK_NULL_HANDLE)
    return noDevice(instance,
                    last_lack.empty()
                        ? (options.name.empty() ? "no Vulkan device" : "no device named like \"" + options.name + "\"")
                        : "no usable device (" + last_lack + ")");
  return best;
}

Status missing(VkPhysicalDevice device, const std::string& what) {
  VkPhysicalDeviceProperties p;
  vkGetPhysicalDeviceProperties(device, &p);
  return {StatusCode::MissingFeature, std::string("device \"") + p.deviceName + "\" lacks " + what};
}

Status checkFormat(VkPhysicalDevice device, VkFormat format, VkFormatFeatureFlags needed, const char* what) {
  VkFormatProperties props;
  vkGetPhysicalDeviceFormatProperties(device, format, &props);
  if ((props.optimalTilingFeatures & needed) != needed) return missing(device, what);
  return Status::ok();
}

Status checkFormats(VkPhysicalDevice device) {
  LFM_RETURN_IF_ERROR(checkFormat(
      device, VK_FORMAT_R16G16B16A16_SFLOAT,
      VK_FORMAT_FEATURE_COLOR_ATTACHMENT_BLEND_BIT | VK_FORMAT_FEATURE_SAMPLED_IMAGE_FILTER_LINEAR_BIT |
          VK_FORMAT_FEATURE_TRANSFER_SRC_BIT | VK_FORMAT_FEATURE_TRANSFER_DST_BIT,
      "blending into and linear sampling of R16G16B16A16_SFLOAT (the accumulation attachment and float atlases)"));
  LFM_RETURN_IF_ERROR(checkFormat(device, VK_FORMAT_R8G8B8A8_SRGB,
                                  VK_FORMAT_FEATURE_COLOR_ATTACHMENT_BIT | VK_FORMAT_FEATURE_TRANSFER_SRC_BIT,
                                  "R8G8B8A8_SRGB as colour attachment (the output image)"));
  LFM_RETURN_IF_ERROR(checkFormat(device, VK_FORMAT_R8G8B8A8_UNORM, VK_FORMAT_FEATURE_SAMPLED_IMAGE_FILTER_LINEAR_BIT,
                                  "linear sampling of R8G8B8A8_UNORM (8-bit atlases)"));
  return checkFormat(device, VK_FORMAT_D32_SFLOAT, VK_FORMAT_FEATURE_DEPTH_STENCIL_ATTACHMENT_BIT,
                     "D32_SFLOAT as depth attachment");
}

}  // namespace

int deviceTypeRank(VkPhysicalDeviceType type) {
  switch (type) {
    case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU: return 4;
    case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU: return 3;
    case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU: return 2;
    case VK_PHYSICAL_DEVICE_TYPE_CPU: return 1;
    default: return 0;
  }
}

const char* deviceTypeName(VkPhysicalDeviceType type) {
  switch (type) {
    case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU: return "discrete GPU";
    case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU: return "integrated GPU";
    case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU: return "virtual GPU";
    case VK_PHYSICAL_DEVICE_TYPE_CPU: return "CPU";
    default: return "other";
  }
}

std::vector<std::string> describePhysicalDevices(VkInstance instance) {
  std::vector<std::string> lines;
  const std::vector<VkPhysicalDevice> devices = physicalDevices(instance);
  for (size_t i = 0; i < devices.size(); ++i) {
    VkPhysicalDeviceProperties p;
    vkGetPhysicalDeviceProperties(devices[i], &p);
    lines.push_back(std::to_string(i) + ": " + p.deviceName + " (" + deviceTypeName(p.deviceType) + ", Vulkan " +
                    std::to_string(VK_API_VERSION_MAJOR(p.apiVersion)) + "." +
                    std::to_string(VK_API_VERSION_MINOR(p.apiVersion)) + ")");
  }
  return lines;
}

Result<Device> createDevice(VkInstance instance, const DeviceOptions& options) {
  LFM_ASSIGN_OR_RETURN(VkPhysicalDevice physical, choosePhysicalDevice(instance, options));

  VkPhysicalDeviceVulkan13Features have13{};
  have13.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES;
  VkPhysicalDeviceFeatures2 have{};
  have.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2;
  have.pNext = &have13;
  vkGetPhysicalDeviceFeatures2(physical, &have);
  if (!have13.dynamicRendering) return missing(physical, "the Vulkan 1.3 feature dynamicRendering");
  if (!have13.synchronization2) return missing(physical, "the Vulkan 1.3 feature synchronization2");
  LFM_RETURN_IF_ERROR(checkFormats(physical));

  Device out;
  out.physical = physical;
  vkGetPhysicalDeviceProperties(physical, &out.properties);
  vkGetPhysicalDeviceMemoryProperties(physical, &out.memory);
  out.queue_family = uint32_t(graphicsQueueFamily(physical, options.present_surface));
  {
    uint32_t count = 0;
    vkGetPhysicalDeviceQueueFamilyProperties(physical, &count, nullptr);
    std::vector<VkQueueFamilyProperties> families(count);
    vkGetPhysicalDeviceQueueFamilyProperties(physical, &count, families.data());
    out.timestamp_valid_bits = families[out.queue_family].timestampValidBits;
  }

  VkFormatProperties bc1;
  vkGetPhysicalDeviceFormatProperties(physical, VK_FORMAT_BC1_RGB_UNORM_BLOCK, &bc1);
  out.capabilities.bc1_sampling = have.features.textureCompressionBC &&
                                  (bc1.optimalTilingFeatures & VK_FORMAT_FEATURE_SAMPLED_IMAGE_FILTER_LINEAR_BIT);
  out.capabilities.fused_mode = out.properties.limits.maxPerStageDescriptorSamplers >= LFM_FUSED_MAX_ATLASES;

  VkPhysicalDeviceVulkan13Features want13{};
  want13.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES;
  want13.dynamicRendering = VK_TRUE;
  want13.synchronization2 = VK_TRUE;
  VkPhysicalDeviceFeatures2 want{};
  want.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2;
  want.pNext = &want13;
  want.features.textureCompressionBC = out.capabilities.bc1_sampling;

  const float priority = 1.0f;
  VkDeviceQueueCreateInfo queue{};
  queue.sType = VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO;
  queue.queueFamilyIndex = out.queue_family;
  queue.queueCount = 1;
  queue.pQueuePriorities = &priority;
  VkDeviceCreateInfo info{};
  info.sType = VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO;
  info.pNext = &want;
  info.queueCreateInfoCount = 1;
  info.pQueueCreateInfos = &queue;
  std::vector<const char*> extensions;
  for (const std::string& name : options.extensions) extensions.push_back(name.c_str());
  info.enabledExtensionCount = uint32_t(extensions.size());
  info.ppEnabledExtensionNames = extensions.data();
  LFM_VK_RETURN_IF_ERROR(vkCreateDevice(physical, &info, nullptr, &out.device));
  vkGetDeviceQueue(out.device, out.queue_family, 0, &out.queue);
  return out;
}

void destroyDevice(Device* device) {
  if (device->device != VK_NULL_HANDLE) vkDestroyDevice(device->device, nullptr);
  device->device = VK_NULL_HANDLE;
}

}  // namespace lfm::renderer
