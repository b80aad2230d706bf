#pragma once
// COLMAP binary models: cameras.bin and images.bin as COLMAP writes them (little-endian; layout
// in docs/conventions.md, "COLMAP binary model"). points3D.bin is not read. Same models, same
// records and the same frames as the text encoding (cameras_colmap.h).

#include <string>
#include <vector>

#include "lfmformat/status.h"
#include "offline/capture/camera.h"
#include "offline/capture/colmap_model.h"

namespace lfm {

// model_folder/cameras.bin and images.bin as records. Every read is bounds-checked and nothing is
// allocated from a count before the file is known to hold that many records. Errors name the file,
// the byte offset, the record and the field: truncation, counts larger than the file can hold,
// unknown or unsupported model ids, sizes beyond 32 bits, non-finite numbers, duplicated ids,
// names without their NUL, bytes after the last record.
Result<ColmapModel> readColmapBinary(const std::string& model_folder);

// readColmapBinary, then colmapFrames with every image checked (image_folder: where NAME is found).
Result<std::vector<CaptureFrame>> loadColmapBinary(const std::string& model_folder, const std::string& image_folder);

}  // namespace lfm
