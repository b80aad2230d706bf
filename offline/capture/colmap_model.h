#pragma once
// A COLMAP sparse model as its two encodings store it (text: cameras.txt, images.txt; binary:
// cameras.bin, images.bin), and the one conversion of it into capture frames. The readers only
// parse into these records; looking cameras up, checking and converting poses, resolving image
// paths and ordering the frames happen once, here, so that both encodings give the same frames.

#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "lfmformat/status.h"
#include "offline/capture/camera.h"

namespace lfm {

// A camera model of COLMAP's (src/base/camera_models.h): its id in cameras.bin, its name in
// cameras.txt, and its PARAMS (count, and names for messages). supported: one we read.
struct ColmapCameraModel {
  int id;
  std::string_view name;
  size_t param_count;
  const char* params;
  bool supported;
};

// The model with this name or id, or nullptr when COLMAP has none such. Unsupported models are
// found too (supported = false), so that messages can name them.
const ColmapCameraModel* colmapModelNamed(std::string_view name);
const ColmapCameraModel* colmapModelWithId(int64_t id);
// "SIMPLE_PINHOLE, PINHOLE, SIMPLE_RADIAL, RADIAL, OPENCV", for messages.
std::string supportedColmapModels();

// Intrinsics from PARAMS in COLMAP's order (model.param_count of them) and the image size,
// checked with checkIntrinsics; messages start with where. COLMAP's principal point is in the
// corner convention of camera.h already, so cx, cy are taken as they are.
Result<CameraIntrinsics> colmapIntrinsics(const ColmapCameraModel& model, const std::vector<double>& params,
                                          uint32_t width, uint32_t height, const std::string& where);

// One image record: camera_from_world pose (p_cam = R(q) · p_world + t, OpenCV axes), its camera
// and its NAME. where locates the record for messages ("sparse/images.txt:12",
// "sparse/images.bin at offset 96: image 1").
struct ColmapImage {
  uint32_t image_id = 0;
  std::array<double, 4> qvec{1, 0, 0, 0};  // QW QX QY QZ, as stored (not yet normalised)
  std::array<double, 3> tvec{0, 0, 0};     // TX TY TZ
  uint32_t camera_id = 0;
  std::string name;
  std::string where;
};

// A parsed model: cameras by CAMERA_ID (unique), images in file order (IMAGE_IDs unique).
struct ColmapModel {
  std::string cameras_path, images_path;  // the files, for messages
  std::map<uint32_t, CameraIntrinsics> cameras;
  std::vector<ColmapImage> images;
};

struct ColmapFrameOptions {
  std::string image_folder;  // where NAME is found
  bool check_images = true;  // false: paths are resolved but the images need not exist (a viewer's camera)
};

// |‖q‖ − 1| beyond this is a broken file, not rounding: COLMAP prints 17 significant digits,
// and hand-edited or converted files with 4–6 digits still land well inside it.
constexpr double kColmapQuaternionNormTolerance = 1e-3;

// The model's images as capture frames, sorted by NAME (ties by IMAGE_ID): COLMAP writes its
// records in hash-map order, which differs between encodings and runs, so file order means
// nothing and a fixed order makes every tool see frame i as the same image. Errors (messages
// start with the record's where): no images, an unknown CAMERA_ID, a quaternion that is not
// unit within kColmapQuaternionNormTolerance, and with check_images an image that is missing,
// unreadable or not its camera's size.
Result<std::vector<CaptureFrame>> colmapFrames(const ColmapModel& model, const ColmapFrameOptions& options);

}  // namespace lfm
