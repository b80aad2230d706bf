#pragma once
// .lfm writer. serializeLfm lays out a model as docs/lfm-format.md says; writeLfmFile puts it on
// disk crash-safely (see atomic_file.h): afterwards the path holds the old file or the new one.
// Both refuse a model that validateModel rejects, so the writer never makes a file the reader
// would turn down.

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
};

Result<std::vector<uint8_t>> serializeLfm(const LfmFile& file, const WriteOptions& options = {});

Status writeLfmFile(const std::string& path, const LfmFile& file, const WriteOptions& options = {},
                    const WriteFaultInjection* fault = nullptr);

}  // namespace lfm
