#pragma once
// Helpers for tests that build, take apart and corrupt .lfm files byte by byte.

#include <cstdint>
#include <string>
#include <vector>

#include "lfmformat/model.h"
#include "lfmformat/writer.h"

namespace lfm::test {

// Serialises a model; fails the test (and returns empty) if the writer refuses it.
std::vector<uint8_t> bytesOf(const LfmFile& file, const WriteOptions& options = {});

// The sample model with only GEOM: the smallest valid file.
LfmFile minimalLfm();

struct RawChunk {
  uint32_t type = 0;
  uint64_t entry_offset = 0;  // where its directory entry is
  uint64_t offset = 0, size = 0;
};
// Chunks as the directory lists them, read without any checking (for building corruptions).
std::vector<RawChunk> rawChunks(const std::vector<uint8_t>& file);
const RawChunk& rawChunk(const std::vector<uint8_t>& file, uint32_t type);

// Recomputes every chunk CRC, the directory CRC and the header CRC, so that a deliberate
// change reaches the checks behind them.
void resealChecksums(std::vector<uint8_t>& file);
// Recomputes only the header CRC (for header fields that make the directory unreadable).
void resealHeader(std::vector<uint8_t>& file);

void patchU32(std::vector<uint8_t>& file, uint64_t offset, uint32_t value);
void patchU64(std::vector<uint8_t>& file, uint64_t offset, uint64_t value);

}  // namespace lfm::test
