#pragma once
// NeRF-synthetic / instant-ngp / nerfstudio transforms.json: camera_angle_x (and _y), or
// fl_x, fl_y, cx, cy, w, h; optional k1, k2, p1, p2; per-frame intrinsics override global ones;
// file_path with or without extension (".png" assumed), relative to the JSON file;
// transform_matrix is camera-to-world with OpenGL camera axes (-Z forward, +Y up).

#include <string>
#include <vector>

#include "lfmformat/status.h"
#include "offline/capture/camera.h"

namespace lfm {

// Frames with cameras converted to the convention of camera.h and image paths resolved.
// Image sizes are read from the images when the JSON does not give w/h. Errors name the file
// and the field ("frames[3].transform_matrix: not a rotation").
Result<std::vector<CaptureFrame>> loadNerfTransforms(const std::string& json_path);

// Writes frames as transforms.json (fl_x/fl_y/cx/cy/w/h per frame, OpenGL-axis
// transform_matrix, file_path relative to the JSON's folder, as given with extension).
// loadNerfTransforms reads it back to the same cameras.
Status writeNerfTransforms(const std::string& json_path, const std::vector<CaptureFrame>& frames);

}  // namespace lfm
