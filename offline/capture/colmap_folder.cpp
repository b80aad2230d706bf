#include "offline/capture/colmap_folder.h"

#include <filesystem>

#include "offline/capture/cameras_colmap.h"
#include "offline/capture/cameras_colmap_binary.h"

namespace lfm {
namespace {

namespace fs = std::filesystem;

// Links are followed; a folder named like the file does not count as one (the reader would
// refuse it anyway, with a message naming it).
bool hasFile(const fs::path& folder, const char* name) {
  std::error_code error;
  return fs::exists(folder / name, error) && !fs::is_directory(folder / name, error);
}

// "" when the pair is complete or absent; else the message naming the missing file.
std::string incompletePair(const fs::path& folder, const char* cameras, const char* images) {
  const bool has_cameras = hasFile(folder, cameras), has_images = hasFile(folder, images);
  if (has_cameras == has_images) return "";
  return folder.string() + ": incomplete COLMAP model: " + (has_cameras ? cameras : images) + " without " +
         (has_cameras ? images : cameras);
}

}  // namespace

Result<ColmapFolder> findColmapModel(const std::string& folder) {
  const fs::path path(folder);
  std::error_code error;
  if (!fs::exists(path, error)) return ioError(folder + ": no such folder (expected a COLMAP model folder)");
  if (!fs::is_directory(path, error)) return ioError(folder + " is not a folder (expected a COLMAP model folder)");
  const bool text = hasFile(path, "cameras.txt") && hasFile(path, "images.txt");
  const bool binary = hasFile(path, "cameras.bin") && hasFile(path, "images.bin");
  ColmapFolder found;
  if (binary) {
    found.encoding = ColmapEncoding::Binary;
    if (text)
      found.note =
          folder +
          " holds a text and a binary COLMAP model; reading the binary one (cameras.bin, images.bin), as COLMAP does";
    return found;
  }
  if (text) return found;
  for (const auto& [cameras, images] :
       {std::pair{"cameras.bin", "images.bin"}, std::pair{"cameras.txt", "images.txt"}}) {
    const std::string incomplete = incompletePair(path, cameras, images);
    if (!incomplete.empty()) return ioError(incomplete);
  }
  return ioError(folder + ": no COLMAP model (cameras.txt+images.txt or cameras.bin+images.bin)");
}

std::vector<std::string> colmapModelFiles(const std::string& folder) {
  std::vector<std::string> files;
  for (const char* name : {"cameras.txt", "images.txt", "points3D.txt", "cameras.bin", "images.bin", "points3D.bin"})
    files.push_back((fs::path(folder) / name).string());
  return files;
}

Result<ColmapModel> readColmapModel(const std::string& folder, std::string* note) {
  LFM_ASSIGN_OR_RETURN(ColmapFolder found, findColmapModel(folder));
  if (note) *note = found.note;
  return found.encoding == ColmapEncoding::Binary ? readColmapBinary(folder) : readColmapText(folder);
}

Result<std::vector<CaptureFrame>> loadColmapModel(const std::string& folder, const ColmapFrameOptions& options,
                                                  std::string* note) {
  LFM_ASSIGN_OR_RETURN(ColmapModel model, readColmapModel(folder, note));
  return colmapFrames(model, options);
}

}  // namespace lfm
