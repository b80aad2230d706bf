#pragma once
// The cameras (and reference image paths) of a capture's transforms.json, in the renderer's
// camera convention, for --camera/--frame and --reference. lfmview's own small reader: app/ may
// depend on renderer and lfmformat only (architecture), so it does not use offline/'s loader; a
// test checks that both read the same cameras.

#include <string>
#include <vector>

#include "lfmformat/status.h"
#include "renderer/view_camera.h"

namespace lfm::app {

struct CaptureView {
  renderer::ViewCamera camera;
  std::string image_path;  // file_path resolved against the JSON's folder (".png" added when it has no extension)
};

// NeRF transforms.json: camera_angle_x (and _y) or fl_x/fl_y/cx/cy, w/h global or per frame;
// transform_matrix camera-to-world with OpenGL camera axes. Errors name the file and the field
// ("transforms_test.json: frames[2].transform_matrix: expected 4 rows of 4 numbers"); lens
// distortion (k1, k2, p1, p2 not 0) is an error, since a rasteriser cannot reproduce it.
Result<std::vector<CaptureView>> loadCaptureViews(const std::string& transforms_path);

}  // namespace lfm::app
