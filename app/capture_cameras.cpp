#include "app/capture_cameras.h"

#include "offline/capture/cameras_nerf.h"

namespace lfm::app {

Result<renderer::ViewCamera> viewCameraFor(const Camera& camera, const std::string& where) {
  const CameraIntrinsics& k = camera.intrinsics;
  for (auto [name, value] :
       {std::pair{"k1", k.k1}, std::pair{"k2", k.k2}, std::pair{"p1", k.p1}, std::pair{"p2", k.p2}}) {
    if (value != 0) {
      return Status(StatusCode::Unsupported,
                    where + ": " + name + " = " + std::to_string(value) +
                        ": lens distortion is not supported (the renderer draws a pinhole camera)");
    }
  }
  renderer::ViewCamera view;
  view.width = k.width;
  view.height = k.height;
  view.fx = k.fx;
  view.fy = k.fy;
  view.cx = k.cx;
  view.cy = k.cy;
  view.rotation = camera.rotation;
  view.position = camera.position;
  return view;
}

Result<std::vector<CaptureCamera>> loadCaptureCameras(const std::string& transforms_path) {
  LFM_ASSIGN_OR_RETURN(std::vector<CaptureFrame> frames, loadNerfTransforms(transforms_path));
  std::vector<CaptureCamera> cameras;
  for (size_t i = 0; i < frames.size(); ++i) {
    const std::string where = transforms_path + ": frames[" + std::to_string(i) + "]";
    LFM_ASSIGN_OR_RETURN(renderer::ViewCamera camera, viewCameraFor(frames[i].camera, where));
    cameras.push_back({camera, std::move(frames[i].image_path), std::move(frames[i].mask_path)});
  }
  return cameras;
}

}  // namespace lfm::app
