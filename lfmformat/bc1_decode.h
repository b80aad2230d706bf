#pragma once
// BC1 (DXT1, VK_FORMAT_BC1_RGB_UNORM_BLOCK) decoded to RGBA8 on the CPU: the project's one
// reference BC1 decoder. The converter measures BC1 error with it, the CPU reference decoder
// samples through it, and the renderer uses it for devices without BC1 sampling and for CPU
// rasterisers where sampling RGBA8 is cheaper than decoding BC1 per lookup.

#include <cstdint>
#include <vector>

namespace lfm {

// blocks: ⌈width / 4⌉ × ⌈height / 4⌉ blocks of 8 bytes, row-major (texelBytes(Bc1Rgb, …)).
// Returns width × height × 4 bytes, alpha 255. Colours: the 5:6:5 endpoints widened by bit
// replication; with c0 > c1 (as 16-bit numbers) the two middle entries are (2·c0 + c1) / 3 and
// (c0 + 2·c1) / 3, else (c0 + c1) / 2 and black (RGB_UNORM: no transparency), rounded to nearest.
std::vector<uint8_t> decodeBc1ToRgba8(const std::vector<uint8_t>& blocks, uint32_t width, uint32_t height);

}  // namespace lfm
