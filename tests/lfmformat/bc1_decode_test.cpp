#include "lfmformat/bc1_decode.h"

#include <gtest/gtest.h>

namespace lfm {
namespace {

std::vector<uint8_t> block(uint16_t c0, uint16_t c1, uint32_t indices) {
  return {uint8_t(c0),           uint8_t(c0 >> 8),       uint8_t(c1),           uint8_t(c1 >> 8), uint8_t(indices),
          uint8_t(indices >> 8), uint8_t(indices >> 16), uint8_t(indices >> 24)};
}

// Red 0xF800 and blue 0x001F: c0 > c1, four colours; indices 0, 1, 2, 3 along the first row.
TEST(Bc1Decode, FourColourBlockInterpolatesThirds) {
  const std::vector<uint8_t> rgba = decodeBc1ToRgba8(block(0xF800, 0x001F, 0b11100100), 4, 4);
  ASSERT_EQ(rgba.size(), 64u);
  const uint8_t expected[4][4] = {{255, 0, 0, 255}, {0, 0, 255, 255}, {170, 0, 85, 255}, {85, 0, 170, 255}};
  for (int x = 0; x < 4; ++x)
    for (int c = 0; c < 4; ++c) EXPECT_EQ(rgba[size_t(x) * 4 + size_t(c)], expected[x][c]) << x << "," << c;
  EXPECT_EQ(rgba[4 * 4], 255);  // second row: index 0 → red
}

// c0 ≤ c1: three colours and black (no transparency in BC1_RGB).
TEST(Bc1Decode, ThreeColourBlockHasHalfAndBlack) {
  const std::vector<uint8_t> rgba = decodeBc1ToRgba8(block(0x001F, 0xF800, 0b11100100), 4, 4);
  const uint8_t expected[4][4] = {{0, 0, 255, 255}, {255, 0, 0, 255}, {128, 0, 128, 255}, {0, 0, 0, 255}};
  for (int x = 0; x < 4; ++x)
    for (int c = 0; c < 4; ++c) EXPECT_EQ(rgba[size_t(x) * 4 + size_t(c)], expected[x][c]) << x << "," << c;
}

// A 6 × 2 image is two blocks wide, one high; texels past the image are dropped.
TEST(Bc1Decode, PartialBlocksAtTheEdge) {
  std::vector<uint8_t> blocks = block(0xFFFF, 0xFFFF, 0);  // white
  const std::vector<uint8_t> green = block(0x07E0, 0x07E0, 0);
  blocks.insert(blocks.end(), green.begin(), green.end());
  const std::vector<uint8_t> rgba = decodeBc1ToRgba8(blocks, 6, 2);
  ASSERT_EQ(rgba.size(), 6u * 2u * 4u);
  EXPECT_EQ(rgba[(1 * 6 + 3) * 4 + 0], 255);  // (3, 1): first block, white
  EXPECT_EQ(rgba[(1 * 6 + 5) * 4 + 0], 0);    // (5, 1): second block, green
  EXPECT_EQ(rgba[(1 * 6 + 5) * 4 + 1], 255);
}

}  // namespace
}  // namespace lfm
