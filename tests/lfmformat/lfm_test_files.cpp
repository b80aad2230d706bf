#include "lfm_test_files.h"

#include <gtest/gtest.h>

#include "lfmformat/byte_cursor.h"
#include "lfmformat/crc32.h"
#include "lfmformat/layout.h"
#include "lfmformat/sample_file.h"

namespace lfm::test {

std::vector<uint8_t> bytesOf(const LfmFile& file, const WriteOptions& options) {
  Result<std::vector<uint8_t>> bytes = serializeLfm(file, options);
  EXPECT_TRUE(bytes.isOk()) << bytes.status().toString();
  return bytes.isOk() ? bytes.value() : std::vector<uint8_t>{};
}

LfmFile minimalLfm() {
  LfmFile f;
  f.geometry = makeSampleLfm().geometry;
  return f;
}

std::vector<RawChunk> rawChunks(const std::vector<uint8_t>& file) {
  std::vector<RawChunk> chunks;
  const uint32_t count = loadU32(&file[layout::kOffChunkCount]);
  const uint64_t dir = loadU64(&file[layout::kOffDirectoryOffset]);
  // Mutated files may claim anything: list only the entries that lie inside the file.
  for (uint32_t i = 0; i < count; ++i) {
    const uint64_t e = dir + uint64_t(i) * layout::kEntrySize;
    if (dir > file.size() || e + layout::kEntrySize > file.size()) break;
    chunks.push_back({loadU32(&file[e + layout::kEntOffType]), e, loadU64(&file[e + layout::kEntOffOffset]),
                      loadU64(&file[e + layout::kEntOffSize])});
  }
  return chunks;
}

const RawChunk& rawChunk(const std::vector<uint8_t>& file, uint32_t type) {
  static std::vector<RawChunk> chunks;
  chunks = rawChunks(file);
  for (const RawChunk& c : chunks)
    if (c.type == type) return c;
  ADD_FAILURE() << "no such chunk";
  return chunks.front();
}

void resealChecksums(std::vector<uint8_t>& file) {
  for (const RawChunk& c : rawChunks(file))
    if (c.offset <= file.size() && c.size <= file.size() - c.offset)
      storeU32(&file[c.entry_offset + layout::kEntOffCrc], crc32({file.data() + c.offset, c.size}));
  const uint32_t count = loadU32(&file[layout::kOffChunkCount]);
  const uint64_t dir = loadU64(&file[layout::kOffDirectoryOffset]);
  if (dir <= file.size() && uint64_t(count) * layout::kEntrySize <= file.size() - dir)
    storeU32(&file[layout::kOffDirectoryCrc], crc32({file.data() + dir, uint64_t(count) * layout::kEntrySize}));
  storeU32(&file[layout::kOffHeaderCrc], crc32({file.data(), layout::kOffHeaderCrc}));
}

void resealHeader(std::vector<uint8_t>& file) {
  storeU32(&file[layout::kOffHeaderCrc], crc32({file.data(), layout::kOffHeaderCrc}));
}

void patchU32(std::vector<uint8_t>& file, uint64_t offset, uint32_t value) { storeU32(&file[offset], value); }
void patchU64(std::vector<uint8_t>& file, uint64_t offset, uint64_t value) { storeU64(&file[offset], value); }

}  // namespace lfm::test
