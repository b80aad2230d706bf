#pragma once
// BC1 atlases as DirectDraw Surface files, the container most texture tools read: the stored
// blocks unchanged behind a 128-byte legacy header with FourCC "DXT1" (Microsoft's "DDS
// Programming Guide": DDS_HEADER and DDS_PIXELFORMAT), one mip level.

#include <cstdint>
#include <vector>

#include "lfmformat/model.h"

namespace lfm {

inline constexpr size_t kDdsHeaderBytes = 128;  // "DDS " + the 124-byte DDS_HEADER

// atlas: a well-formed BC1 atlas (validateModel: width and height multiples of 4, texels
// exactly its blocks). Returns the header followed by atlas.texels byte for byte.
std::vector<uint8_t> encodeDdsBc1(const Atlas& atlas);

}  // namespace lfm
