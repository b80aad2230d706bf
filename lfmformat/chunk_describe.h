#pragma once
// One line on how a chunk's payload is encoded, for lfminfo ("Draco, 16-bit positions",
// "byte planes 2+13 bits, zstd 26112 B -> 4180 B"). Reads only the chunk's fixed header fields,
// bounds-checked, and checks nothing else: a damaged chunk gets "?" where its fields don't fit.

#include <cstdint>
#include <span>
#include <string>

namespace lfm {

std::string describeChunkEncoding(uint32_t type, std::span<const uint8_t> payload);

}  // namespace lfm
