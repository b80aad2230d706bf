#pragma once
// The cameras (and reference image paths) of a capture, in the renderer's camera convention, for
// lfmview's --camera/--frame and --reference: a NeRF transforms.json (a file) or a COLMAP model
// folder, text or binary (a folder). Read by the converter's own readers
// (offline/capture/cameras_nerf.h, colmap_folder.h), so both tools see exactly the same cameras.

#include <functional>
#include <string>
#include <vector>

#include "lfmformat/cli/output_paths.h"
#include "lfmformat/status.h"
#include "offline/capture/camera.h"
#include "renderer/view_camera.h"

namespace lfm::app {

struct CaptureCamera {
  renderer::ViewCamera camera;  // the capture camera's pinhole part (see pinholeViewCamera)
  std::string image_path;       // transforms.json: file_path against the JSON's folder (".png" added
                                // when it has no extension); COLMAP: NAME against the image folder
  std::string name;             // for messages: "t.json: frames[3]", "sparse/0: image r_3.png"
  std::string distortion;       // "" for a pinhole camera, else its coefficients (distortionText)
  std::string mask_path;        // transforms.json: the frame's mask_path; COLMAP: from --masks (mask_folder.h);
                                // empty: the image's alpha marks foreground
};

struct CaptureCameraOptions {
  // A COLMAP model's image folder (where NAME is found); empty: the first of <model>/../images and
  // <model>/../../images that exists (COLMAP's project layout: images/ beside sparse/ or sparse/0/).
  std::string images;
  // The images must be found (--reference): a COLMAP model whose image folder does not exist, or
  // whose images are missing or not their cameras' size, is an error.
  bool need_images = false;
  // A COLMAP model's masks by image name (lfmconvert --masks' rules, offline/capture/mask_folder.h);
  // empty: none.
  std::string masks;
  // Told, one line, when a COLMAP folder holds both encodings and which one is read.
  std::function<void(const std::string&)> note;
};

// The pinhole part of a capture camera: its size, focal lengths, principal point and pose. A
// rasteriser draws straight lines straight, so lens distortion (if any) is left out; callers say
// so (distortionWarning) or refuse the camera.
renderer::ViewCamera pinholeViewCamera(const Camera& camera);

// The non-zero distortion coefficients, "k1 = 0.1, p2 = -0.01"; "" when there are none.
std::string distortionText(const CameraIntrinsics& intrinsics);

// "<name>: lens distortion (k1 = 0.1) is not drawn; rendering the camera's pinhole part", for a
// camera with distortion.
std::string distortionWarning(const CaptureCamera& camera);

// Every frame of path: a transforms.json as loadNerfTransforms reads it (frames in file order,
// name "<file>: frames[i]"), or a COLMAP model folder as loadColmapModel reads it (images sorted
// by NAME, name "<folder>: image NAME"). Errors name the file and the field; a folder that holds
// no COLMAP model says what was looked for.
Result<std::vector<CaptureCamera>> loadCaptureCameras(const std::string& path,
                                                      const CaptureCameraOptions& options = {});

// The files loadCaptureCameras reads from path (the JSON, or the model's files), named `role`,
// so that outputs can be checked against them; none for an empty path.
std::vector<cli::NamedPath> captureCameraFiles(const std::string& role, const std::string& path);

}  // namespace lfm::app
