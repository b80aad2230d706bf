#pragma once
// An .lfm's atlases as files other tools read, and a JSON index that says which tile of which
// file holds each triangle's and vertex's maps (docs/lfminfo.md, "--export-atlases").

#include <cstdint>
#include <string>
#include <vector>

#include "lfmformat/model.h"
#include "lfmformat/status.h"

namespace lfm {

// A file to write, named relative to the export folder.
struct ExportedFile {
  std::string name;
  std::vector<uint8_t> bytes;
};

inline constexpr const char* kAtlasIndexName = "atlases.json";

// "atlas-007.dds" or "atlas-007.exr": the file name of atlas `id` in `format`.
std::string atlasFileName(uint32_t id, TexelFormat format);

// The files of an atlas export of `file` (any model that passes validateModel), in atlas
// order, then the index (kAtlasIndexName):
// - BC1 atlases: DDS with the stored blocks unchanged (encodeDdsBc1);
// - RGBA16F atlases: EXR, RGBA half, the stored halves unchanged;
// - RGBA8 atlases: EXR, RGBA float, each stored byte / 255 (what every CPU reader decodes);
//   EXR has no 8-bit type, and byte / 255 in float gives the byte back exactly (× 255, rounded).
// Texels are as stored: before the scale/bias that the index lists. EXR files are ZIP-compressed
// (lossless). `source` is recorded in the index (the .lfm's file name).
// Errors: InvalidData when validateModel fails; Unsupported when the file has no atlases;
// Internal when encoding fails.
Result<std::vector<ExportedFile>> exportAtlases(const LfmFile& file, const std::string& source);

}  // namespace lfm
