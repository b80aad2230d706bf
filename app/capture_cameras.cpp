#include "app/capture_cameras.h"

#include <cstdio>
#include <filesystem>

#include "offline/capture/cameras_nerf.h"
#include "offline/capture/colmap_folder.h"
#include "offline/capture/mask_folder.h"

namespace lfm::app {
namespace {

namespace fs = std::filesystem;

bool isFolder(const std::string& path) {
  std::error_code error;
  return fs::is_directory(path, error);
}

// COLMAP's project layout puts images/ beside sparse/ (model in sparse/) or two levels up (sparse/0/).
Result<std::string> colmapImageFolder(const std::string& model, const CaptureCameraOptions& options) {
  if (!options.images.empty()) {
    if (options.need_images && !isFolder(options.images))
      return ioError("--images " + options.images + ": no such folder");
    return options.images;
  }
  const fs::path candidates[] = {(fs::path(model) / ".." / "images").lexically_normal(),
                                 (fs::path(model) / ".." / ".." / "images").lexically_normal()};
  for (const fs::path& candidate : candidates) {
    if (isFolder(candidate.string())) return candidate.string();
  }
  if (!options.need_images) return candidates[0].string();  // paths only, never opened
  return ioError(model + ": no folder of the COLMAP model's images (looked for " + candidates[0].string() + " and " +
                 candidates[1].string() + "); give it with --images DIR");
}

Result<std::vector<CaptureCamera>> loadColmapCameras(const std::string& model, const CaptureCameraOptions& options) {
  LFM_ASSIGN_OR_RETURN(const std::string images, colmapImageFolder(model, options));
  std::string note;
  LFM_ASSIGN_OR_RETURN(std::vector<CaptureFrame> frames, loadColmapModel(model, {images, options.need_images}, &note));
  if (!note.empty() && options.note) options.note(note);
  if (!options.masks.empty()) LFM_RETURN_IF_ERROR(assignMaskFolder(options.masks, images, &frames));
  std::vector<CaptureCamera> cameras;
  for (CaptureFrame& frame : frames) {
    const std::string name = fs::path(frame.image_path).lexically_relative(images).string();
    cameras.push_back({pinholeViewCamera(frame.camera), std::move(frame.image_path), model + ": image " + name,
                       distortionText(frame.camera.intrinsics), std::move(frame.mask_path)});
  }
  return cameras;
}

}  // namespace

renderer::ViewCamera pinholeViewCamera(const Camera& camera) {
  const CameraIntrinsics& k = camera.intrinsics;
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

std::string distortionText(const CameraIntrinsics& k) {
  std::string text;
  for (auto [name, value] :
       {std::pair{"k1", k.k1}, std::pair{"k2", k.k2}, std::pair{"p1", k.p1}, std::pair{"p2", k.p2}}) {
    if (value == 0) continue;
    char number[32];
    std::snprintf(number, sizeof number, "%.6g", value);
    text += (text.empty() ? "" : ", ") + std::string(name) + " = " + number;
  }
  return text;
}

std::string distortionWarning(const CaptureCamera& camera) {
  return camera.name + ": lens distortion (" + camera.distortion +
         ") is not drawn; rendering the camera's pinhole part";
}

Result<std::vector<CaptureCamera>> loadCaptureCameras(const std::string& path, const CaptureCameraOptions& options) {
  if (isFolder(path)) return loadColmapCameras(path, options);
  LFM_ASSIGN_OR_RETURN(std::vector<CaptureFrame> frames, loadNerfTransforms(path));
  std::vector<CaptureCamera> cameras;
  for (size_t i = 0; i < frames.size(); ++i) {
    cameras.push_back({pinholeViewCamera(frames[i].camera), std::move(frames[i].image_path),
                       path + ": frames[" + std::to_string(i) + "]", distortionText(frames[i].camera.intrinsics),
                       std::move(frames[i].mask_path)});
  }
  return cameras;
}

std::vector<cli::NamedPath> captureCameraFiles(const std::string& role, const std::string& path) {
  if (path.empty()) return {};
  if (!isFolder(path)) return {{role, path}};
  std::vector<cli::NamedPath> files;
  for (const std::string& file : colmapModelFiles(path)) files.push_back({role, file});
  return files;
}

}  // namespace lfm::app
