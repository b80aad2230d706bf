#pragma once
// One zstd frame per compact chunk (docs/lfm-format.md, 1.1). Decompression is strict: the
// caller says how many bytes the chunk's counts imply, and the frame must declare exactly that
// content size, decompress to exactly that many bytes and end exactly where the chunk ends. No
// buffer is sized from the stream itself, so a hostile frame cannot make the reader allocate.

#include <cstdint>
#include <span>
#include <vector>

#include "lfmformat/byte_cursor.h"
#include "lfmformat/status.h"

namespace lfm {

// The level the writer uses: the tables are small (≤ a few MB), so a high level costs
// milliseconds, and zstd's decoding speed does not depend on it.
inline constexpr int kZstdLevel = 19;

// A zstd frame of bytes, with its content size in the frame header (the reader requires it).
std::vector<uint8_t> zstdCompress(std::span<const uint8_t> bytes);

// Decompresses the next `compressed_size` bytes of `in` into exactly `expected_size` bytes.
// expected_size must already be justified by counts the reader trusts (it is allocated).
Status zstdDecompressExact(ByteReader& in, const char* field, uint64_t compressed_size, uint64_t expected_size,
                           std::vector<uint8_t>* out);

}  // namespace lfm
