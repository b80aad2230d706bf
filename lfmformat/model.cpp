#include "lfmformat/model.h"

#include <algorithm>
#include <cmath>

namespace lfm {

float positionExtent(const Geometry& g) {
  float lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
  for (size_t i = 0; i < g.positions.size(); ++i) {
    lo[i % 3] = std::min(lo[i % 3], g.positions[i]);
    hi[i % 3] = std::max(hi[i % 3], g.positions[i]);
  }
  return std::max({hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2], 0.0f});
}

float positionTolerance(const Geometry& g) {
  if (g.position_quantization_bits == 0) return 0;
  const uint32_t bits = std::min(g.position_quantization_bits, 24u);  // validated to ≤ 20 elsewhere
  return 1.5f * positionExtent(g) / float((1u << bits) - 1);
}

uint64_t texelBytes(TexelFormat format, uint32_t width, uint32_t height) {
  switch (format) {
    case TexelFormat::Bc1Rgb: return uint64_t((width + 3) / 4) * ((height + 3) / 4) * 8;
    case TexelFormat::Rgba8: return uint64_t(width) * height * 4;
    case TexelFormat::Rgba16f: return uint64_t(width) * height * 8;
  }
  return 0;
}

}  // namespace lfm
