#include "offline/capture/cameras_nerf.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <optional>
#include <span>
#include <sstream>
#include <tuple>

#include <nlohmann/json.hpp>

#include "lfmformat/atomic_file.h"
#include "offline/capture/image.h"
#include "offline/capture/input_file.h"
#include "offline/capture/json_limits.h"

namespace lfm {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr double kLastRowTolerance = 1e-6;  // printed 4×4 matrices carry ~1e-7 noise at worst

// The intrinsic fields one level (top level or one frame) of transforms.json gives.
struct IntrinsicFields {
  std::optional<double> fl_x, fl_y, angle_x, angle_y, cx, cy, w, h, k1, k2, p1, p2;
};

Result<json> parseJsonFile(const std::string& path) {
  LFM_RETURN_IF_ERROR(rejectFolder(path, "a transforms file (JSON)"));
  std::ifstream file(path, std::ios::binary);
  if (!file) return ioError(path + ": cannot open transforms file");
  std::ostringstream text;
  text << file.rdbuf();
  if (file.bad()) return ioError(path + ": cannot read transforms file");
  return parseBoundedJson(text.str(), path);
}

Status readNumber(const json& value, const std::string& where, double* out) {
  if (!value.is_number()) return invalidData(where + ": expected a number, got " + value.type_name());
  double number = value.get<double>();
  if (!std::isfinite(number)) return invalidData(where + ": expected a finite number");
  *out = number;
  return Status::ok();
}

Status readOptionalNumber(const json& object, const char* key, const std::string& where, std::optional<double>* out) {
  auto it = object.find(key);
  if (it == object.end()) return Status::ok();
  double number = 0;
  LFM_RETURN_IF_ERROR(readNumber(*it, where + key, &number));
  *out = number;
  return Status::ok();
}

// Fields our model cannot represent are errors rather than silently dropped distortion.
Status rejectUnsupportedFields(const json& object, const std::string& where) {
  for (const char* key : {"k3", "k4"}) {
    std::optional<double> value;
    LFM_RETURN_IF_ERROR(readOptionalNumber(object, key, where, &value));
    if (value && *value != 0) {
      return {StatusCode::Unsupported, where + key + ": only k1, k2, p1, p2 distortion is supported"};
    }
  }
  auto model = object.find("camera_model");
  if (model != object.end()) {
    static const char* const kSupported[] = {"OPENCV", "PINHOLE", "SIMPLE_PINHOLE"};
    bool supported = false;
    for (const char* name : kSupported) supported = supported || (model->is_string() && *model == name);
    if (!supported) {
      return {StatusCode::Unsupported, where + "camera_model: " + jsonExcerpt(*model) +
                                           " is not supported (OPENCV, PINHOLE, SIMPLE_PINHOLE are)"};
    }
  }
  return Status::ok();
}

// where ends with the separator for the keys ("file.json: " or "file.json: frames[2].").
Result<IntrinsicFields> readIntrinsicFields(const json& object, const std::string& where) {
  LFM_RETURN_IF_ERROR(rejectUnsupportedFields(object, where));
  IntrinsicFields f;
  const std::pair<const char*, std::optional<double>*> fields[] = {{"fl_x", &f.fl_x},
                                                                   {"fl_y", &f.fl_y},
                                                                   {"camera_angle_x", &f.angle_x},
                                                                   {"camera_angle_y", &f.angle_y},
                                                                   {"cx", &f.cx},
                                                                   {"cy", &f.cy},
                                                                   {"w", &f.w},
                                                                   {"h", &f.h},
                                                                   {"k1", &f.k1},
                                                                   {"k2", &f.k2},
                                                                   {"p1", &f.p1},
                                                                   {"p2", &f.p2}};
  for (const auto& [key, out] : fields) LFM_RETURN_IF_ERROR(readOptionalNumber(object, key, where, out));
  for (const auto& [key, angle] : {std::pair{"camera_angle_x", f.angle_x}, std::pair{"camera_angle_y", f.angle_y}}) {
    if (angle && !(*angle > 0 && *angle < std::numbers::pi)) {
      return invalidData(where + key + ": field of view " + std::to_string(*angle) +
                         " radians, expected 0 < angle < pi");
    }
  }
  return f;
}

// Focal lengths one level gives: fl_x / fl_y, else derived from camera_angle_x / _y
// (f = 0.5 · extent / tan(0.5 · angle)). A level that gives one axis gives both (square pixels).
std::pair<std::optional<double>, std::optional<double>> levelFocals(const IntrinsicFields& f, uint32_t width,
                                                                    uint32_t height) {
  std::optional<double> fx = f.fl_x, fy = f.fl_y;
  if (!fx && f.angle_x) fx = 0.5 * width / std::tan(0.5 * *f.angle_x);
  if (!fy && f.angle_y) fy = 0.5 * height / std::tan(0.5 * *f.angle_y);
  if (!fx) fx = fy;
  if (!fy) fy = fx;
  return {fx, fy};
}

Status resolveImageExtent(std::optional<double> value, uint32_t image_extent, const std::string& where, uint32_t* out) {
  if (!value) {
    *out = image_extent;
    return Status::ok();
  }
  if (!(*value >= 1 && *value <= kMaxImageDimension && std::floor(*value) == *value)) {
    return invalidData(where + ": " + std::to_string(*value) + ", expected a whole number of pixels");
  }
  *out = uint32_t(*value);
  return Status::ok();
}

// Intrinsics of one frame: each field from the frame, else from the top level; the focal pair
// comes from the frame if it gives any focal field, else from the top level.
Result<CameraIntrinsics> resolveIntrinsics(const IntrinsicFields& top, const IntrinsicFields& frame, ImageSize image,
                                           const std::string& where, const std::string& image_path) {
  CameraIntrinsics k;
  LFM_RETURN_IF_ERROR(resolveImageExtent(frame.w ? frame.w : top.w, image.width, where + ".w", &k.width));
  LFM_RETURN_IF_ERROR(resolveImageExtent(frame.h ? frame.h : top.h, image.height, where + ".h", &k.height));
  if (k.width != image.width || k.height != image.height) {
    return invalidData(where + ": w x h is " + std::to_string(k.width) + "x" + std::to_string(k.height) +
                       " but the image " + image_path + " is " + std::to_string(image.width) + "x" +
                       std::to_string(image.height));
  }
  auto [fx, fy] = levelFocals(frame, k.width, k.height);
  if (!fx) std::tie(fx, fy) = levelFocals(top, k.width, k.height);
  if (!fx) {
    return invalidData(where + ": missing field: none of fl_x, fl_y, camera_angle_x, camera_angle_y is given, " +
                       "in the frame or at the top level");
  }
  k.fx = *fx;
  k.fy = *fy;
  auto pick = [](std::optional<double> a, std::optional<double> b, double fallback) {
    return a ? *a : b ? *b : fallback;
  };
  k.cx = pick(frame.cx, top.cx, 0.5 * k.width);  // corner convention: w/2 is the image centre
  k.cy = pick(frame.cy, top.cy, 0.5 * k.height);
  k.k1 = pick(frame.k1, top.k1, 0);
  k.k2 = pick(frame.k2, top.k2, 0);
  k.p1 = pick(frame.p1, top.p1, 0);
  k.p2 = pick(frame.p2, top.p2, 0);
  LFM_RETURN_IF_ERROR(checkIntrinsics(k, where));
  return k;
}

Status readMatrix4(const json& frame, const std::string& where, std::array<std::array<double, 4>, 4>* m) {
  auto it = frame.find("transform_matrix");
  if (it == frame.end()) return invalidData(where + ": missing field (a 4x4 camera-to-world matrix)");
  if (!it->is_array() || it->size() != 4) return invalidData(where + ": expected 4 rows of 4 numbers");
  for (size_t r = 0; r < 4; ++r) {
    const json& row = (*it)[r];
    if (!row.is_array() || row.size() != 4) {
      return invalidData(where + "[" + std::to_string(r) + "]: expected a row of 4 numbers");
    }
    for (size_t c = 0; c < 4; ++c) {
      LFM_RETURN_IF_ERROR(
          readNumber(row[c], where + "[" + std::to_string(r) + "][" + std::to_string(c) + "]", &(*m)[r][c]));
    }
  }
  return Status::ok();
}

// transform_matrix is camera-to-world with OpenGL camera axes (x right, y up, z backward). Our
// camera axes are OpenCV's (y down, z forward): the same rotation with camera y and z negated,
// R_cv = R_gl · diag(1, −1, −1); the centre of projection is the translation column either way.
Result<Camera> readPose(const json& frame, const std::string& where) {
  std::array<std::array<double, 4>, 4> m{};
  LFM_RETURN_IF_ERROR(readMatrix4(frame, where, &m));
  const std::array<double, 4> expected_last{0, 0, 0, 1};
  for (size_t c = 0; c < 4; ++c) {
    if (std::fabs(m[3][c] - expected_last[c]) > kLastRowTolerance) {
      char row[128];
      std::snprintf(row, sizeof row, "%g %g %g %g", m[3][0], m[3][1], m[3][2], m[3][3]);
      return invalidData(where + ": last row is " + row + ", expected 0 0 0 1 (a rigid camera-to-world transform)");
    }
  }
  std::array<double, 9> rotation_gl{};
  for (size_t r = 0; r < 3; ++r) {
    for (size_t c = 0; c < 3; ++c) rotation_gl[r * 3 + c] = m[r][c];
  }
  LFM_RETURN_IF_ERROR(checkRotation(rotation_gl, where));
  Camera camera;
  camera.rotation = nearestRotation(rotation_gl);
  for (size_t r = 0; r < 3; ++r) {
    camera.rotation[r * 3 + 1] = -camera.rotation[r * 3 + 1];
    camera.rotation[r * 3 + 2] = -camera.rotation[r * 3 + 2];
    camera.position[r] = m[r][3];
  }
  return camera;
}

// file_path / mask_path: relative to the JSON's folder; ".png" is appended when there is no
// extension, or when the name as given does not exist but name + ".png" does ("frame.001").
Result<std::string> resolveImagePath(const json& value, const fs::path& folder, const std::string& where) {
  if (!value.is_string() || value.get<std::string>().empty()) {
    return invalidData(where + ": expected a non-empty string, got " + jsonExcerpt(value));
  }
  fs::path path = fs::path(value.get<std::string>());
  if (path.is_relative()) path = folder / path;
  path = path.lexically_normal();
  std::error_code error;
  if (!path.has_extension() || (!fs::exists(path, error) && fs::exists(fs::path(path) += ".png", error))) {
    path += ".png";
  }
  if (fs::is_directory(path, error)) return ioError(where + ": image file " + path.string() + " is a folder");
  if (!fs::is_regular_file(path, error)) {
    return ioError(where + ": image file " + path.string() + " not found");
  }
  return path.string();
}

Result<CaptureFrame> readFrame(const json& frame, const IntrinsicFields& top, const fs::path& folder,
                               const std::string& where) {
  if (!frame.is_object()) return invalidData(where + ": expected an object");
  auto file_path = frame.find("file_path");
  if (file_path == frame.end()) return invalidData(where + ".file_path: missing field");
  CaptureFrame out;
  LFM_ASSIGN_OR_RETURN(out.image_path, resolveImagePath(*file_path, folder, where + ".file_path"));
  Result<ImageSize> size = readImageSize(out.image_path);
  if (!size.isOk()) return Status(size.status().code(), where + ".file_path: " + size.status().message());
  LFM_ASSIGN_OR_RETURN(IntrinsicFields fields, readIntrinsicFields(frame, where + "."));
  LFM_ASSIGN_OR_RETURN(CameraIntrinsics intrinsics,
                       resolveIntrinsics(top, fields, size.value(), where, out.image_path));
  LFM_ASSIGN_OR_RETURN(out.camera, readPose(frame, where + ".transform_matrix"));
  out.camera.intrinsics = intrinsics;
  auto mask_path = frame.find("mask_path");
  if (mask_path != frame.end()) {
    LFM_ASSIGN_OR_RETURN(out.mask_path, resolveImagePath(*mask_path, folder, where + ".mask_path"));
    Result<ImageSize> mask_size = readImageSize(out.mask_path);
    if (!mask_size.isOk()) {
      return Status(mask_size.status().code(), where + ".mask_path: " + mask_size.status().message());
    }
    if (mask_size.value().width != intrinsics.width || mask_size.value().height != intrinsics.height) {
      return invalidData(where + ".mask_path: mask " + out.mask_path + " is " +
                         std::to_string(mask_size.value().width) + "x" + std::to_string(mask_size.value().height) +
                         ", expected the image's " + std::to_string(intrinsics.width) + "x" +
                         std::to_string(intrinsics.height));
    }
  }
  return out;
}

// nerfstudio's applied_transform: 3 (or 4, the last 0 0 0 1) rows of 4 numbers, p' = s·R·p + t
// with R a rotation and s > 0 a uniform scale.
struct AppliedTransform {
  std::array<double, 9> rotation{1, 0, 0, 0, 1, 0, 0, 0, 1};
  std::array<double, 3> translation{0, 0, 0};
  double scale = 1;
  bool identity() const {
    const std::array<double, 9> eye{1, 0, 0, 0, 1, 0, 0, 0, 1};
    for (size_t i = 0; i < 9; ++i) {
      if (std::fabs(rotation[i] - eye[i]) > kLastRowTolerance) return false;
    }
    return std::fabs(scale - 1) <= kLastRowTolerance && std::fabs(translation[0]) + std::fabs(translation[1]) +
                                                                 std::fabs(translation[2]) <=
                                                             kLastRowTolerance;
  }
};

Result<AppliedTransform> readAppliedTransform(const json& value, const std::string& where) {
  if (!value.is_array() || (value.size() != 3 && value.size() != 4)) {
    return invalidData(where + ": expected 3 (or 4) rows of 4 numbers");
  }
  std::array<std::array<double, 4>, 4> m{};
  for (size_t r = 0; r < value.size(); ++r) {
    if (!value[r].is_array() || value[r].size() != 4) {
      return invalidData(where + "[" + std::to_string(r) + "]: expected a row of 4 numbers");
    }
    for (size_t c = 0; c < 4; ++c) {
      LFM_RETURN_IF_ERROR(
          readNumber(value[r][c], where + "[" + std::to_string(r) + "][" + std::to_string(c) + "]", &m[r][c]));
    }
  }
  if (value.size() == 4) {
    const std::array<double, 4> expected_last{0, 0, 0, 1};
    for (size_t c = 0; c < 4; ++c) {
      if (std::fabs(m[3][c] - expected_last[c]) > kLastRowTolerance) {
        return invalidData(where + "[3]: expected 0 0 0 1 (a similarity transform)");
      }
    }
  }
  AppliedTransform out;
  double det = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
               m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
  if (!(det > 0)) return invalidData(where + ": its 3x3 part is not a rotation times a scale (determinant " + std::to_string(det) + ")");
  out.scale = std::cbrt(det);
  for (size_t r = 0; r < 3; ++r) {
    for (size_t c = 0; c < 3; ++c) out.rotation[r * 3 + c] = m[r][c] / out.scale;
    out.translation[r] = m[r][3];
  }
  LFM_RETURN_IF_ERROR(checkRotation(out.rotation, where + " (divided by its scale " + std::to_string(out.scale) + ")"));
  out.rotation = nearestRotation(out.rotation);
  return out;
}

// Maps a camera through the inverse of p' = s·R·p + t: position Rᵀ(p − t)/s, rotation Rᵀ·rotation.
void undoAppliedTransform(const AppliedTransform& a, Camera* camera) {
  std::array<double, 3> d{};
  for (size_t i = 0; i < 3; ++i) d[i] = camera->position[i] - a.translation[i];
  std::array<double, 9> rotation{};
  for (size_t r = 0; r < 3; ++r) {
    camera->position[r] = (a.rotation[0 * 3 + r] * d[0] + a.rotation[1 * 3 + r] * d[1] + a.rotation[2 * 3 + r] * d[2]) / a.scale;
    for (size_t c = 0; c < 3; ++c) {
      rotation[r * 3 + c] = a.rotation[0 * 3 + r] * camera->rotation[0 * 3 + c] +
                            a.rotation[1 * 3 + r] * camera->rotation[1 * 3 + c] +
                            a.rotation[2 * 3 + r] * camera->rotation[2 * 3 + c];
    }
  }
  camera->rotation = rotation;
}

// What the top level's pose keys ask for: the applied transform to undo (identity when none or
// ignored), or an error that names the key and both ways out.
Result<AppliedTransform> resolvePoseKeys(const json& root, const std::string& path, PoseKeys pose_keys) {
  AppliedTransform applied;
  auto it = root.find("applied_transform");
  if (it != root.end()) {
    LFM_ASSIGN_OR_RETURN(applied, readAppliedTransform(*it, path + ": applied_transform"));
  }
  std::optional<double> scale;
  LFM_RETURN_IF_ERROR(readOptionalNumber(root, "scale", path + ": ", &scale));
  std::array<double, 3> offset{0, 0, 0};
  auto offset_it = root.find("offset");
  if (offset_it != root.end()) {
    if (!offset_it->is_array() || offset_it->size() != 3) return invalidData(path + ": offset: expected 3 numbers");
    for (size_t i = 0; i < 3; ++i) {
      LFM_RETURN_IF_ERROR(readNumber((*offset_it)[i], path + ": offset[" + std::to_string(i) + "]", &offset[i]));
    }
  }
  const bool rescaled = (scale && *scale != 1) || offset != std::array<double, 3>{0, 0, 0};
  if (pose_keys == PoseKeys::Ignore) return AppliedTransform{};
  if (rescaled) {
    return invalidData(path + ": scale/offset: instant-ngp rescales the poses by these when it loads them, and " +
                       "lfmconvert reads transform_matrix as given. If the mesh is in transform_matrix's frame " +
                       "(not instant-ngp's rescaled one), pass --pose-keys ignore");
  }
  if (applied.identity()) return AppliedTransform{};
  if (pose_keys == PoseKeys::Reject) {
    return invalidData(path + ": applied_transform: the poses were transformed after reconstruction (nerfstudio " +
                       "writes this). Pass --pose-keys undo when the mesh comes from the reconstruction itself " +
                       "(COLMAP, OpenMVS: the frame before the transform), --pose-keys ignore when it is in the " +
                       "poses' frame (e.g. exported by nerfstudio)");
  }
  return applied;
}

}  // namespace

Result<PoseKeys> parsePoseKeys(const std::string& text) {
  if (text == "reject") return PoseKeys::Reject;
  if (text == "ignore") return PoseKeys::Ignore;
  if (text == "undo") return PoseKeys::Undo;
  return invalidArgument("--pose-keys: expected reject, ignore or undo, got '" + text + "'");
}

Result<std::vector<CaptureFrame>> loadNerfTransforms(const std::string& json_path, PoseKeys pose_keys) {
  LFM_ASSIGN_OR_RETURN(json root, parseJsonFile(json_path));
  if (!root.is_object()) return invalidData(json_path + ": expected a JSON object at the top level");
  LFM_ASSIGN_OR_RETURN(const AppliedTransform applied, resolvePoseKeys(root, json_path, pose_keys));
  LFM_ASSIGN_OR_RETURN(IntrinsicFields top, readIntrinsicFields(root, json_path + ": "));
  auto frames = root.find("frames");
  if (frames == root.end()) return invalidData(json_path + ": frames: missing field");
  if (!frames->is_array() || frames->empty()) {
    return invalidData(json_path + ": frames: expected a non-empty array of frames");
  }
  fs::path folder = fs::path(json_path).parent_path();
  std::vector<CaptureFrame> out;
  out.reserve(frames->size());
  for (size_t i = 0; i < frames->size(); ++i) {
    std::string where = json_path + ": frames[" + std::to_string(i) + "]";
    LFM_ASSIGN_OR_RETURN(CaptureFrame frame, readFrame((*frames)[i], top, folder, where));
    if (!applied.identity()) undoAppliedTransform(applied, &frame.camera);
    out.push_back(std::move(frame));
  }
  return out;
}

namespace {

// file is written relative to folder when it can be (the usual case), else absolute.
std::string pathRelativeTo(const std::string& file, const fs::path& folder) {
  std::error_code error;
  fs::path absolute_file = fs::absolute(file, error).lexically_normal();
  fs::path absolute_folder = fs::absolute(folder.empty() ? fs::path(".") : folder, error).lexically_normal();
  fs::path relative = absolute_file.lexically_relative(absolute_folder);
  return relative.empty() ? absolute_file.generic_string() : relative.generic_string();
}

Status checkFrameForWrite(const CaptureFrame& frame, const std::string& where) {
  if (frame.image_path.empty()) return invalidArgument(where + ": image_path is empty");
  LFM_RETURN_IF_ERROR(checkIntrinsics(frame.camera.intrinsics, where));
  LFM_RETURN_IF_ERROR(checkRotation(frame.camera.rotation, where + ".rotation"));
  for (double value : frame.camera.position) {
    if (!std::isfinite(value)) return invalidArgument(where + ": position is not finite");
  }
  return Status::ok();
}

bool sameIntrinsics(const CameraIntrinsics& a, const CameraIntrinsics& b) {
  return a.width == b.width && a.height == b.height && a.fx == b.fx && a.fy == b.fy && a.cx == b.cx && a.cy == b.cy &&
         a.k1 == b.k1 && a.k2 == b.k2 && a.p1 == b.p1 && a.p2 == b.p2;
}

// Inverse of readPose: R_gl = R_cv · diag(1, −1, −1), position as the translation column.
json transformMatrixJson(const Camera& camera) {
  json rows = json::array();
  for (size_t r = 0; r < 3; ++r) {
    const double* row = &camera.rotation[r * 3];
    rows.push_back({row[0], -row[1], -row[2], camera.position[r]});
  }
  rows.push_back({0.0, 0.0, 0.0, 1.0});
  return rows;
}

json frameJson(const CaptureFrame& frame, const fs::path& folder) {
  const CameraIntrinsics& k = frame.camera.intrinsics;
  json out = json::object();
  out["file_path"] = pathRelativeTo(frame.image_path, folder);
  if (!frame.mask_path.empty()) out["mask_path"] = pathRelativeTo(frame.mask_path, folder);
  out["fl_x"] = k.fx;
  out["fl_y"] = k.fy;
  out["cx"] = k.cx;
  out["cy"] = k.cy;
  out["w"] = k.width;
  out["h"] = k.height;
  for (const auto& [key, value] :
       {std::pair{"k1", k.k1}, std::pair{"k2", k.k2}, std::pair{"p1", k.p1}, std::pair{"p2", k.p2}}) {
    if (value != 0) out[key] = value;
  }
  out["transform_matrix"] = transformMatrixJson(frame.camera);
  return out;
}

}  // namespace

Status writeNerfTransforms(const std::string& json_path, const std::vector<CaptureFrame>& frames) {
  if (frames.empty()) return invalidArgument(json_path + ": no frames to write");
  for (size_t i = 0; i < frames.size(); ++i) {
    LFM_RETURN_IF_ERROR(checkFrameForWrite(frames[i], json_path + ": frames[" + std::to_string(i) + "]"));
  }
  fs::path folder = fs::path(json_path).parent_path();
  json root = json::object();
  // Readers that only know the NeRF-synthetic form need camera_angle_x; ours prefers the exact
  // per-frame fl_x, so the angle is only a compatibility hint, written when it is true for all.
  const CameraIntrinsics& first = frames[0].camera.intrinsics;
  bool shared = true;
  for (const CaptureFrame& frame : frames) shared = shared && sameIntrinsics(frame.camera.intrinsics, first);
  if (shared) root["camera_angle_x"] = 2 * std::atan(0.5 * first.width / first.fx);
  json frames_json = json::array();
  for (const CaptureFrame& frame : frames) frames_json.push_back(frameJson(frame, folder));
  root["frames"] = std::move(frames_json);
  std::string text = root.dump(2) + "\n";  // doubles print in the shortest form that reads back exactly
  return writeFileAtomically(json_path,
                             std::span<const uint8_t>(reinterpret_cast<const uint8_t*>(text.data()), text.size()));
}

}  // namespace lfm
