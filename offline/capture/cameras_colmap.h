#pragma once
// COLMAP text models: cameras.txt (SIMPLE_PINHOLE, PINHOLE, SIMPLE_RADIAL, RADIAL, OPENCV) and
// images.txt (world-to-camera quaternion QW QX QY QZ and translation TX TY TZ, OpenCV axes).

#include <string>
#include <vector>

#include "lfmformat/status.h"
#include "offline/capture/camera.h"

namespace lfm {

// model_folder holds cameras.txt and images.txt; image_folder is where NAME in images.txt is
// found. Errors name the file, the line and the field.
Result<std::vector<CaptureFrame>> loadColmapText(const std::string& model_folder, const std::string& image_folder);

}  // namespace lfm
