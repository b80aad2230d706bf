#pragma once
// The up axis of lfmview's orbits (the viewer's and the benchmark's, and the screenshot's orbit
// stops): --up x|y|z|-x|-y|-z|auto, where auto is the capture's up as the .lfm's META records it
// (capture.up_axis, written by lfmconvert) and +Z when it does not, so files without it keep the
// orbit they always had.

#include <array>
#include <string>
#include <vector>

#include "lfmformat/model.h"
#include "offline/capture/up_axis.h"

namespace lfm::app {

// The values --up takes.
const std::vector<std::string>& upOptionNames();
inline constexpr const char* kUpOptionHelp =
    "the orbit's up axis: x, y, z, -x, -y, -z, or auto: the capture's\n"
    "(META capture.up_axis, from the cameras' mean up), else +z [auto]";

struct UpChoice {
  UpAxis axis;
  std::string source;  // why this axis: "--up", "the file's META capture.up_axis", or the default's reason
};

// The axis of --up `option` ("auto" or an axis name) for `file`. A META that is not JSON, or
// whose capture.up_axis is not an axis name, counts as not recording one (a reader never needs
// META to render); the source then says so.
UpChoice chooseUpAxis(const std::string& option, const LfmFile& file);

// World directions of an orbit around `up`: azimuth 0 looks from `ahead`, azimuth 90° from
// `side`; (ahead, side, up) is right-handed. For +z: ahead +x, side +y, so the orbits of files
// with a +z up are those of before --up, bit for bit. The others are +z's turned by the quarter
// (half) turn about world X (for ±y, −z) or Y (for ±x) that takes +z to `up` (−y: ahead +x,
// side +z; +y: +x, −z; +x: −z, +y; −x: +z, +y; −z: +x, −y), so that a capture turned so is
// orbited exactly as it was before the turn.
struct OrbitAxes {
  std::array<double, 3> ahead, side, up;
};
OrbitAxes orbitAxes(const UpAxis& up);

// ahead·a + side·b + up·c.
std::array<double, 3> fromOrbitAxes(const OrbitAxes& axes, double a, double b, double c);

}  // namespace lfm::app
