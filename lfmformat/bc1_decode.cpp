#include "lfmformat/bc1_decode.h"

#include <array>
#include <cstddef>

namespace lfm {

namespace {

using Rgb8 = std::array<int, 3>;

Rgb8 widen565(uint16_t c) {
  const int r = (c >> 11) & 31, g = (c >> 5) & 63, b = c & 31;
  return {(r << 3) | (r >> 2), (g << 2) | (g >> 4), (b << 3) | (b >> 2)};
}

// Integer mix (w0 · a + w1 · b) / (w0 + w1), rounded to nearest.
Rgb8 mix(const Rgb8& a, const Rgb8& b, int w0, int w1) {
  Rgb8 out;
  const int total = w0 + w1;
  for (int c = 0; c < 3; ++c) out[size_t(c)] = (w0 * a[size_t(c)] + w1 * b[size_t(c)] + total / 2) / total;
  return out;
}

std::array<Rgb8, 4> palette(uint16_t c0, uint16_t c1) {
  const Rgb8 a = widen565(c0), b = widen565(c1);
  if (c0 > c1) return {a, b, mix(a, b, 2, 1), mix(a, b, 1, 2)};
  return {a, b, mix(a, b, 1, 1), Rgb8{0, 0, 0}};
}

}  // namespace

std::vector<uint8_t> decodeBc1ToRgba8(const std::vector<uint8_t>& blocks, uint32_t width, uint32_t height) {
  std::vector<uint8_t> out(size_t(width) * height * 4, 255);
  const uint32_t columns = (width + 3) / 4, rows = (height + 3) / 4;
  for (uint32_t by = 0; by < rows; ++by)
    for (uint32_t bx = 0; bx < columns; ++bx) {
      const uint8_t* block = &blocks[(size_t(by) * columns + bx) * 8];
      const uint16_t c0 = uint16_t(block[0] | (block[1] << 8)), c1 = uint16_t(block[2] | (block[3] << 8));
      const uint32_t bits =
          uint32_t(block[4]) | (uint32_t(block[5]) << 8) | (uint32_t(block[6]) << 16) | (uint32_t(block[7]) << 24);
      const std::array<Rgb8, 4> colours = palette(c0, c1);
      for (uint32_t y = 0; y < 4; ++y)
        for (uint32_t x = 0; x < 4; ++x) {
          const uint32_t px = bx * 4 + x, py = by * 4 + y;
          if (px >= width || py >= height) continue;
          const Rgb8& colour = colours[(bits >> (2 * (y * 4 + x))) & 3];
          uint8_t* texel = &out[(size_t(py) * width + px) * 4];
          for (int c = 0; c < 3; ++c) texel[c] = uint8_t(colour[size_t(c)]);
        }
    }
  return out;
}

}  // namespace lfm
