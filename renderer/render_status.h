#pragma once
// The renderer's expected-failure channel. lfm::Status has no codes for a GPU's failures, and a
// caller (the viewer, a test, a script reading exit codes) must tell "no usable GPU" from "the
// device was lost" from "a bad file", so the renderer carries its own code next to the message.

#include <optional>
#include <string>
#include <utility>

#include <vulkan/vulkan.h>

#include "lfmformat/status.h"

namespace lfm::renderer {

enum class RenderErrorCode {
  Ok = 0,
  InvalidInput,    // the .lfm or the caller's arguments cannot be rendered (bad camera, too many atlases)
  NoDevice,        // no Vulkan 1.3 device, or none matches the requested name/index
  MissingFeature,  // the device lacks a feature or format the renderer needs (the message names it)
  OutOfMemory,     // host or device memory ran out
  DeviceLost,      // the driver reported VK_ERROR_DEVICE_LOST; the renderer must be recreated
  Timeout,         // a fence wait passed its limit (a hung GPU, or a limit set too low)
  Internal,        // any other Vulkan failure, or a bug
};

const char* renderErrorCodeName(RenderErrorCode code);

// Process exit codes for tools that render, distinct from lfmformat/exit_codes.h's 0 … 4 so that
// a script can tell a GPU failure from a bad input file.
int exitCodeFor(RenderErrorCode code);

class [[nodiscard]] RenderStatus {
 public:
  RenderStatus() = default;
  RenderStatus(RenderErrorCode code, std::string message) : code_(code), message_(std::move(message)) {}

  static RenderStatus ok() { return {}; }
  bool isOk() const { return code_ == RenderErrorCode::Ok; }
  RenderErrorCode code() const { return code_; }
  const std::string& message() const { return message_; }
  std::string toString() const;  // "MissingFeature: ..."

 private:
  RenderErrorCode code_ = RenderErrorCode::Ok;
  std::string message_;
};

template <typename T>
class [[nodiscard]] RenderResult {
 public:
  RenderResult(T value) : value_(std::move(value)) {}                // NOLINT: implicit like Result
  RenderResult(RenderStatus status) : status_(std::move(status)) {}  // NOLINT; status must not be ok

  bool isOk() const { return value_.has_value(); }
  const RenderStatus& status() const { return status_; }
  T& value() & { return *value_; }
  const T& value() const& { return *value_; }
  T&& value() && { return std::move(*value_); }

 private:
  RenderStatus status_;
  std::optional<T> value_;
};

// Maps a failed VkResult to its code (device lost, out of memory, timeout, else Internal) with
// "<what>: <VK_ERROR_NAME>" as message. result must not be VK_SUCCESS.
RenderStatus statusFromVk(VkResult result, const std::string& what);
const char* vkResultName(VkResult result);

// A file-level error (from the reader or the reference checks) as an InvalidInput render error.
RenderStatus statusFromLfm(const Status& status);

}  // namespace lfm::renderer

#define LFM_RENDER_RETURN_IF_ERROR(expr)                       \
  do {                                                         \
    ::lfm::renderer::RenderStatus lfm_render_status_ = (expr); \
    if (!lfm_render_status_.isOk()) return lfm_render_status_; \
  } while (false)

// Calls a Vulkan function returning VkResult; anything but VK_SUCCESS returns its RenderStatus,
// naming the call.
#define LFM_VK_RETURN_IF_ERROR(call)                                                               \
  do {                                                                                             \
    const VkResult lfm_vk_result_ = (call);                                                        \
    if (lfm_vk_result_ != VK_SUCCESS) return ::lfm::renderer::statusFromVk(lfm_vk_result_, #call); \
  } while (false)

#define LFM_RENDER_ASSIGN_OR_RETURN_IMPL(tmp, lhs, expr) \
  auto tmp = (expr);                                     \
  if (!tmp.isOk()) return tmp.status();                  \
  lhs = std::move(tmp).value()

#define LFM_RENDER_ASSIGN_OR_RETURN(lhs, expr) \
  LFM_RENDER_ASSIGN_OR_RETURN_IMPL(LFM_CONCAT(lfm_render_result_, __LINE__), lhs, expr)
