#pragma once
// One line on how a chunk's payload is encoded, for lfminfo ("Draco, 16-bit positions",
// "bit planes 2+13 bits, zstd 4.1 KB → 1.9 KB"). Reads only the chunk's fixed header fields,
// bounds-checked, and checks nothing else: a damaged chunk gets "?" where its fields don't fit.

#include <cstdint>
#include <span>
#include <string>

namespace lfm {

std::string describeChunkEncoding(uint32_t type, std::span<const uint8_t> payload);

}  // namespace lfm
