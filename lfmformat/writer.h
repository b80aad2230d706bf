#pragma once
// .lfm writer. serializeLfm lays out a model as docs/lfm-format.md says; writeLfmFile puts it on
// disk crash-safely (see atomic_file.h): afterwards the path holds the old file or the new one.
// Both refuse a model that validateModel rejects, so the writer never makes a file the reader
// would turn down.
//
// Reading a written file gives back the model exactly. A 1.1 file holds frames in FRMC's compact
// form (frame_codec.h) when every frame is one it stores exactly (storedFrame(f) == f, as the
// converter's are), else in FRAM's f32 form; the reference tables are always compact.

#include <cstdint>
#include <string>
#include <vector>

#include "lfmformat/atomic_file.h"
#include "lfmformat/model.h"
#include "lfmformat/status.h"

namespace lfm {

// A chunk to append verbatim after the model's own: tools and tests use it for chunk types this
// library does not model (a future optional chunk, a required one to test rejection).
struct ExtraChunk {
  uint32_t type = 0;
  bool required = false;
  std::vector<uint8_t> payload;
};

struct WriteOptions {
  std::vector<ExtraChunk> extra_chunks;
  uint16_t minor_version_override = 0;  // 0: this library's minor version; tests write "future" files
  // Writes a 1.0 file: FRAM, DIFF, SREF and VREF in their 1.0 encodings (f32 frames, 8-byte
  // references), minor version 0, GEOM's flags (1.2) as the reserved 0 they were: closed_oriented
  // is not kept. For tests and for readers that predate 1.1. A file whose minor version is below
  // 2 (override 1) likewise has no GEOM flags.
  bool legacy_1_0 = false;
};

Result<std::vector<uint8_t>> serializeLfm(const LfmFile& file, const WriteOptions& options = {});

Status writeLfmFile(const std::string& path, const LfmFile& file, const WriteOptions& options = {},
                    const WriteFaultInjection* fault = nullptr);

}  // namespace lfm
