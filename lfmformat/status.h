#pragma once
// Expected-failure channel for the whole project (format library, offline tools, renderer, viewer):
// a Status carries a message a user can act on (what was wrong, where, what was expected).
// Programmer errors use LFM_CHECK (lfmformat/check.h) instead. The GPU codes live here too, though
// lfmformat never touches a GPU, so that a caller tells "no usable GPU" from "a bad file" with one
// type; their Vulkan translation is the renderer's (renderer/vk_status.h).

#include <optional>
#include <string>
#include <utility>

namespace lfm {

enum class StatusCode {
  Ok = 0,
  InvalidArgument,  // a caller or user passed something unusable
  InvalidData,      // a file's contents break the spec
  Unsupported,      // valid, but needs something this build does not do (e.g. a newer major version)
  IoError,          // the operating system refused a read or write
  Internal,         // a bug or an unexpected failure in a library we call
  // The renderer's failures; process exit codes for all of them: lfmformat/cli/exit_codes.h.
  NoDevice,        // no Vulkan 1.3 device, or none matches the requested name/index
  MissingFeature,  // the device lacks a feature or format the renderer needs (the message names it)
  OutOfMemory,     // host or device memory ran out
  DeviceLost,      // the driver reported VK_ERROR_DEVICE_LOST; the renderer must be recreated
  Timeout,         // a fence wait passed its limit (a hung GPU, or a limit set too low)
};

const char* statusCodeName(StatusCode code);

class [[nodiscard]] Status {
 public:
  Status() = default;
  Status(StatusCode code, std::string message) : code_(code), message_(std::move(message)) {}

  static Status ok() { return {}; }
  bool isOk() const { return code_ == StatusCode::Ok; }
  StatusCode code() const { return code_; }
  const std::string& message() const { return message_; }
  // "InvalidData: GEOM at offset 4160: vertex_count 0, expected 1 ... 67108864", "MissingFeature: ...".
  std::string toString() const;

 private:
  StatusCode code_ = StatusCode::Ok;
  std::string message_;
};

inline Status invalidData(std::string message) { return {StatusCode::InvalidData, std::move(message)}; }
inline Status invalidArgument(std::string message) { return {StatusCode::InvalidArgument, std::move(message)}; }
inline Status ioError(std::string message) { return {StatusCode::IoError, std::move(message)}; }

// Either a value or the Status that explains why there is none.
template <typename T>
class [[nodiscard]] Result {
 public:
  Result(T value) : value_(std::move(value)) {}          // NOLINT: implicit by design, like StatusOr
  Result(Status status) : status_(std::move(status)) {}  // NOLINT; status must not be ok

  bool isOk() const { return value_.has_value(); }
  const Status& status() const { return status_; }
  T& value() & { return *value_; }
  const T& value() const& { return *value_; }
  T&& value() && { return std::move(*value_); }

 private:
  Status status_;
  std::optional<T> value_;
};

}  // namespace lfm

#define LFM_CONCAT_INNER(a, b) a##b
#define LFM_CONCAT(a, b) LFM_CONCAT_INNER(a, b)

#define LFM_RETURN_IF_ERROR(expr)                \
  do {                                           \
    ::lfm::Status lfm_status_ = (expr);          \
    if (!lfm_status_.isOk()) return lfm_status_; \
  } while (false)

#define LFM_ASSIGN_OR_RETURN_IMPL(tmp, lhs, expr) \
  auto tmp = (expr);                              \
  if (!tmp.isOk()) return tmp.status();           \
  lhs = std::move(tmp).value()

#define LFM_ASSIGN_OR_RETURN(lhs, expr) LFM_ASSIGN_OR_RETURN_IMPL(LFM_CONCAT(lfm_result_, __LINE__), lhs, expr)
