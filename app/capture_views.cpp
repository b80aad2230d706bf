#include "app/capture_views.h"

#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <optional>
#include <sstream>

#include <nlohmann/json.hpp>

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wall"
#pragma GCC diagnostic ignored "-Wextra"
#include <stb_image.h>  // stbi_info only; the implementation is in png_io.cpp
#pragma GCC diagnostic pop

namespace lfm::app {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr double kRotationTolerance = 1e-4;  // printed matrices carry ~1e-7 noise; scale/shear is far larger
constexpr double kLastRowTolerance = 1e-6;
constexpr double kMaxImageSide = 1 << 16;

// The intrinsic fields of one level of the file (top level or one frame); absent = not given.
struct Intrinsics {
  std::optional<double> fl_x, fl_y, angle_x, angle_y, cx, cy, w, h;
};

Result<json> parseJsonFile(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  if (!file) return ioError(path + ": cannot open the transforms file");
  std::ostringstream text;
  text << file.rdbuf();
  if (file.bad()) return ioError(path + ": cannot read the transforms file");
  // nlohmann reports errors by exception; caught here so none leaves this module.
  try {
    return json::parse(text.str());
  } catch (const json::exception& error) {
    return invalidData(path + ": not valid JSON: " + error.what());
  }
}

Result<double> readNumber(const json& value, const std::string& where) {
  if (!value.is_number()) return invalidData(where + ": expected a number, got " + value.dump());
  const double number = value.get<double>();
  if (!std::isfinite(number)) return invalidData(where + ": expected a finite number");
  return number;
}

// prefix ends with the separator for keys: "file.json: " or "file.json: frames[2].".
Status readOptional(const json& object, const char* key, const std::string& prefix, std::optional<double>* out) {
  auto it = object.find(key);
  if (it == object.end()) return Status::ok();
  LFM_ASSIGN_OR_RETURN(*out, readNumber(*it, prefix + key));
  return Status::ok();
}

// A rasteriser draws straight lines straight, so a lens that bends them cannot be reproduced.
Status rejectDistortion(const json& object, const std::string& prefix) {
  for (const char* key : {"k1", "k2", "k3", "k4", "p1", "p2"}) {
    std::optional<double> value;
    LFM_RETURN_IF_ERROR(readOptional(object, key, prefix, &value));
    if (value && *value != 0) {
      return Status(StatusCode::Unsupported,
                    prefix + key + ": lens distortion is not supported (the renderer draws a pinhole camera)");
    }
  }
  auto model = object.find("camera_model");
  if (model != object.end()) {
    const bool pinhole =
        model->is_string() && (*model == "PINHOLE" || *model == "SIMPLE_PINHOLE" || *model == "OPENCV");
    if (!pinhole) {
      return Status(StatusCode::Unsupported, prefix + "camera_model: " + model->dump() +
                                                 " is not supported (PINHOLE, SIMPLE_PINHOLE, or OPENCV without "
                                                 "distortion)");
    }
  }
  return Status::ok();
}

Result<Intrinsics> readIntrinsics(const json& object, const std::string& prefix) {
  LFM_RETURN_IF_ERROR(rejectDistortion(object, prefix));
  Intrinsics k;
  LFM_RETURN_IF_ERROR(readOptional(object, "fl_x", prefix, &k.fl_x));
  LFM_RETURN_IF_ERROR(readOptional(object, "fl_y", prefix, &k.fl_y));
  LFM_RETURN_IF_ERROR(readOptional(object, "camera_angle_x", prefix, &k.angle_x));
  LFM_RETURN_IF_ERROR(readOptional(object, "camera_angle_y", prefix, &k.angle_y));
  LFM_RETURN_IF_ERROR(readOptional(object, "cx", prefix, &k.cx));
  LFM_RETURN_IF_ERROR(readOptional(object, "cy", prefix, &k.cy));
  LFM_RETURN_IF_ERROR(readOptional(object, "w", prefix, &k.w));
  LFM_RETURN_IF_ERROR(readOptional(object, "h", prefix, &k.h));
  for (auto [key, angle] : {std::pair{"camera_angle_x", k.angle_x}, std::pair{"camera_angle_y", k.angle_y}}) {
    if (angle && !(*angle > 0 && *angle < std::numbers::pi)) {
      return invalidData(prefix + key + ": " + std::to_string(*angle) + " radians, expected 0 < angle < pi");
    }
  }
  for (auto [key, focal] : {std::pair{"fl_x", k.fl_x}, std::pair{"fl_y", k.fl_y}}) {
    if (focal && !(*focal > 0)) return invalidData(prefix + key + ": expected a focal length > 0 pixels");
  }
  for (auto [key, side] : {std::pair{"w", k.w}, std::pair{"h", k.h}}) {
    if (side && !(*side >= 1 && *side <= kMaxImageSide && std::floor(*side) == *side)) {
      return invalidData(prefix + key + ": " + std::to_string(*side) + ", expected a whole number of pixels");
    }
  }
  return k;
}

// ".png" is appended when the name has no extension, or when only name + ".png" exists
// ("r_001.000" style names), as NeRF loaders do.
std::string resolveImagePath(const std::string& file_path, const fs::path& folder) {
  fs::path path = fs::path(file_path);
  if (path.is_relative()) path = folder / path;
  path = path.lexically_normal();
  std::error_code error;
  if (!path.has_extension() || (!fs::exists(path, error) && fs::exists(fs::path(path) += ".png", error))) {
    path += ".png";
  }
  return path.string();
}

// Size of one frame: w/h from the frame, else the top level, else the image file's own size.
Status resolveSize(const Intrinsics& top, const Intrinsics& frame, const std::string& image_path,
                   const std::string& where, renderer::ViewCamera* camera) {
  std::optional<double> w = frame.w ? frame.w : top.w;
  std::optional<double> h = frame.h ? frame.h : top.h;
  if (!w || !h) {
    int image_w = 0, image_h = 0, channels = 0;
    if (!stbi_info(image_path.c_str(), &image_w, &image_h, &channels)) {
      return ioError(where + ".w: not given, and the size cannot be read from the image " + image_path);
    }
    if (!w) w = image_w;
    if (!h) h = image_h;
  }
  camera->width = uint32_t(*w);
  camera->height = uint32_t(*h);
  return Status::ok();
}

// One level's focal lengths: fl_x / fl_y, else from the angles (f = extent / 2 / tan(angle / 2));
// a level giving one axis only has square pixels.
std::pair<std::optional<double>, std::optional<double>> focals(const Intrinsics& k, double width, double height) {
  std::optional<double> fx = k.fl_x, fy = k.fl_y;
  if (!fx && k.angle_x) fx = 0.5 * width / std::tan(0.5 * *k.angle_x);
  if (!fy && k.angle_y) fy = 0.5 * height / std::tan(0.5 * *k.angle_y);
  if (!fx) fx = fy;
  if (!fy) fy = fx;
  return {fx, fy};
}

Status resolveIntrinsics(const Intrinsics& top, const Intrinsics& frame, const std::string& where,
                         renderer::ViewCamera* camera) {
  auto [fx, fy] = focals(frame, camera->width, camera->height);
  if (!fx) std::tie(fx, fy) = focals(top, camera->width, camera->height);
  if (!fx) {
    return invalidData(where + ": missing field: none of fl_x, fl_y, camera_angle_x, camera_angle_y is given");
  }
  camera->fx = *fx;
  camera->fy = *fy;
  // Pixel corners at integers (docs/conventions.md), so w / 2 is the image centre.
  camera->cx = frame.cx ? *frame.cx : top.cx ? *top.cx : 0.5 * camera->width;
  camera->cy = frame.cy ? *frame.cy : top.cy ? *top.cy : 0.5 * camera->height;
  return Status::ok();
}

Status checkRotation(const std::array<double, 9>& r, const std::string& where) {
  double worst = 0;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      const double dot = r[i * 3] * r[j * 3] + r[i * 3 + 1] * r[j * 3 + 1] + r[i * 3 + 2] * r[j * 3 + 2];
      worst = std::max(worst, std::fabs(dot - (i == j ? 1.0 : 0.0)));
    }
  }
  const double det =
      r[0] * (r[4] * r[8] - r[5] * r[7]) - r[1] * (r[3] * r[8] - r[5] * r[6]) + r[2] * (r[3] * r[7] - r[4] * r[6]);
  if (!(worst <= kRotationTolerance)) {
    return invalidData(where + ": the 3x3 part is not a rotation (rows off orthonormal by " + std::to_string(worst) +
                       ")");
  }
  if (det < 0) return invalidData(where + ": the 3x3 part is a reflection (determinant -1), not a rotation");
  return Status::ok();
}

// transform_matrix is camera-to-world with OpenGL camera axes (y up, z backward); ours are OpenCV's
// (y down, z forward): the same matrix with its camera y and z columns negated.
Status readPose(const json& frame, const std::string& where, renderer::ViewCamera* camera) {
  auto it = frame.find("transform_matrix");
  if (it == frame.end()) return invalidData(where + ": missing field (a 4x4 camera-to-world matrix)");
  if (!it->is_array() || it->size() != 4) return invalidData(where + ": expected 4 rows of 4 numbers");
  double m[4][4];
  for (size_t r = 0; r < 4; ++r) {
    const json& row = (*it)[r];
    if (!row.is_array() || row.size() != 4) return invalidData(where + ": expected 4 rows of 4 numbers");
    for (size_t c = 0; c < 4; ++c) {
      LFM_ASSIGN_OR_RETURN(m[r][c],
                           readNumber(row[c], where + "[" + std::to_string(r) + "][" + std::to_string(c) + "]"));
    }
  }
  for (size_t c = 0; c < 4; ++c) {
    if (std::fabs(m[3][c] - (c == 3 ? 1.0 : 0.0)) > kLastRowTolerance) {
      return invalidData(where + "[3]: expected 0 0 0 1 (a rigid camera-to-world transform)");
    }
  }
  for (size_t r = 0; r < 3; ++r) {
    camera->rotation[r * 3 + 0] = m[r][0];
    camera->rotation[r * 3 + 1] = -m[r][1];
    camera->rotation[r * 3 + 2] = -m[r][2];
    camera->position[r] = m[r][3];
  }
  // The sign flips keep the determinant, so the OpenGL matrix is a rotation iff this is.
  return checkRotation(camera->rotation, where);
}

Result<CaptureView> readFrame(const json& frame, const Intrinsics& top, const fs::path& folder,
                              const std::string& where) {
  if (!frame.is_object()) return invalidData(where + ": expected an object");
  auto file_path = frame.find("file_path");
  if (file_path == frame.end()) return invalidData(where + ".file_path: missing field");
  if (!file_path->is_string() || file_path->get<std::string>().empty()) {
    return invalidData(where + ".file_path: expected a non-empty string, got " + file_path->dump());
  }
  CaptureView view;
  view.image_path = resolveImagePath(file_path->get<std::string>(), folder);
  LFM_ASSIGN_OR_RETURN(Intrinsics own, readIntrinsics(frame, where + "."));
  LFM_RETURN_IF_ERROR(resolveSize(top, own, view.image_path, where, &view.camera));
  LFM_RETURN_IF_ERROR(resolveIntrinsics(top, own, where, &view.camera));
  LFM_RETURN_IF_ERROR(readPose(frame, where + ".transform_matrix", &view.camera));
  return view;
}

}  // namespace

Result<std::vector<CaptureView>> loadCaptureViews(const std::string& transforms_path) {
  LFM_ASSIGN_OR_RETURN(json root, parseJsonFile(transforms_path));
  if (!root.is_object()) return invalidData(transforms_path + ": expected a JSON object at the top level");
  LFM_ASSIGN_OR_RETURN(Intrinsics top, readIntrinsics(root, transforms_path + ": "));
  auto frames = root.find("frames");
  if (frames == root.end()) return invalidData(transforms_path + ": frames: missing field");
  if (!frames->is_array() || frames->empty()) {
    return invalidData(transforms_path + ": frames: expected a non-empty array");
  }
  const fs::path folder = fs::path(transforms_path).parent_path();
  std::vector<CaptureView> views;
  for (size_t i = 0; i < frames->size(); ++i) {
    const std::string where = transforms_path + ": frames[" + std::to_string(i) + "]";
    LFM_ASSIGN_OR_RETURN(CaptureView view, readFrame((*frames)[i], top, folder, where));
    views.push_back(std::move(view));
  }
  return views;
}

}  // namespace lfm::app
