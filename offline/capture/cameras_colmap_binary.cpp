#include "offline/capture/cameras_colmap_binary.h"

#include <bit>
#include <cmath>
#include <filesystem>
#include <map>

#include "lfmformat/byte_cursor.h"
#include "offline/capture/file_cursor.h"

namespace lfm {
namespace {

namespace fs = std::filesystem;

// The smallest records the counts must leave room for: a camera is CAMERA_ID, MODEL_ID (u32
// each), WIDTH, HEIGHT (u64 each) and at least 3 doubles; an image is IMAGE_ID, 7 doubles,
// CAMERA_ID, at least NAME's NUL, and the u64 point count.
constexpr uint64_t kMinCameraBytes = 4 + 4 + 8 + 8 + 3 * 8;
constexpr uint64_t kMinImageBytes = 4 + 7 * 8 + 4 + 1 + 8;
constexpr uint64_t kPoint2DBytes = 8 + 8 + 8;  // X, Y (double) and POINT3D_ID (u64)

// A record's place, for messages: "sparse/images.bin at offset 96: image 1" (offset: where the record starts).
std::string recordWhere(const std::string& path, uint64_t offset, const std::string& record) {
  return path + " at offset " + std::to_string(offset) + ": " + record;
}

Status readFiniteF64(FileCursor& in, const std::string& field, double* out) {
  const uint64_t offset = in.offset();
  uint64_t bits = 0;
  LFM_RETURN_IF_ERROR(in.readU64(field, &bits));
  *out = std::bit_cast<double>(bits);
  if (!std::isfinite(*out)) return in.error(offset, field, "NaN or infinite, expected a finite number");
  return Status::ok();
}

// The record count at the start of a file, checked against what the rest of the file can hold.
Status readCount(FileCursor& in, const char* what, uint64_t min_record_bytes, uint64_t* count) {
  const std::string field = std::string("number of ") + what;
  LFM_RETURN_IF_ERROR(in.readU64(field, count));
  if (*count == 0) return invalidData(in.path() + ": no " + what);
  if (*count > in.remaining() / min_record_bytes) {
    return in.error(0, field,
                    std::to_string(*count) + " needs at least " + std::to_string(min_record_bytes) +
                        " bytes each, but only " + std::to_string(in.remaining()) + " bytes follow");
  }
  return Status::ok();
}

Status expectEnd(const FileCursor& in, const char* last) {
  if (in.remaining() == 0) return Status::ok();
  return invalidData(in.path() + " at offset " + std::to_string(in.offset()) + ": " + std::to_string(in.remaining()) +
                     " bytes after the last " + last + ", expected the end of the file");
}

// One cameras.bin record: CAMERA_ID u32, MODEL_ID i32, WIDTH u64, HEIGHT u64, PARAMS double[].
Status readCameraRecord(FileCursor& in, uint64_t index, uint32_t* id, CameraIntrinsics* out) {
  const std::string record = "camera " + std::to_string(index);
  const std::string where = recordWhere(in.path(), in.offset(), record);
  LFM_RETURN_IF_ERROR(in.readU32(record + ": CAMERA_ID", id));
  const uint64_t model_offset = in.offset();
  uint32_t model_bits = 0;
  LFM_RETURN_IF_ERROR(in.readU32(record + ": MODEL_ID", &model_bits));
  const int32_t model_id = std::bit_cast<int32_t>(model_bits);
  const ColmapCameraModel* model = colmapModelWithId(model_id);
  if (!model) {
    return in.error(model_offset, record + ": MODEL_ID",
                    std::to_string(model_id) + " is not a COLMAP camera model id (0 ... 11)");
  }
  if (!model->supported) {
    const Status message = in.error(model_offset, record + ": MODEL_ID",
                                    "unsupported camera model " + std::to_string(model_id) + " (" +
                                        std::string(model->name) + "; supported: " + supportedColmapModels() + ")");
    return {StatusCode::Unsupported, message.message()};
  }
  uint64_t size[2] = {0, 0};
  const char* const size_names[] = {"WIDTH", "HEIGHT"};
  for (int i = 0; i < 2; ++i) {
    const uint64_t offset = in.offset();
    LFM_RETURN_IF_ERROR(in.readU64(record + ": " + size_names[i], &size[i]));
    if (size[i] > UINT32_MAX) {
      return in.error(offset, record + ": " + size_names[i],
                      std::to_string(size[i]) + ", expected at most " + std::to_string(UINT32_MAX));
    }
  }
  std::vector<double> params(model->param_count);
  for (size_t i = 0; i < params.size(); ++i)
    LFM_RETURN_IF_ERROR(readFiniteF64(in, record + ": PARAMS[" + std::to_string(i) + "]", &params[i]));
  LFM_ASSIGN_OR_RETURN(*out, colmapIntrinsics(*model, params, uint32_t(size[0]), uint32_t(size[1]), where));
  return Status::ok();
}

Status readCamerasBinary(const std::string& path, ColmapModel* model) {
  LFM_ASSIGN_OR_RETURN(FileCursor in, FileCursor::open(path, "a COLMAP binary file"));
  uint64_t count = 0;
  LFM_RETURN_IF_ERROR(readCount(in, "cameras", kMinCameraBytes, &count));
  std::map<uint32_t, uint64_t> first_record;  // CAMERA_ID → record index, to reject duplicates
  for (uint64_t i = 0; i < count; ++i) {
    const uint64_t offset = in.offset();
    uint32_t id = 0;
    CameraIntrinsics intrinsics;
    LFM_RETURN_IF_ERROR(readCameraRecord(in, i, &id, &intrinsics));
    auto [it, inserted] = first_record.emplace(id, i);
    if (!inserted) {
      return invalidData(recordWhere(path, offset, "camera " + std::to_string(i)) + ": CAMERA_ID " +
                         std::to_string(id) + " is defined twice (first by camera " + std::to_string(it->second) + ")");
    }
    model->cameras.emplace(id, intrinsics);
  }
  return expectEnd(in, "camera");
}

// One images.bin record: IMAGE_ID u32, QW QX QY QZ TX TY TZ double, CAMERA_ID u32, NAME (NUL-
// terminated), then the u64 count of POINTS2D (X, Y double, POINT3D_ID u64), which are skipped
// without being read.
Result<ColmapImage> readImageRecord(FileCursor& in, uint64_t index) {
  const std::string record = "image " + std::to_string(index);
  ColmapImage image;
  image.where = recordWhere(in.path(), in.offset(), record);
  LFM_RETURN_IF_ERROR(in.readU32(record + ": IMAGE_ID", &image.image_id));
  const char* const names[] = {"QW", "QX", "QY", "QZ", "TX", "TY", "TZ"};
  for (size_t i = 0; i < 7; ++i) {
    double* value = i < 4 ? &image.qvec[i] : &image.tvec[i - 4];
    LFM_RETURN_IF_ERROR(readFiniteF64(in, record + ": " + names[i], value));
  }
  LFM_RETURN_IF_ERROR(in.readU32(record + ": CAMERA_ID", &image.camera_id));
  const uint64_t name_offset = in.offset();
  LFM_RETURN_IF_ERROR(in.readNulTerminated(record + ": NAME", &image.name));
  if (image.name.empty()) return in.error(name_offset, record + ": NAME", "empty, expected a file name");
  const uint64_t count_offset = in.offset();
  uint64_t points = 0, point_bytes = 0;
  LFM_RETURN_IF_ERROR(in.readU64(record + ": number of POINTS2D", &points));
  if (!checkedMul(points, kPoint2DBytes, &point_bytes) || point_bytes > in.remaining()) {
    return in.error(count_offset, record + ": number of POINTS2D",
                    std::to_string(points) + " needs " + std::to_string(kPoint2DBytes) + " bytes each, but only " +
                        std::to_string(in.remaining()) + " bytes follow");
  }
  LFM_RETURN_IF_ERROR(in.skip(record + ": POINTS2D", point_bytes));
  return image;
}

Status readImagesBinary(const std::string& path, ColmapModel* model) {
  LFM_ASSIGN_OR_RETURN(FileCursor in, FileCursor::open(path, "a COLMAP binary file"));
  uint64_t count = 0;
  LFM_RETURN_IF_ERROR(readCount(in, "images", kMinImageBytes, &count));
  std::map<uint32_t, uint64_t> first_record;  // IMAGE_ID → record index, to reject duplicates
  for (uint64_t i = 0; i < count; ++i) {
    LFM_ASSIGN_OR_RETURN(ColmapImage image, readImageRecord(in, i));
    auto [it, inserted] = first_record.emplace(image.image_id, i);
    if (!inserted) {
      return invalidData(image.where + ": IMAGE_ID " + std::to_string(image.image_id) +
                         " appears twice (first in image " + std::to_string(it->second) + ")");
    }
    model->images.push_back(std::move(image));
  }
  return expectEnd(in, "image");
}

}  // namespace

Result<ColmapModel> readColmapBinary(const std::string& model_folder) {
  ColmapModel model;
  model.cameras_path = (fs::path(model_folder) / "cameras.bin").string();
  model.images_path = (fs::path(model_folder) / "images.bin").string();
  LFM_RETURN_IF_ERROR(readCamerasBinary(model.cameras_path, &model));
  LFM_RETURN_IF_ERROR(readImagesBinary(model.images_path, &model));
  return model;
}

Result<std::vector<CaptureFrame>> loadColmapBinary(const std::string& model_folder, const std::string& image_folder) {
  LFM_ASSIGN_OR_RETURN(ColmapModel model, readColmapBinary(model_folder));
  return colmapFrames(model, {image_folder, true});
}

}  // namespace lfm
