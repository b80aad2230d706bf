#pragma once
// The cameras (and reference image paths) of a capture, in the renderer's camera convention, for
// lfmview's --camera/--frame and --reference. Read by the converter's own camera reader
// (offline/capture/cameras_nerf.h), so both tools see exactly the same cameras.

#include <string>
#include <vector>

#include "lfmformat/status.h"
#include "offline/capture/camera.h"
#include "renderer/view_camera.h"

namespace lfm::app {

struct CaptureCamera {
  renderer::ViewCamera camera;
  std::string image_path;  // file_path resolved against the JSON's folder (".png" added when it has no extension)
  std::string mask_path;   // the frame's mask_path, resolved likewise; empty: the image's alpha marks foreground
};

// A capture camera as the rasteriser draws it. Error: Unsupported when the camera has lens
// distortion (a rasteriser draws straight lines straight, so it cannot reproduce one); the
// message starts with `where` and names the coefficient.
Result<renderer::ViewCamera> viewCameraFor(const Camera& camera, const std::string& where);

// NeRF transforms.json as loadNerfTransforms reads it (errors name the file and the field), with
// every frame through viewCameraFor (where = "<file>: frames[i]").
Result<std::vector<CaptureCamera>> loadCaptureCameras(const std::string& transforms_path);

}  // namespace lfm::app
