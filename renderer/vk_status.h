#pragma once
// Vulkan's side of the project's one Status (lfmformat/status.h): a failed VkResult as a Status a
// caller can act on. Kept out of lfmformat, which never includes Vulkan.

#include <string>

#include <vulkan/vulkan.h>

#include "lfmformat/status.h"

namespace lfm::renderer {

// Maps a failed VkResult to its code (device lost, out of memory, timeout, missing feature, no
// device, else Internal) with "<what>: <VK_ERROR_NAME>" as message. result must not be VK_SUCCESS.
Status statusFromVk(VkResult result, const std::string& what);
const char* vkResultName(VkResult result);

}  // namespace lfm::renderer

// Calls a Vulkan function returning VkResult; anything but VK_SUCCESS returns its Status, naming
// the call.
#define LFM_VK_RETURN_IF_ERROR(call)                                                               \
  do {                                                                                             \
    const VkResult lfm_vk_result_ = (call);                                                        \
    if (lfm_vk_result_ != VK_SUCCESS) return ::lfm::renderer::statusFromVk(lfm_vk_result_, #call); \
  } while (false)
