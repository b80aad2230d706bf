#include "offline/capture/up_axis.h"

#include <cmath>

#include <nlohmann/json.hpp>

#include "offline/capture/json_limits.h"

namespace lfm {

RecordedUpAxis recordedUpAxis(const std::string& metadata_json) {
  // Bounded: META is a file's text, and a deeply nested one must not exhaust the stack.
  Result<nlohmann::json> parsed = parseBoundedJson(metadata_json, "META");
  const nlohmann::json meta = parsed.isOk() ? std::move(parsed).value() : nlohmann::json();
  const nlohmann::json* recorded = nullptr;
  if (meta.is_object() && meta.contains("capture") && meta["capture"].is_object() &&
      meta["capture"].contains("up_axis"))
    recorded = &meta["capture"]["up_axis"];
  if (!recorded) return {UpAxis{}, "default: the file records no capture up axis"};
  if (recorded->is_string()) {
    if (const std::optional<UpAxis> up = parseUpAxis(recorded->get<std::string>()))
      return {*up, "the file's META capture.up_axis"};
  }
  return {UpAxis{}, "default: the file's META capture.up_axis " + jsonExcerpt(*recorded) + " is not an axis name"};
}

std::string upAxisName(const UpAxis& up) { return std::string(up.sign < 0 ? "-" : "+") + char('x' + up.axis); }

std::optional<UpAxis> parseUpAxis(const std::string& name) {
  const std::string letters = name.empty() || (name[0] != '+' && name[0] != '-') ? name : name.substr(1);
  if (letters.size() != 1 || letters[0] < 'x' || letters[0] > 'z') return std::nullopt;
  return UpAxis{letters[0] - 'x', name[0] == '-' ? -1 : 1};
}

std::array<double, 3> upVector(const UpAxis& up) {
  std::array<double, 3> v{0, 0, 0};
  v[size_t(up.axis)] = up.sign;
  return v;
}

std::optional<UpAxis> nearestUpAxis(const std::array<double, 3>& direction) {
  int best = 0;
  for (int i = 0; i < 3; ++i) {
    if (!std::isfinite(direction[size_t(i)])) return std::nullopt;
    if (std::abs(direction[size_t(i)]) > std::abs(direction[size_t(best)])) best = i;
  }
  if (direction[size_t(best)] == 0) return std::nullopt;
  return UpAxis{best, direction[size_t(best)] < 0 ? -1 : 1};
}

std::array<double, 3> cameraUp(const Camera& camera) {
  return {-camera.rotation[1], -camera.rotation[4], -camera.rotation[7]};
}

std::optional<UpAxis> meanCameraUpAxis(const std::vector<CaptureFrame>& frames) {
  std::array<double, 3> sum{0, 0, 0};
  for (const CaptureFrame& frame : frames) {
    const std::array<double, 3> up = cameraUp(frame.camera);
    for (size_t i = 0; i < 3; ++i) sum[i] += up[i];
  }
  // A near-zero mean is rounding of ups that cancel: no axis rather than a random one.
  const double length = std::hypot(sum[0], sum[1], sum[2]);
  if (frames.empty() || !(length > 1e-9 * double(frames.size()))) return std::nullopt;
  return nearestUpAxis(sum);
}

}  // namespace lfm
