#include "renderer/render_status.h"

namespace lfm::renderer {

const char* renderErrorCodeName(RenderErrorCode code) {
  switch (code) {
    case RenderErrorCode::Ok: return "Ok";
    case RenderErrorCode::InvalidInput: return "InvalidInput";
    case RenderErrorCode::NoDevice: return "NoDevice";
    case RenderErrorCode::MissingFeature: return "MissingFeature";
    case RenderErrorCode::OutOfMemory: return "OutOfMemory";
    case RenderErrorCode::DeviceLost: return "DeviceLost";
    case RenderErrorCode::Timeout: return "Timeout";
    case RenderErrorCode::Internal: return "Internal";
  }
  return "Unknown";
}

int exitCodeFor(RenderErrorCode code) {
  switch (code) {
    case RenderErrorCode::Ok: return 0;
    case RenderErrorCode::InvalidInput: return 3;  // lfmformat's kExitBadInput: same meaning
    case RenderErrorCode::Internal: return 1;      // lfmformat's kExitInternal
    case RenderErrorCode::NoDevice: return 10;
    case RenderErrorCode::MissingFeature: return 11;
    case RenderErrorCode::OutOfMemory: return 12;
    case RenderErrorCode::DeviceLost: return 13;
    case RenderErrorCode::Timeout: return 14;
  }
  return 1;
}

std::string RenderStatus::toString() const {
  if (isOk()) return "Ok";
  return std::string(renderErrorCodeName(code_)) + ": " + message_;
}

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

RenderStatus statusFromVk(VkResult result, const std::string& what) {
  RenderErrorCode code = RenderErrorCode::Internal;
  switch (result) {
    case VK_ERROR_OUT_OF_HOST_MEMORY:
    case VK_ERROR_OUT_OF_DEVICE_MEMORY:
    case VK_ERROR_OUT_OF_POOL_MEMORY: code = RenderErrorCode::OutOfMemory; break;
    case VK_ERROR_DEVICE_LOST: code = RenderErrorCode::DeviceLost; break;
    case VK_TIMEOUT: code = RenderErrorCode::Timeout; break;
    case VK_ERROR_FEATURE_NOT_PRESENT:
    case VK_ERROR_EXTENSION_NOT_PRESENT:
    case VK_ERROR_FORMAT_NOT_SUPPORTED: code = RenderErrorCode::MissingFeature; break;
    case VK_ERROR_INCOMPATIBLE_DRIVER: code = RenderErrorCode::NoDevice; break;
    default: break;
  }
  return {code, what + ": " + vkResultName(result)};
}

RenderStatus statusFromLfm(const Status& status) { return {RenderErrorCode::InvalidInput, status.toString()}; }

}  // namespace lfm::renderer
