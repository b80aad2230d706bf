#pragma once
// The rules of docs/lfm-format.md that span chunks or concern values rather than layout:
// counts that must agree, every index against what it indexes, orthonormal frames, segment
// tiling and bounds, atlas shapes. The reader runs it on every file it returns and the writer
// on every model it is asked to write, so no file the writer makes is one the reader rejects.

#include <cstdint>
#include <vector>

#include "lfmformat/model.h"
#include "lfmformat/status.h"

namespace lfm {

// Payload offsets of a model's chunks in its file, so that errors can name a byte offset.
// Default-constructed: the model is in memory and errors say so.
struct ChunkOffsets {
  bool from_file = false;
  uint64_t geometry = 0, frames = 0, segments = 0, terms = 0, diffuse = 0, surface_refs = 0, view_refs = 0;
  std::vector<uint64_t> atlases;
};

Status validateModel(const LfmFile& file, const ChunkOffsets& offsets = {});

}  // namespace lfm
