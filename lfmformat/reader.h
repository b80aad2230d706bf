#pragma once
// Strict .lfm reader (docs/lfm-format.md). Works on bytes the caller holds (a vector or a memory
// map); nothing is allocated before the size that justifies it has been checked against the
// file, and every failure is a Status naming the chunk, the file offset and what was expected.

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "lfmformat/model.h"
#include "lfmformat/status.h"

namespace lfm {

struct ChunkEntry {
  uint32_t type = 0;   // four ASCII letters, little-endian
  uint32_t flags = 0;  // bit 0: required
  uint64_t offset = 0, size = 0;
  uint32_t crc32 = 0;

  bool required() const { return flags & 1u; }
  std::string typeName() const;  // "GEOM", or escaped bytes for a non-ASCII tag
};

struct FileDirectory {
  uint16_t major_version = 0, minor_version = 0;
  uint64_t file_size = 0;
  std::vector<ChunkEntry> chunks;  // in file order
};

struct ReadOptions {
  // Off only for fuzzing, so that mutated files reach the chunk decoders behind the CRCs.
  bool verify_checksums = true;
};

// Checks the header, the directory and the padding between chunks (not chunk contents).
Result<FileDirectory> readDirectory(std::span<const uint8_t> file, const ReadOptions& options = {});

// Verifies every chunk's CRC, decodes every known chunk, skips unknown optional ones, rejects
// unknown required ones and runs validateModel on the result.
Result<LfmFile> readLfm(std::span<const uint8_t> file, const ReadOptions& options = {});

// The whole file at path; errors name the path.
Result<std::vector<uint8_t>> readFileBytes(const std::string& path);
Result<LfmFile> readLfmFile(const std::string& path, const ReadOptions& options = {});

}  // namespace lfm

namespace lfm {

// The META chunk's JSON text after checking its CRC; empty when the file has none.
Result<std::string> readMetadataJson(std::span<const uint8_t> file, const FileDirectory& directory);

}  // namespace lfm
