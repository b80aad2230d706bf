#pragma once
// COLMAP text models: cameras.txt (SIMPLE_PINHOLE, PINHOLE, SIMPLE_RADIAL, RADIAL, OPENCV) and
// images.txt (world-to-camera quaternion QW QX QY QZ and translation TX TY TZ, OpenCV axes).
// The binary encoding: cameras_colmap_binary.h; a model folder of either: colmap_folder.h.

#include <string>
#include <vector>

#include "lfmformat/status.h"
#include "offline/capture/camera.h"
#include "offline/capture/colmap_model.h"

namespace lfm {

// model_folder/cameras.txt and images.txt as records. Errors name the file, the line and the
// field: unreadable files, malformed lines, unsupported models, duplicated ids, no cameras.
Result<ColmapModel> readColmapText(const std::string& model_folder);

// readColmapText, then colmapFrames with every image checked: image_folder is where NAME in
// images.txt is found. Frames are sorted by NAME.
Result<std::vector<CaptureFrame>> loadColmapText(const std::string& model_folder, const std::string& image_folder);

}  // namespace lfm
