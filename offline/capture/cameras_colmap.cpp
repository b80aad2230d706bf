#include "offline/capture/cameras_colmap.h"

#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <string_view>

#include "offline/capture/input_file.h"

namespace lfm {
namespace {

namespace fs = std::filesystem;

struct Line {
  size_t number = 0;  // 1-based, for messages
  std::string text;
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

// One cameras.txt line: CAMERA_ID MODEL WIDTH HEIGHT PARAMS[].
Status parseCameraLine(const std::vector<std::string_view>& tokens, const std::string& where, uint32_t* id,
                       CameraIntrinsics* out) {
  if (tokens.size() < 4) return invalidData(where + ": expected CAMERA_ID MODEL WIDTH HEIGHT PARAMS[]");
  LFM_RETURN_IF_ERROR(parseId(tokens[0], where + ": CAMERA_ID", id));
  const ColmapCameraModel* model = colmapModelNamed(tokens[1]);
  if (!model || !model->supported) {
    return {StatusCode::Unsupported, where + ": MODEL: unsupported camera model " + std::string(tokens[1]) +
                                         " (supported: " + supportedColmapModels() + ")"};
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
  LFM_ASSIGN_OR_RETURN(*out, colmapIntrinsics(*model, params, width, height, where));
  return Status::ok();
}

// Fills model->cameras; the first line of each CAMERA_ID is kept for the duplicate message.
Status readCamerasText(const std::string& path, ColmapModel* model) {
  LFM_ASSIGN_OR_RETURN(std::vector<Line> lines, readLines(path));
  std::map<uint32_t, size_t> first_line;
  for (const Line& line : lines) {
    if (isCommentOrBlank(line.text)) continue;
    std::string where = path + ":" + std::to_string(line.number);
    uint32_t id = 0;
    CameraIntrinsics intrinsics;
    LFM_RETURN_IF_ERROR(parseCameraLine(splitTokens(line.text), where, &id, &intrinsics));
    auto [it, inserted] = first_line.emplace(id, line.number);
    if (!inserted) {
      return invalidData(where + ": CAMERA_ID " + std::to_string(id) + " is defined twice (first at line " +
                         std::to_string(it->second) + ")");
    }
    model->cameras.emplace(id, intrinsics);
  }
  if (model->cameras.empty()) return invalidData(path + ": no cameras");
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
Result<ColmapImage> parseImageLine(const Line& line, const std::string& where) {
  std::vector<std::string_view> tokens = splitTokens(line.text);
  if (tokens.size() < 10) {
    return invalidData(where + ": expected IMAGE_ID QW QX QY QZ TX TY TZ CAMERA_ID NAME, got " +
                       std::to_string(tokens.size()) + " fields");
  }
  ColmapImage image;
  image.where = where;
  LFM_RETURN_IF_ERROR(parseId(tokens[0], where + ": IMAGE_ID", &image.image_id));
  const char* const q_names[] = {"QW", "QX", "QY", "QZ"};
  for (size_t i = 0; i < 4; ++i)
    LFM_RETURN_IF_ERROR(parseDouble(tokens[1 + i], where + ": " + q_names[i], &image.qvec[i]));
  const char* const t_names[] = {"TX", "TY", "TZ"};
  for (size_t i = 0; i < 3; ++i)
    LFM_RETURN_IF_ERROR(parseDouble(tokens[5 + i], where + ": " + t_names[i], &image.tvec[i]));
  LFM_RETURN_IF_ERROR(parseId(tokens[8], where + ": CAMERA_ID", &image.camera_id));
  image.name = imageName(line.text, tokens);
  return image;
}

// Entries are two lines: the pose, then the 2D points (possibly empty, hence not skipped as
// blank). Comments and blank lines between entries are skipped.
Status readImagesText(const std::string& path, ColmapModel* model) {
  LFM_ASSIGN_OR_RETURN(std::vector<Line> lines, readLines(path));
  std::map<uint32_t, size_t> image_ids;  // IMAGE_ID → line, to reject duplicates
  for (size_t i = 0; i < lines.size(); ++i) {
    if (isCommentOrBlank(lines[i].text)) continue;
    std::string where = path + ":" + std::to_string(lines[i].number);
    LFM_ASSIGN_OR_RETURN(ColmapImage image, parseImageLine(lines[i], where));
    auto [it, inserted] = image_ids.emplace(image.image_id, lines[i].number);
    if (!inserted) {
      return invalidData(where + ": IMAGE_ID " + std::to_string(image.image_id) + " appears twice (first at line " +
                         std::to_string(it->second) + ")");
    }
    model->images.push_back(std::move(image));
    ++i;  // the POINTS2D line
  }
  return Status::ok();
}

}  // namespace

Result<ColmapModel> readColmapText(const std::string& model_folder) {
  ColmapModel model;
  model.cameras_path = (fs::path(model_folder) / "cameras.txt").string();
  model.images_path = (fs::path(model_folder) / "images.txt").string();
  LFM_RETURN_IF_ERROR(readCamerasText(model.cameras_path, &model));
  LFM_RETURN_IF_ERROR(readImagesText(model.images_path, &model));
  return model;
}

Result<std::vector<CaptureFrame>> loadColmapText(const std::string& model_folder, const std::string& image_folder) {
  LFM_ASSIGN_OR_RETURN(ColmapModel model, readColmapText(model_folder));
  return colmapFrames(model, {image_folder, true});
}

}  // namespace lfm
