#include "app/orbit_axes.h"

#include <nlohmann/json.hpp>

namespace lfm::app {

const std::vector<std::string>& upOptionNames() {
  static const std::vector<std::string> names{"auto", "x", "y", "z", "-x", "-y", "-z", "+x", "+y", "+z"};
  return names;
}

UpChoice chooseUpAxis(const std::string& option, const LfmFile& file) {
  if (option != "auto") {
    if (const std::optional<UpAxis> given = parseUpAxis(option)) return {*given, "--up"};
  }
  const nlohmann::json meta = nlohmann::json::parse(file.metadata_json, nullptr, false);
  const nlohmann::json* recorded = nullptr;
  if (meta.is_object() && meta.contains("capture") && meta["capture"].is_object() &&
      meta["capture"].contains("up_axis"))
    recorded = &meta["capture"]["up_axis"];
  if (!recorded) return {UpAxis{}, "default: the file records no capture up axis"};
  if (recorded->is_string()) {
    if (const std::optional<UpAxis> up = parseUpAxis(recorded->get<std::string>()))
      return {*up, "the file's META capture.up_axis"};
  }
  return {UpAxis{}, "default: the file's META capture.up_axis " + recorded->dump() + " is not an axis name"};
}

OrbitAxes orbitAxes(const UpAxis& up) {
  // Cyclic: up = axis i, ahead = axis i + 1, side = ±axis i + 2, so ahead × side = up.
  OrbitAxes axes{{0, 0, 0}, {0, 0, 0}, upVector(up)};
  axes.ahead[size_t((up.axis + 1) % 3)] = 1;
  axes.side[size_t((up.axis + 2) % 3)] = up.sign;
  return axes;
}

std::array<double, 3> fromOrbitAxes(const OrbitAxes& axes, double a, double b, double c) {
  std::array<double, 3> out{};
  for (size_t i = 0; i < 3; ++i) out[i] = axes.ahead[i] * a + axes.side[i] * b + axes.up[i] * c;
  return out;
}

}  // namespace lfm::app
