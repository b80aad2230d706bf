#include "offline/capture/colmap_model.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numeric>

#include "offline/capture/image.h"

namespace lfm {
namespace {

namespace fs = std::filesystem;

// COLMAP's camera models by id (src/base/camera_models.h); PARAMS names only for the ones we read.
constexpr ColmapCameraModel kModels[] = {
    {0, "SIMPLE_PINHOLE", 3, "f cx cy", true},
    {1, "PINHOLE", 4, "fx fy cx cy", true},
    {2, "SIMPLE_RADIAL", 4, "f cx cy k", true},
    {3, "RADIAL", 5, "f cx cy k1 k2", true},
    {4, "OPENCV", 8, "fx fy cx cy k1 k2 p1 p2", true},
    {5, "OPENCV_FISHEYE", 8, "", false},
    {6, "FULL_OPENCV", 12, "", false},
    {7, "FOV", 5, "", false},
    {8, "SIMPLE_RADIAL_FISHEYE", 4, "", false},
    {9, "RADIAL_FISHEYE", 5, "", false},
    {10, "THIN_PRISM_FISHEYE", 12, "", false},
    {11, "RAD_TAN_THIN_PRISM_FISHEYE", 16, "", false},
};

// Rotation matrix (row-major) of a unit quaternion w + xi + yj + zk (Hamilton, as COLMAP's Eigen).
std::array<double, 9> rotationFromQuaternion(double w, double x, double y, double z) {
  return {1 - 2 * (y * y + z * z), 2 * (x * y - z * w),     2 * (x * z + y * w),
          2 * (x * y + z * w),     1 - 2 * (x * x + z * z), 2 * (y * z - x * w),
          2 * (x * z - y * w),     2 * (y * z + x * w),     1 - 2 * (x * x + y * y)};
}

// The stored pose is camera_from_world: p_cam = R(q) · p_world + t. Ours is world_from_camera:
// rotation = R(q)ᵀ, and the centre (where p_cam = 0) is position = −R(q)ᵀ · t.
Status poseFromImage(const ColmapImage& image, Camera* camera) {
  const char* const names[] = {"QW", "QX", "QY", "QZ", "TX", "TY", "TZ"};
  for (int i = 0; i < 7; ++i) {
    const double value = i < 4 ? image.qvec[size_t(i)] : image.tvec[size_t(i - 4)];
    if (!std::isfinite(value)) return invalidData(image.where + ": " + names[i] + " is not a finite number");
  }
  const auto& q = image.qvec;
  const double norm = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  if (!(std::fabs(norm - 1) <= kColmapQuaternionNormTolerance)) {
    return invalidData(image.where + ": QW QX QY QZ has norm " + std::to_string(norm) +
                       ", expected a unit quaternion (1 +- " + std::to_string(kColmapQuaternionNormTolerance) + ")");
  }
  const std::array<double, 9> r = rotationFromQuaternion(q[0] / norm, q[1] / norm, q[2] / norm, q[3] / norm);
  const auto& t = image.tvec;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) camera->rotation[size_t(i * 3 + j)] = r[size_t(j * 3 + i)];
    camera->position[size_t(i)] = -(r[size_t(i)] * t[0] + r[size_t(3 + i)] * t[1] + r[size_t(6 + i)] * t[2]);
  }
  return Status::ok();
}

Result<CaptureFrame> frameFromImage(const ColmapModel& model, const ColmapImage& image,
                                    const ColmapFrameOptions& options) {
  auto camera = model.cameras.find(image.camera_id);
  if (camera == model.cameras.end()) {
    return invalidData(image.where + ": CAMERA_ID " + std::to_string(image.camera_id) + " is not in " +
                       model.cameras_path);
  }
  CaptureFrame frame;
  LFM_RETURN_IF_ERROR(poseFromImage(image, &frame.camera));
  frame.camera.intrinsics = camera->second;
  frame.image_path = (fs::path(options.image_folder) / image.name).lexically_normal().string();
  if (!options.check_images) return frame;
  Result<ImageSize> size = readImageSize(frame.image_path);
  if (!size.isOk()) return Status(size.status().code(), image.where + ": NAME: " + size.status().message());
  const CameraIntrinsics& k = frame.camera.intrinsics;
  if (size.value().width != k.width || size.value().height != k.height) {
    return invalidData(image.where + ": NAME: image " + frame.image_path + " is " + std::to_string(size.value().width) +
                       "x" + std::to_string(size.value().height) + " but camera " + std::to_string(image.camera_id) +
                       " in " + model.cameras_path + " is " + std::to_string(k.width) + "x" + std::to_string(k.height));
  }
  return frame;
}

}  // namespace

const ColmapCameraModel* colmapModelNamed(std::string_view name) {
  for (const ColmapCameraModel& model : kModels) {
    if (model.name == name) return &model;
  }
  return nullptr;
}

const ColmapCameraModel* colmapModelWithId(int64_t id) {
  for (const ColmapCameraModel& model : kModels) {
    if (model.id == id) return &model;
  }
  return nullptr;
}

std::string supportedColmapModels() {
  std::string names;
  for (const ColmapCameraModel& model : kModels) {
    if (model.supported) names += (names.empty() ? "" : ", ") + std::string(model.name);
  }
  return names;
}

Result<CameraIntrinsics> colmapIntrinsics(const ColmapCameraModel& model, const std::vector<double>& p, uint32_t width,
                                          uint32_t height, const std::string& where) {
  CameraIntrinsics k;
  const bool one_focal = model.name != "PINHOLE" && model.name != "OPENCV";
  const size_t c = one_focal ? 1 : 2;  // index of cx
  k.width = width;
  k.height = height;
  k.fx = p[0];
  k.fy = one_focal ? p[0] : p[1];
  k.cx = p[c];
  k.cy = p[c + 1];
  if (model.name == "SIMPLE_RADIAL" || model.name == "RADIAL") k.k1 = p[3];
  if (model.name == "RADIAL") k.k2 = p[4];
  if (model.name == "OPENCV") {
    k.k1 = p[4];
    k.k2 = p[5];
    k.p1 = p[6];
    k.p2 = p[7];
  }
  LFM_RETURN_IF_ERROR(checkIntrinsics(k, where));
  return k;
}

Result<std::vector<CaptureFrame>> colmapFrames(const ColmapModel& model, const ColmapFrameOptions& options) {
  if (model.images.empty()) return invalidData(model.images_path + ": no images");
  std::vector<size_t> order(model.images.size());
  std::iota(order.begin(), order.end(), size_t(0));
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) {
    const ColmapImage& x = model.images[a];
    const ColmapImage& y = model.images[b];
    return x.name != y.name ? x.name < y.name : x.image_id < y.image_id;
  });
  std::vector<CaptureFrame> frames;
  frames.reserve(order.size());
  for (size_t i : order) {
    LFM_ASSIGN_OR_RETURN(CaptureFrame frame, frameFromImage(model, model.images[i], options));
    frames.push_back(std::move(frame));
  }
  return frames;
}

}  // namespace lfm
