#include "offline/bc1_encode.h"

namespace lfm {

std::vector<uint8_t> encodeBc1(const uint8_t*, uint32_t width, uint32_t height, Bc1Quality, unsigned) {
  return std::vector<uint8_t>(size_t(width / 4) * (height / 4) * 8, 0);
}

Result<Atlas> compressAtlasBc1(const Atlas&, const ScaleBias&, Bc1Quality, unsigned, Bc1AtlasStats*) {
  return invalidArgument("compressAtlasBc1: not implemented yet");
}

}  // namespace lfm
