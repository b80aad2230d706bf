#pragma once
// The Vulkan 1.3 instance, optionally with the Khronos validation layer, whose messages are
// collected so that tests can fail on any warning or error.

#include <mutex>
#include <string>
#include <vector>

#include <vulkan/vulkan.h>

#include "renderer/vk_status.h"

namespace lfm::renderer {

// Messages of the validation layer of warning or error severity, in arrival order. The callback
// may run on any thread, hence the lock.
struct DebugMessages {
  std::mutex mutex;
  std::vector<std::string> warnings_and_errors;

  std::vector<std::string> take();  // returns and clears
};

struct InstanceOptions {
  bool validation = false;                  // load VK_LAYER_KHRONOS_validation
  bool synchronization_validation = false;  // also its synchronisation checks (implies validation)
  // Where validation messages go; caller-owned and alive until after destroyInstance, so that
  // messages reported while objects are destroyed (leaks) are kept. Null: printed to stderr.
  DebugMessages* messages = nullptr;
  // Further instance extensions, e.g. the window system's surface extensions from
  // glfwGetRequiredInstanceExtensions; each must be offered by the loader (MissingFeature names
  // the first that is not).
  std::vector<std::string> extensions;
};

struct Instance {
  VkInstance instance = VK_NULL_HANDLE;
  VkDebugUtilsMessengerEXT messenger = VK_NULL_HANDLE;
  bool validation_enabled = false;
};

// Errors: NoDevice when the loader offers no Vulkan 1.3, MissingFeature when validation was asked
// for and the layer is not installed, or when one of options.extensions is not offered.
Result<Instance> createInstance(const InstanceOptions& options);
void destroyInstance(Instance* instance);

}  // namespace lfm::renderer
