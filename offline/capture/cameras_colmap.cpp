#include "offline/capture/cameras_colmap.h"

#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <string_view>

#include "offline/capture/image.h"
#include "offline/capture/input_file.h"

namespace lfm {
namespace {

namespace fs = std::filesystem;

// |‖q‖ − 1| beyond this is a broken file, not rounding: COLMAP prints 17 significant digits,
// and hand-edited or converted files with 4–6 digits still land well inside it.
constexpr double kQuaternionNormTolerance = 1e-3;

struct Line {
  size_t number = 0;  // 1-based, for messages
  std::string text;
};

struct CameraEntry {
  CameraIntrinsics intrinsics;
  size_t line = 0;
};

// A camera model we read: its name, the number of PARAMS, and their names (for messages).
struct ModelSpec {
  std::string_view name;
  size_t param_count;
  const char* params;
};

constexpr ModelSpec kModels[] = {
    {"SIMPLE_PINHOLE", 3, "f cx cy"},         {"PINHOLE", 4, "fx fy cx cy"},
    {"SIMPLE_RADIAL", 4, "f cx cy k"},        {"RADIAL", 5, "f cx cy k1 k2"},
    {"OPENCV", 8, "fx fy cx cy k1 k2 p1 p2"},
};

Result<std::vector<Line>> readLines(const std::string& path) {
  LFM_RETURN_IF_ERROR(rejectFolder(path, "a COLMAP text file"));
  std::ifstream file(path, std::ios::binary);
  if (!file) return ioError(path + ": cannot open file");
  std::vector<Line> lines;
  std::string text;
  for (size_t number = 1; std::getline(file, text); ++number) {
    if (!text.empty() && text.back() == '\r') text.pop_back();  // files written on Windows
    lines.push_back({number, std::move(text)});
  }
  if (file.bad()) return ioError(path + ": cannot read file");
  return lines;
}

bool isSpace(char c) { return c == ' ' || c == '\t'; }

std::vector<std::string_view> splitTokens(std::string_view text) {
  std::vector<std::string_view> tokens;
  size_t i = 0;
  while (i < text.size()) {
    while (i < text.size() && isSpace(text[i])) ++i;
    size_t start = i;
    while (i < text.size() && !isSpace(text[i])) ++i;
    if (i > start) tokens.push_back(text.substr(start, i - start));
  }
  return tokens;
}

bool isCommentOrBlank(std::string_view text) {
  std::vector<std::string_view> tokens = splitTokens(text);
  return tokens.empty() || tokens[0].front() == '#';
}

Status parseDouble(std::string_view token, const std::string& where, double* out) {
  auto [end, error] = std::from_chars(token.data(), token.data() + token.size(), *out);
  if (error != std::errc() || end != token.data() + token.size() || !std::isfinite(*out)) {
    return invalidData(where + ": '" + std::string(token) + "' is not a finite number");
  }
  return Status::ok();
}

Status parseId(std::string_view token, const std::string& where, uint32_t* out) {
  auto [end, error] = std::from_chars(token.data(), token.data() + token.size(), *out);
  if (error != std::errc() || end != token.data() + token.size()) {
    return invalidData(where + ": '" + std::string(token) + "' is not a whole number in 0.." +
                       std::to_string(UINT32_MAX));
  }
  return Status::ok();
}

// PARAMS in COLMAP's order for model (param_count of them already checked).
CameraIntrinsics intrinsicsFromParams(const ModelSpec& model, const std::vector<double>& p) {
  CameraIntrinsics k;
  bool one_focal = model.name != "PINHOLE" && model.name != "OPENCV";
  size_t c = one_focal ? 1 : 2;  // index of cx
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
  return k;
}

// One cameras.txt line: CAMERA_ID MODEL WIDTH HEIGHT PARAMS[].
// COLMAP's principal point is in the corner convention of camera.h already (the centre of the
// top-left pixel is (0.5, 0.5)), so cx, cy are taken as they are.
Status parseCameraLine(const std::vector<std::string_view>& tokens, const std::string& where, uint32_t* id,
                       CameraIntrinsics* out) {
  if (tokens.size() < 4) return invalidData(where + ": expected CAMERA_ID MODEL WIDTH HEIGHT PARAMS[]");
  LFM_RETURN_IF_ERROR(parseId(tokens[0], where + ": CAMERA_ID", id));
  const ModelSpec* model = nullptr;
  for (const ModelSpec& candidate : kModels) model = candidate.name == tokens[1] ? &candidate : model;
  if (!model) {
    return {StatusCode::Unsupported, where + ": MODEL: unsupported camera model " + std::string(tokens[1]) +
                                         " (supported: SIMPLE_PINHOLE, PINHOLE, SIMPLE_RADIAL, RADIAL, OPENCV)"};
  }
  uint32_t width = 0, height = 0;
  LFM_RETURN_IF_ERROR(parseId(tokens[2], where + ": WIDTH", &width));
  LFM_RETURN_IF_ERROR(parseId(tokens[3], where + ": HEIGHT", &height));
  if (tokens.size() - 4 != model->param_count) {
    return invalidData(where + ": PARAMS: " + std::string(model->name) + " expects " +
                       std::to_string(model->param_count) + " parameters (" + model->params + "), got " +
                       std::to_string(tokens.size() - 4));
  }
  std::vector<double> params(model->param_count);
  for (size_t i = 0; i < params.size(); ++i) {
    LFM_RETURN_IF_ERROR(parseDouble(tokens[4 + i], where + ": PARAMS[" + std::to_string(i) + "]", &params[i]));
  }
  *out = intrinsicsFromParams(*model, params);
  out->width = width;
  out->height = height;
  return checkIntrinsics(*out, where);
}

Result<std::map<uint32_t, CameraEntry>> readCamerasText(const std::string& path) {
  LFM_ASSIGN_OR_RETURN(std::vector<Line> lines, readLines(path));
  std::map<uint32_t, CameraEntry> cameras;
  for (const Line& line : lines) {
    if (isCommentOrBlank(line.text)) continue;
    std::string where = path + ":" + std::to_string(line.number);
    uint32_t id = 0;
    CameraIntrinsics intrinsics;
    LFM_RETURN_IF_ERROR(parseCameraLine(splitTokens(line.text), where, &id, &intrinsics));
    auto [it, inserted] = cameras.emplace(id, CameraEntry{intrinsics, line.number});
    if (!inserted) {
      return invalidData(where + ": CAMERA_ID " + std::to_string(id) + " is defined twice (first at line " +
                         std::to_string(it->second.line) + ")");
    }
  }
  if (cameras.empty()) return invalidData(path + ": no cameras");
  return cameras;
}

// Rotation matrix (row-major) of a unit quaternion w + xi + yj + zk (Hamilton, as COLMAP's Eigen).
std::array<double, 9> rotationFromQuaternion(double w, double x, double y, double z) {
  return {1 - 2 * (y * y + z * z), 2 * (x * y - z * w),     2 * (x * z + y * w),
          2 * (x * y + z * w),     1 - 2 * (x * x + z * z), 2 * (y * z - x * w),
          2 * (x * z - y * w),     2 * (y * z + x * w),     1 - 2 * (x * x + y * y)};
}

// images.txt stores camera_from_world: p_cam = R(q) · p_world + t. Ours is world_from_camera:
// rotation = R(q)ᵀ, and the centre (where p_cam = 0) is position = −R(q)ᵀ · t.
Status parsePose(const std::vector<std::string_view>& tokens, const std::string& where, Camera* camera) {
  double q[4], t[3];
  const char* const q_names[] = {"QW", "QX", "QY", "QZ"};
  for (int i = 0; i < 4; ++i) LFM_RETURN_IF_ERROR(parseDouble(tokens[1 + i], where + ": " + q_names[i], &q[i]));
  const char* const t_names[] = {"TX", "TY", "TZ"};
  for (int i = 0; i < 3; ++i) LFM_RETURN_IF_ERROR(parseDouble(tokens[5 + i], where + ": " + t_names[i], &t[i]));
  double norm = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  if (!(std::fabs(norm - 1) <= kQuaternionNormTolerance)) {
    return invalidData(where + ": QW QX QY QZ has norm " + std::to_string(norm) +
                       ", expected a unit quaternion (1 +- " + std::to_string(kQuaternionNormTolerance) + ")");
  }
  std::array<double, 9> r = rotationFromQuaternion(q[0] / norm, q[1] / norm, q[2] / norm, q[3] / norm);
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) camera->rotation[i * 3 + j] = r[j * 3 + i];
    camera->position[i] = -(r[0 * 3 + i] * t[0] + r[1 * 3 + i] * t[1] + r[2 * 3 + i] * t[2]);
  }
  return Status::ok();
}

// NAME is the rest of the line after CAMERA_ID, so names with spaces survive.
std::string imageName(std::string_view text, const std::vector<std::string_view>& tokens) {
  size_t start = size_t(tokens[9].data() - text.data());
  std::string_view name = text.substr(start);
  while (!name.empty() && isSpace(name.back())) name.remove_suffix(1);
  return std::string(name);
}

// One images.txt pose line: IMAGE_ID QW QX QY QZ TX TY TZ CAMERA_ID NAME.
Result<CaptureFrame> parseImageLine(const Line& line, const std::string& where,
                                    const std::map<uint32_t, CameraEntry>& cameras, const std::string& cameras_path,
                                    const fs::path& image_folder, uint32_t* image_id) {
  std::vector<std::string_view> tokens = splitTokens(line.text);
  if (tokens.size() < 10) {
    return invalidData(where + ": expected IMAGE_ID QW QX QY QZ TX TY TZ CAMERA_ID NAME, got " +
                       std::to_string(tokens.size()) + " fields");
  }
  uint32_t camera_id = 0;
  LFM_RETURN_IF_ERROR(parseId(tokens[0], where + ": IMAGE_ID", image_id));
  CaptureFrame frame;
  LFM_RETURN_IF_ERROR(parsePose(tokens, where, &frame.camera));
  LFM_RETURN_IF_ERROR(parseId(tokens[8], where + ": CAMERA_ID", &camera_id));
  auto camera = cameras.find(camera_id);
  if (camera == cameras.end()) {
    return invalidData(where + ": CAMERA_ID " + std::to_string(camera_id) + " is not in " + cameras_path);
  }
  frame.camera.intrinsics = camera->second.intrinsics;
  frame.image_path = (image_folder / imageName(line.text, tokens)).lexically_normal().string();
  Result<ImageSize> size = readImageSize(frame.image_path);
  if (!size.isOk()) return Status(size.status().code(), where + ": NAME: " + size.status().message());
  const CameraIntrinsics& k = frame.camera.intrinsics;
  if (size.value().width != k.width || size.value().height != k.height) {
    return invalidData(where + ": NAME: image " + frame.image_path + " is " + std::to_string(size.value().width) + "x" +
                       std::to_string(size.value().height) + " but camera " + std::to_string(camera_id) + " in " +
                       cameras_path + " is " + std::to_string(k.width) + "x" + std::to_string(k.height));
  }
  return frame;
}

// Entries are two lines: the pose, then the 2D points (possibly empty, hence not skipped as
// blank). Comments and blank lines between entries are skipped. Frames keep the file's order.
Result<std::vector<CaptureFrame>> readImagesText(const std::string& path,
                                                 const std::map<uint32_t, CameraEntry>& cameras,
                                                 const std::string& cameras_path, const fs::path& image_folder) {
  LFM_ASSIGN_OR_RETURN(std::vector<Line> lines, readLines(path));
  std::vector<CaptureFrame> frames;
  std::map<uint32_t, size_t> image_ids;  // IMAGE_ID → line, to reject duplicates
  for (size_t i = 0; i < lines.size(); ++i) {
    if (isCommentOrBlank(lines[i].text)) continue;
    std::string where = path + ":" + std::to_string(lines[i].number);
    uint32_t image_id = 0;
    LFM_ASSIGN_OR_RETURN(CaptureFrame frame,
                         parseImageLine(lines[i], where, cameras, cameras_path, image_folder, &image_id));
    auto [it, inserted] = image_ids.emplace(image_id, lines[i].number);
    if (!inserted) {
      return invalidData(where + ": IMAGE_ID " + std::to_string(image_id) + " appears twice (first at line " +
                         std::to_string(it->second) + ")");
    }
    frames.push_back(std::move(frame));
    ++i;  // the POINTS2D line
  }
  if (frames.empty()) return invalidData(path + ": no images");
  return frames;
}

}  // namespace

Result<std::vector<CaptureFrame>> loadColmapText(const std::string& model_folder, const std::string& image_folder) {
  std::string cameras_path = (fs::path(model_folder) / "cameras.txt").string();
  std::string images_path = (fs::path(model_folder) / "images.txt").string();
  LFM_ASSIGN_OR_RETURN(auto cameras, readCamerasText(cameras_path));
  return readImagesText(images_path, cameras, cameras_path, fs::path(image_folder));
}

}  // namespace lfm
