#pragma once
// CRC-32 (ISO-HDLC: the checksum of PNG, zlib and gzip). Hand-written rather than taken from
// zlib because lfmformat depends on Draco and the standard library only; tests cross-check
// it against zlib.

#include <cstdint>
#include <span>

namespace lfm {

// CRC of bytes, continuing from a previous crc (0 to start): crc32(b, crc32(a)) == crc32(a ++ b).
uint32_t crc32(std::span<const uint8_t> bytes, uint32_t crc = 0);

}  // namespace lfm
