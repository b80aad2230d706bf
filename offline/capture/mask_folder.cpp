#include "offline/capture/mask_folder.h"

#include <filesystem>

#include "offline/capture/image.h"
#include "offline/capture/input_file.h"

namespace lfm {
namespace {

namespace fs = std::filesystem;

// NAME as COLMAP wrote it: the image's path relative to the images folder.
std::string imageName(const std::string& image_path, const std::string& image_folder) {
  std::error_code error;
  const fs::path absolute_image = fs::absolute(image_path, error).lexically_normal();
  const fs::path absolute_folder = fs::absolute(image_folder, error).lexically_normal();
  const fs::path relative = absolute_image.lexically_relative(absolute_folder);
  if (relative.empty() || *relative.begin() == "..") return fs::path(image_path).filename().string();
  return relative.generic_string();
}

}  // namespace

std::vector<std::string> maskCandidates(const std::string& mask_folder, const std::string& image_name) {
  const fs::path name(image_name);
  std::vector<std::string> candidates = {(fs::path(mask_folder) / (image_name + ".png")).lexically_normal().string()};
  const std::string same_stem = (fs::path(mask_folder) / fs::path(name).replace_extension(".png")).lexically_normal().string();
  if (same_stem != candidates[0]) candidates.push_back(same_stem);
  return candidates;
}

Status assignMaskFolder(const std::string& mask_folder, const std::string& image_folder,
                        std::vector<CaptureFrame>* frames) {
  std::error_code error;
  if (!fs::is_directory(mask_folder, error)) return ioError(mask_folder + ": --masks: not a folder");
  for (CaptureFrame& frame : *frames) {
    const std::string name = imageName(frame.image_path, image_folder);
    if (!frame.mask_path.empty()) {
      return invalidData(name + ": already has the mask " + frame.mask_path + " from the camera file");
    }
    const std::vector<std::string> candidates = maskCandidates(mask_folder, name);
    for (const std::string& candidate : candidates) {
      if (fs::is_regular_file(candidate, error)) {
        frame.mask_path = candidate;
        break;
      }
    }
    if (frame.mask_path.empty()) {
      std::string tried;
      for (const std::string& candidate : candidates) tried += (tried.empty() ? "" : " or ") + candidate;
      return ioError("image " + name + ": no mask in " + mask_folder + " (looked for " + tried + ")");
    }
    LFM_ASSIGN_OR_RETURN(const ImageSize size, readImageSize(frame.mask_path));
    const CameraIntrinsics& k = frame.camera.intrinsics;
    if (size.width != k.width || size.height != k.height) {
      return invalidData(frame.mask_path + ": mask is " + std::to_string(size.width) + "x" +
                         std::to_string(size.height) + " pixels, expected its image's " + std::to_string(k.width) +
                         "x" + std::to_string(k.height));
    }
  }
  return Status::ok();
}

}  // namespace lfm
