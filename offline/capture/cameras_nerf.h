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

// Top-level keys that say the poses are not in the frame their numbers give (docs/conventions.md,
// "transforms.json keys that move the cameras"): nerfstudio's `applied_transform` (a transform
// already applied to the reconstruction's poses), instant-ngp's `scale` and `offset` (a
// rescaling it applies when it loads them). Which frame the mesh is in, only the user knows, so
// by default a file with any of them (other than the identity) is refused with both ways out.
enum class PoseKeys {
  Reject,  // the default
  Ignore,  // the mesh is in transform_matrix's frame: read the numbers as given
  Undo,    // the mesh is in the frame before applied_transform (COLMAP's): map the poses back
};

// Frames with cameras converted to the convention of camera.h and image paths resolved.
// Image sizes are read from the images when the JSON does not give w/h. Errors name the file
// and the field ("frames[3].transform_matrix: not a rotation"). aabb_scale (instant-ngp's
// training box) does not move the cameras and is not read.
Result<std::vector<CaptureFrame>> loadNerfTransforms(const std::string& json_path, PoseKeys pose_keys = PoseKeys::Reject);

// "reject", "ignore", "undo" (the option's values); an error names the value and lists them.
Result<PoseKeys> parsePoseKeys(const std::string& text);

// Writes frames as transforms.json (fl_x/fl_y/cx/cy/w/h per frame, OpenGL-axis
// transform_matrix, file_path relative to the JSON's folder, as given with extension).
// loadNerfTransforms reads it back to the same cameras.
Status writeNerfTransforms(const std::string& json_path, const std::vector<CaptureFrame>& frames);

}  // namespace lfm
