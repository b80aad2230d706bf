#include "app/orbit_axes.h"


namespace lfm::app {

const std::vector<std::string>& upOptionNames() {
  static const std::vector<std::string> names{"auto", "x", "y", "z", "-x", "-y", "-z", "+x", "+y", "+z"};
  return names;
}

UpChoice chooseUpAxis(const std::string& option, const LfmFile& file) {
  if (option != "auto") {
    if (const std::optional<UpAxis> given = parseUpAxis(option)) return {*given, "--up"};
  }
  const RecordedUpAxis recorded = recordedUpAxis(file.metadata_json);
  return {recorded.axis, recorded.source};
}

OrbitAxes orbitAxes(const UpAxis& up) {
  // The +z axes turned by the quarter (or half) turn about world X (for ±y, −z) or world Y (for
  // ±x) that takes +z to `up`: a capture turned that way gets the same orbit, turned with it.
  static const OrbitAxes kAxes[3][2] = {
      // −x, +x
      {{{0, 0, 1}, {0, 1, 0}, {-1, 0, 0}}, {{0, 0, -1}, {0, 1, 0}, {1, 0, 0}}},
      // −y, +y
      {{{1, 0, 0}, {0, 0, 1}, {0, -1, 0}}, {{1, 0, 0}, {0, 0, -1}, {0, 1, 0}}},
      // −z, +z
      {{{1, 0, 0}, {0, -1, 0}, {0, 0, -1}}, {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}},
  };
  return kAxes[up.axis][up.sign > 0 ? 1 : 0];
}

std::array<double, 3> fromOrbitAxes(const OrbitAxes& axes, double a, double b, double c) {
  std::array<double, 3> out{};
  for (size_t i = 0; i < 3; ++i) out[i] = axes.ahead[i] * a + axes.side[i] * b + axes.up[i] * c;
  return out;
}

}  // namespace lfm::app
