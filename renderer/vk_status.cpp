#include "renderer/vk_status.h"

namespace lfm::renderer {

const char* vkResultName(VkResult result) {
  switch (result) {
#define LFM_VK_RESULT_CASE(name) \
  case name: return #name;
    LFM_VK_RESULT_CASE(VK_SUCCESS)
    LFM_VK_RESULT_CASE(VK_NOT_READY)
    LFM_VK_RESULT_CASE(VK_TIMEOUT)
    LFM_VK_RESULT_CASE(VK_EVENT_SET)
    LFM_VK_RESULT_CASE(VK_EVENT_RESET)
    LFM_VK_RESULT_CASE(VK_INCOMPLETE)
    LFM_VK_RESULT_CASE(VK_ERROR_OUT_OF_HOST_MEMORY)
    LFM_VK_RESULT_CASE(VK_ERROR_OUT_OF_DEVICE_MEMORY)
    LFM_VK_RESULT_CASE(VK_ERROR_INITIALIZATION_FAILED)
    LFM_VK_RESULT_CASE(VK_ERROR_DEVICE_LOST)
    LFM_VK_RESULT_CASE(VK_ERROR_MEMORY_MAP_FAILED)
    LFM_VK_RESULT_CASE(VK_ERROR_LAYER_NOT_PRESENT)
    LFM_VK_RESULT_CASE(VK_ERROR_EXTENSION_NOT_PRESENT)
    LFM_VK_RESULT_CASE(VK_ERROR_FEATURE_NOT_PRESENT)
    LFM_VK_RESULT_CASE(VK_ERROR_INCOMPATIBLE_DRIVER)
    LFM_VK_RESULT_CASE(VK_ERROR_TOO_MANY_OBJECTS)
    LFM_VK_RESULT_CASE(VK_ERROR_FORMAT_NOT_SUPPORTED)
    LFM_VK_RESULT_CASE(VK_ERROR_FRAGMENTED_POOL)
    LFM_VK_RESULT_CASE(VK_ERROR_OUT_OF_POOL_MEMORY)
    LFM_VK_RESULT_CASE(VK_ERROR_VALIDATION_FAILED_EXT)
#undef LFM_VK_RESULT_CASE
    default: return "VK_ERROR_(unknown)";
  }
}

Status statusFromVk(VkResult result, const std::string& what) {
  StatusCode code = StatusCode::Internal;
  switch (result) {
    case VK_ERROR_OUT_OF_HOST_MEMORY:
    case VK_ERROR_OUT_OF_DEVICE_MEMORY:
    case VK_ERROR_OUT_OF_POOL_MEMORY: code = StatusCode::OutOfMemory; break;
    case VK_ERROR_DEVICE_LOST: code = StatusCode::DeviceLost; break;
    case VK_TIMEOUT: code = StatusCode::Timeout; break;
    case VK_ERROR_FEATURE_NOT_PRESENT:
    case VK_ERROR_EXTENSION_NOT_PRESENT:
    case VK_ERROR_FORMAT_NOT_SUPPORTED: code = StatusCode::MissingFeature; break;
    case VK_ERROR_INCOMPATIBLE_DRIVER: code = StatusCode::NoDevice; break;
    default: break;
  }
  return {code, what + ": " + vkResultName(result)};
}

}  // namespace lfm::renderer
