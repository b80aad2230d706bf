#include "renderer/instance.h"

#include <cstdio>
#include <cstring>

namespace lfm::renderer {

namespace {

constexpr const char* kValidationLayer = "VK_LAYER_KHRONOS_validation";

VKAPI_ATTR VkBool32 VKAPI_CALL collectMessage(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                              VkDebugUtilsMessageTypeFlagsEXT,
                                              const VkDebugUtilsMessengerCallbackDataEXT* data, void* user) {
  auto* messages = static_cast<DebugMessages*>(user);
  const char* kind = (severity & VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT) ? "error" : "warning";
  std::string text = std::string(kind) + ": " + (data && data->pMessage ? data->pMessage : "(no message)");
  if (!messages) {
    std::fprintf(stderr, "vulkan validation %s\n", text.c_str());
    return VK_FALSE;
  }
  std::lock_guard<std::mutex> lock(messages->mutex);
  messages->warnings_and_errors.push_back(std::move(text));
  return VK_FALSE;  // never abort the call: the test decides
}

bool layerAvailable(const char* name) {
  uint32_t count = 0;
  if (vkEnumerateInstanceLayerProperties(&count, nullptr) != VK_SUCCESS) return false;
  std::vector<VkLayerProperties> layers(count);
  if (vkEnumerateInstanceLayerProperties(&count, layers.data()) != VK_SUCCESS) return false;
  for (const VkLayerProperties& layer : layers)
    if (std::strcmp(layer.layerName, name) == 0) return true;
  return false;
}

bool instanceExtensionAvailable(const std::string& name) {
  uint32_t count = 0;
  if (vkEnumerateInstanceExtensionProperties(nullptr, &count, nullptr) != VK_SUCCESS) return false;
  std::vector<VkExtensionProperties> extensions(count);
  if (vkEnumerateInstanceExtensionProperties(nullptr, &count, extensions.data()) != VK_SUCCESS) return false;
  for (const VkExtensionProperties& extension : extensions)
    if (name == extension.extensionName) return true;
  return false;
}

VkDebugUtilsMessengerCreateInfoEXT messengerInfo(DebugMessages* messages) {
  VkDebugUtilsMessengerCreateInfoEXT info{};
  info.sType = VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT;
  info.messageSeverity =
      VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
  info.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                     VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT;
  info.pfnUserCallback = collectMessage;
  info.pUserData = messages;
  return info;
}

}  // namespace

std::vector<std::string> DebugMessages::take() {
  std::lock_guard<std::mutex> lock(mutex);
  std::vector<std::string> out;
  out.swap(warnings_and_errors);
  return out;
}

Result<Instance> createInstance(const InstanceOptions& options) {
  uint32_t api = 0;
  if (vkEnumerateInstanceVersion(&api) != VK_SUCCESS || api < VK_API_VERSION_1_3)
    return Status(StatusCode::NoDevice, "the Vulkan loader does not offer Vulkan 1.3");
  const bool validation = options.validation || options.synchronization_validation;
  if (validation && !layerAvailable(kValidationLayer))
    return Status(StatusCode::MissingFeature,
                  "validation was requested but VK_LAYER_KHRONOS_validation is not installed "
                  "(Debian: vulkan-validationlayers)");

  for (const std::string& name : options.extensions)
    if (!instanceExtensionAvailable(name))
      return Status(StatusCode::MissingFeature, "the Vulkan loader does not offer the instance extension " + name +
                                                    " (a window needs the window system's surface extensions)");

  Instance out;
  VkApplicationInfo app{};
  app.sType = VK_STRUCTURE_TYPE_APPLICATION_INFO;
  app.pApplicationName = "lfm";
  app.pEngineName = "lfm renderer";
  app.apiVersion = VK_API_VERSION_1_3;
  VkInstanceCreateInfo info{};
  info.sType = VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO;
  info.pApplicationInfo = &app;

  std::vector<const char*> layers, extensions;
  VkDebugUtilsMessengerCreateInfoEXT messenger = {};
  VkValidationFeaturesEXT features{};
  features.sType = VK_STRUCTURE_TYPE_VALIDATION_FEATURES_EXT;
  const VkValidationFeatureEnableEXT sync = VK_VALIDATION_FEATURE_ENABLE_SYNCHRONIZATION_VALIDATION_EXT;
  if (validation) {
    layers.push_back(kValidationLayer);
    extensions.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
    extensions.push_back(VK_EXT_VALIDATION_FEATURES_EXTENSION_NAME);
    messenger = messengerInfo(options.messages);
    // Chained into the create info too, so that instance creation itself is checked.
    info.pNext = &messenger;
    if (options.synchronization_validation) {
      features.enabledValidationFeatureCount = 1;
      features.pEnabledValidationFeatures = &sync;
      messenger.pNext = &features;
    }
  }
  for (const std::string& name : options.extensions) extensions.push_back(name.c_str());
  info.enabledLayerCount = uint32_t(layers.size());
  info.ppEnabledLayerNames = layers.data();
  info.enabledExtensionCount = uint32_t(extensions.size());
  info.ppEnabledExtensionNames = extensions.data();
  const VkResult created = vkCreateInstance(&info, nullptr, &out.instance);
  if (created != VK_SUCCESS) return statusFromVk(created, "vkCreateInstance");
  if (validation) {
    out.validation_enabled = true;
    auto create = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
        vkGetInstanceProcAddr(out.instance, "vkCreateDebugUtilsMessengerEXT"));
    messenger.pNext = nullptr;
    const VkResult result =
        create ? create(out.instance, &messenger, nullptr, &out.messenger) : VK_ERROR_EXTENSION_NOT_PRESENT;
    if (result != VK_SUCCESS) {
      destroyInstance(&out);
      return statusFromVk(result, "vkCreateDebugUtilsMessengerEXT");
    }
  }
  return out;
}

void destroyInstance(Instance* instance) {
  if (instance->messenger != VK_NULL_HANDLE) {
    auto destroy = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
        vkGetInstanceProcAddr(instance->instance, "vkDestroyDebugUtilsMessengerEXT"));
    if (destroy) destroy(instance->instance, instance->messenger, nullptr);
    instance->messenger = VK_NULL_HANDLE;
  }
  if (instance->instance != VK_NULL_HANDLE) vkDestroyInstance(instance->instance, nullptr);
  instance->instance = VK_NULL_HANDLE;
}

}  // namespace lfm::renderer
