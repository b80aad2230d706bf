#pragma once
// A world axis taken as "up" ("+z", "-y"): the direction a capture's cameras hold up, which
// lfmconvert records in the .lfm's META (capture.up_axis, docs/lfm-format.md) and lfmview's orbits
// turn around (--up).

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "offline/capture/camera.h"

namespace lfm {

struct UpAxis {
  int axis = 2;  // 0 x, 1 y, 2 z
  int sign = 1;  // +1 or −1
  bool operator==(const UpAxis&) const = default;
};

// "+x", "-x", "+y", "-y", "+z", "-z".
std::string upAxisName(const UpAxis& up);
// The names upAxisName gives, and the same without "+" ("x"); nullopt for anything else.
std::optional<UpAxis> parseUpAxis(const std::string& name);
// The unit vector of the axis, world space.
std::array<double, 3> upVector(const UpAxis& up);

// The axis nearest in direction to `direction` (its largest component in magnitude; a tie goes to
// the first axis). nullopt for a zero or non-finite vector.
std::optional<UpAxis> nearestUpAxis(const std::array<double, 3>& direction);

// The up axis a .lfm's META records (capture.up_axis), else +z, with why, for the viewer's and
// the exports' "auto": "the file's META capture.up_axis", "default: the file records no capture up
// axis", or "default: ... is not an axis name". metadata_json is parsed with bounded nesting.
struct RecordedUpAxis {
  UpAxis axis;
  std::string source;
};
RecordedUpAxis recordedUpAxis(const std::string& metadata_json);

// A camera's up in world space: −y of its OpenCV axes (camera.h), −(second column of rotation).
std::array<double, 3> cameraUp(const Camera& camera);

// The axis nearest to the mean of the frames' camera ups; nullopt without frames or when the
// mean is zero (cameras held every way).
std::optional<UpAxis> meanCameraUpAxis(const std::vector<CaptureFrame>& frames);

}  // namespace lfm
