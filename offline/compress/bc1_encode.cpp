#include "offline/compress/bc1_encode.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>

#include <squish.h>

#include "lfmformat/bc1_decode.h"
#include "lfmformat/half_float.h"
#include "offline/capture/parallel_for.h"

// stb_dxt compiles clean under -Wall -Wextra -Wshadow (and its directory is a SYSTEM include).
#define STB_DXT_IMPLEMENTATION
#include <stb_dxt.h>

namespace lfm {

namespace {

constexpr size_t kBlockBytes = 8;
constexpr double kPsnrCapDb = 200;

// The 4×4 block at block (bx, by) as 16 RGBA texels, alpha forced to 255: squish's kDxt1 treats
// alpha < 128 as transparent (3-colour mode, index 3), which BC1_RGB would decode as black.
// Texels past the image edge repeat the last row/column.
void gatherBlock(const uint8_t* rgba, uint32_t width, uint32_t height, uint32_t bx, uint32_t by, uint8_t* block) {
  for (uint32_t y = 0; y < 4; ++y)
    for (uint32_t x = 0; x < 4; ++x) {
      const uint32_t px = std::min(bx * 4 + x, width - 1), py = std::min(by * 4 + y, height - 1);
      uint8_t* out = &block[(y * 4 + x) * 4];
      std::memcpy(out, &rgba[(size_t(py) * width + px) * 4], 3);
      out[3] = 255;
    }
}

// BC1 is symmetric under complementing a channel (v → 255 − v): bit replication, the 1/3 and
// 1/2 interpolation and their rounding to nearest all commute with it. The encoders are not:
// squish's power iteration starts at grey (1, 1, 1) and stb_dxt's at the bounding-box diagonal,
// so a block whose colours vary orthogonally to grey (red up while blue goes down, common in
// PCA maps) gets no axis and decoded up to 255 levels off. So each block is encoded in the
// mirror image with the largest variance along grey, and the result mirrored back. Over all 8
// sign patterns s that variance sᵀCs averages to trace(C) ≥ λmax, so the chosen start vector
// holds at least a third of the dominant direction's variance. Returns bit c set where channel
// c is complemented; red never is (complementing all three gives the same line).
unsigned chooseMirror(const uint8_t* block) {
  int64_t sum[3] = {}, cross[3][3] = {};
  for (int t = 0; t < 16; ++t)
    for (int i = 0; i < 3; ++i) {
      sum[i] += block[t * 4 + i];
      for (int j = 0; j < 3; ++j) cross[i][j] += block[t * 4 + i] * block[t * 4 + j];
    }
  unsigned best = 0;
  int64_t best_score = 0;
  for (unsigned mask : {0u, 2u, 4u, 6u}) {
    int64_t score = 0;  // 256 × the variance along the mirrored grey axis, exact
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        const int64_t sign = (((mask >> i) ^ (mask >> j)) & 1) ? -1 : 1;
        score += sign * (16 * cross[i][j] - sum[i] * sum[j]);
      }
    if (mask == 0 || score > best_score) best = mask, best_score = score;
  }
  return best;
}

// Complements the channels in `mask` of an encoded block: the endpoints per 5:6:5 field, then
// the endpoint order restored (it selects the 4- or 3-colour mode) with indices remapped.
void mirrorEncoded(uint8_t* out, unsigned mask) {
  const uint16_t c0 = uint16_t(out[0] | (out[1] << 8)), c1 = uint16_t(out[2] | (out[3] << 8));
  const uint16_t flip = uint16_t((mask & 1 ? 0xF800 : 0) | (mask & 2 ? 0x07E0 : 0) | (mask & 4 ? 0x001F : 0));
  uint16_t e0 = c0 ^ flip, e1 = c1 ^ flip;  // XOR with all ones in a field is 31 − q / 63 − q
  uint32_t indices = uint32_t(out[4]) | (uint32_t(out[5]) << 8) | (uint32_t(out[6]) << 16) | (uint32_t(out[7]) << 24);
  const bool four_colour = c0 > c1;
  if (four_colour != (e0 > e1)) {
    std::swap(e0, e1);
    // 4-colour: 0 ↔ 1 and 2 ↔ 3; 3-colour: 0 ↔ 1 (2 is the symmetric midpoint, 3 unused).
    indices ^= four_colour ? 0x55555555u : ~(indices >> 1) & 0x55555555u;
  }
  const uint8_t bytes[8] = {
      uint8_t(e0),           uint8_t(e0 >> 8),       uint8_t(e1),           uint8_t(e1 >> 8), uint8_t(indices),
      uint8_t(indices >> 8), uint8_t(indices >> 16), uint8_t(indices >> 24)};
  std::memcpy(out, bytes, 8);
}

void encodeBlock(uint8_t* block, uint8_t* out, Bc1Quality quality) {
  const unsigned mirror = chooseMirror(block);
  for (int t = 0; t < 16; ++t)
    for (int c = 0; c < 3; ++c)
      if (mirror >> c & 1) block[t * 4 + c] = uint8_t(255 - block[t * 4 + c]);
  // Squish with no metric weighs R, G and B equally: map channels are independent values, not
  // perceptual colour.
  switch (quality) {
    case Bc1Quality::ClusterFit: squish::Compress(block, out, squish::kDxt1 | squish::kColourClusterFit); break;
    case Bc1Quality::RangeFit: squish::Compress(block, out, squish::kDxt1 | squish::kColourRangeFit); break;
    case Bc1Quality::StbDxt:
      // stb_dxt never leaves index 3 in the 3-colour mode (it swaps endpoints into the 4-colour
      // mode), so its blocks are valid BC1_RGB.
      stb_compress_dxt_block(out, block, 0, STB_DXT_HIGHQUAL);
      break;
  }
  if (mirror) mirrorEncoded(out, mirror);
}

// Tile `index` of the atlas in texels, row-major over tileColumns().
struct TileRect {
  uint32_t x0 = 0, y0 = 0, width = 0, height = 0;
};

TileRect tileRect(const Atlas& atlas, uint32_t index) {
  const uint32_t columns = atlas.tileColumns();
  return {(index % columns) * atlas.tile_width, (index / columns) * atlas.tile_height, atlas.tile_width,
          atlas.tile_height};
}

Status checkInput(const Atlas& a) {
  const std::string where = "compressAtlasBc1: ";
  const std::pair<const char*, uint32_t> sizes[] = {
      {"width", a.width}, {"height", a.height}, {"tile_width", a.tile_width}, {"tile_height", a.tile_height}};
  for (const auto& [name, value] : sizes)
    if (value == 0 || value % 4 != 0)
      return invalidArgument(where + name + " " + std::to_string(value) + " is not a positive multiple of 4");
  if (a.tile_width > a.width || a.tile_height > a.height)
    return invalidArgument(where + "tile size exceeds the atlas size");
  if (a.format != TexelFormat::Rgba16f && a.format != TexelFormat::Rgba8 && a.format != TexelFormat::Bc1Rgb)
    return invalidArgument(where + "unsupported input format " + std::to_string(uint32_t(a.format)));
  const uint64_t capacity = uint64_t(a.tileColumns()) * (a.height / a.tile_height);
  if (a.tile_count < 1 || a.tile_count > capacity)
    return invalidArgument(where + "tile_count " + std::to_string(a.tile_count) + ", expected 1 … " +
                           std::to_string(capacity));
  if (a.texels.size() != texelBytes(a.format, a.width, a.height))
    return invalidArgument(where + std::to_string(a.texels.size()) + " texel bytes, expected " +
                           std::to_string(texelBytes(a.format, a.width, a.height)));
  if (!a.tile_scale_bias.empty() && a.tile_scale_bias.size() != a.tile_count)
    return invalidArgument(where + "tile_scale_bias must be empty or have tile_count entries");
  return Status::ok();
}

float halfAt(const uint8_t* p) { return halfToFloat(uint16_t(p[0] | (p[1] << 8))); }

// A BC1 region (block-aligned) decoded through the reference decoder: RGBA8, width × height.
std::vector<uint8_t> decodeBc1Region(const std::vector<uint8_t>& blocks, uint32_t atlas_width, const TileRect& r) {
  const uint32_t columns = atlas_width / 4, bw = r.width / 4, bh = r.height / 4;
  std::vector<uint8_t> region(size_t(bw) * bh * kBlockBytes);
  for (uint32_t by = 0; by < bh; ++by)
    std::memcpy(&region[size_t(by) * bw * kBlockBytes],
                &blocks[(size_t(r.y0 / 4 + by) * columns + r.x0 / 4) * kBlockBytes], bw * kBlockBytes);
  return decodeBc1ToRgba8(region, r.width, r.height);
}

// The tile's decoded values (stored × scale + bias), width × height × 3 floats.
std::vector<float> decodeTile(const Atlas& atlas, const TileRect& r, const ScaleBias& sb) {
  std::vector<float> values(size_t(r.width) * r.height * 3);
  std::vector<uint8_t> bc1;
  if (atlas.format == TexelFormat::Bc1Rgb) bc1 = decodeBc1Region(atlas.texels, atlas.width, r);
  for (uint32_t y = 0; y < r.height; ++y)
    for (uint32_t x = 0; x < r.width; ++x)
      for (int c = 0; c < 3; ++c) {
        const size_t atlas_texel = size_t(r.y0 + y) * atlas.width + (r.x0 + x), tile_texel = size_t(y) * r.width + x;
        float stored = 0;
        if (atlas.format == TexelFormat::Rgba16f) stored = halfAt(&atlas.texels[atlas_texel * 8 + size_t(c) * 2]);
        if (atlas.format == TexelFormat::Rgba8) stored = float(atlas.texels[atlas_texel * 4 + size_t(c)]) / 255.0f;
        if (atlas.format == TexelFormat::Bc1Rgb) stored = float(bc1[tile_texel * 4 + size_t(c)]) / 255.0f;
        values[tile_texel * 3 + size_t(c)] = stored * sb.scale[c] + sb.bias[c];
      }
  return values;
}

// bias = min, scale = max − min per channel: the tile's whole range maps onto [0, 1]. A
// constant channel gets scale 0, so it decodes to exactly bias whatever BC1 stores.
ScaleBias rangeScaleBias(const std::vector<float>& values) {
  ScaleBias sb;
  for (size_t c = 0; c < 3; ++c) {
    float lo = values[c], hi = values[c];
    for (size_t i = c; i < values.size(); i += 3) lo = std::min(lo, values[i]), hi = std::max(hi, values[i]);
    sb.scale[c] = float(double(hi) - double(lo));
    sb.bias[c] = lo;
  }
  return sb;
}

std::vector<uint8_t> quantiseTile(const std::vector<float>& values, const ScaleBias& sb) {
  std::vector<uint8_t> rgba(values.size() / 3 * 4, 255);
  for (size_t i = 0; i < values.size(); ++i) {
    const size_t c = i % 3;
    const double unit = sb.scale[c] > 0 ? (double(values[i]) - sb.bias[c]) / sb.scale[c] : 0.0;
    rgba[i / 3 * 4 + c] = uint8_t(std::lround(std::clamp(unit, 0.0, 1.0) * 255.0));
  }
  return rgba;
}

// Σ (scale · q / 255 + bias − v)² of one channel, in the float arithmetic a decoder uses.
double channelError(const std::vector<uint8_t>& rgba, const std::vector<float>& values, size_t c, float scale,
                    float bias) {
  double sum = 0;
  for (size_t i = 0; i < values.size() / 3; ++i) {
    const double e = double(float(rgba[i * 4 + c]) / 255.0f * scale + bias) - values[i * 3 + c];
    sum += e * e;
  }
  return sum;
}

// Least-squares scale/bias of channel c for the BC1-decoded values `rgba`: closed-form line
// fit of v against q / 255. BC1 rarely hits 0 and 255 exactly, so the min/max pair is not the
// best decode of what was actually stored. Keeps `sb` when degenerate, not strictly better, or
// when it would make a non-negative channel decode below 0.
void refitChannel(const std::vector<uint8_t>& rgba, const std::vector<float>& values, size_t c, ScaleBias& sb) {
  const double n = double(values.size() / 3);
  double sx = 0, sv = 0, sxx = 0, sxv = 0;
  for (size_t i = 0; i < values.size() / 3; ++i) {
    const double x = float(rgba[i * 4 + c]) / 255.0f, v = values[i * 3 + c];
    sx += x, sv += v, sxx += x * x, sxv += x * v;
  }
  const double var = sxx - sx * sx / n;
  if (!(var > 1e-9 * n)) return;  // all stored values (nearly) equal: the slope is undetermined
  const double slope = (sxv - sx * sv / n) / var;
  const float scale = float(slope), bias = float((sv - slope * sx) / n);
  if (!std::isfinite(scale) || !std::isfinite(bias)) return;
  // Non-negative maps (NMF factors, radiance) must decode non-negative, as the min/max pair does.
  double lowest_value = INFINITY, lowest_decoded = INFINITY;
  for (size_t i = 0; i < values.size() / 3; ++i) {
    lowest_value = std::min(lowest_value, double(values[i * 3 + c]));
    lowest_decoded = std::min(lowest_decoded, double(float(rgba[i * 4 + c]) / 255.0f * scale + bias));
  }
  if (lowest_value >= 0 && lowest_decoded < 0) return;
  if (channelError(rgba, values, c, scale, bias) < channelError(rgba, values, c, sb.scale[c], sb.bias[c]))
    sb.scale[c] = scale, sb.bias[c] = bias;
}

struct TileOutcome {
  Status status;
  ScaleBias sb;
  double squared_error = 0, max_error = 0, peak = 0;
};

// Encodes one tile into `blocks` (its own block-aligned region) and measures its error.
TileOutcome compressTile(const Atlas& atlas, const ScaleBias& term, Bc1Quality quality, uint32_t index,
                         unsigned threads, std::vector<uint8_t>& blocks) {
  TileOutcome out;
  const TileRect r = tileRect(atlas, index);
  const std::vector<float> values =
      decodeTile(atlas, r, atlas.tile_scale_bias.empty() ? term : atlas.tile_scale_bias[index]);
  for (float v : values)
    if (!std::isfinite(v)) {
      out.status = invalidArgument("compressAtlasBc1: tile " + std::to_string(index) + " has a non-finite value");
      return out;
    }
  out.sb = rangeScaleBias(values);
  for (int c = 0; c < 3; ++c)
    if (!std::isfinite(out.sb.scale[c])) {
      out.status = invalidArgument("compressAtlasBc1: tile " + std::to_string(index) + " range overflows float");
      return out;
    }
  const std::vector<uint8_t> tile_blocks =
      encodeBc1(quantiseTile(values, out.sb).data(), r.width, r.height, quality, threads);
  const uint32_t columns = atlas.width / 4, bw = r.width / 4;
  for (uint32_t by = 0; by < r.height / 4; ++by)
    std::memcpy(&blocks[(size_t(r.y0 / 4 + by) * columns + r.x0 / 4) * kBlockBytes],
                &tile_blocks[size_t(by) * bw * kBlockBytes], bw * kBlockBytes);
  const std::vector<uint8_t> decoded = decodeBc1ToRgba8(tile_blocks, r.width, r.height);
  for (size_t c = 0; c < 3; ++c) refitChannel(decoded, values, c, out.sb);
  for (size_t i = 0; i < values.size(); ++i) {
    const size_t c = i % 3;
    const double e =
        std::abs(double(float(decoded[i / 3 * 4 + c]) / 255.0f * out.sb.scale[c] + out.sb.bias[c]) - values[i]);
    out.squared_error += e * e;
    out.max_error = std::max(out.max_error, e);
    out.peak = std::max(out.peak, std::abs(double(values[i])));
  }
  return out;
}

}  // namespace

std::vector<uint8_t> encodeBc1(const uint8_t* rgba, uint32_t width, uint32_t height, Bc1Quality quality,
                               unsigned threads) {
  const uint32_t columns = (width + 3) / 4, rows = (height + 3) / 4;
  std::vector<uint8_t> blocks(size_t(columns) * rows * kBlockBytes);
  parallelFor(rows, threads, [&](size_t by) {
    alignas(4) uint8_t block[64];  // stb_dxt reads the texels as 32-bit words
    for (uint32_t bx = 0; bx < columns; ++bx) {
      gatherBlock(rgba, width, height, bx, uint32_t(by), block);
      encodeBlock(block, &blocks[(by * columns + bx) * kBlockBytes], quality);
    }
  });
  return blocks;
}

Result<Atlas> compressAtlasBc1(const Atlas& atlas, const ScaleBias& term, Bc1Quality quality, unsigned threads,
                               Bc1AtlasStats* stats) {
  LFM_RETURN_IF_ERROR(checkInput(atlas));
  Atlas out = atlas;
  out.format = TexelFormat::Bc1Rgb;
  // All-zero blocks decode to black (c0 = c1 = 0, index 0): the don't-care texels outside tiles.
  out.texels.assign(texelBytes(TexelFormat::Bc1Rgb, atlas.width, atlas.height), 0);
  out.tile_scale_bias.assign(atlas.tile_count, ScaleBias{});

  // Tiles in parallel; with fewer tiles than threads, blocks rows of each tile in parallel instead.
  const unsigned all = resolveThreadCount(threads);
  const bool few_tiles = atlas.tile_count < all;
  std::vector<TileOutcome> tiles(atlas.tile_count);
  parallelFor(atlas.tile_count, few_tiles ? 1 : all, [&](size_t i) {
    tiles[i] = compressTile(atlas, term, quality, uint32_t(i), few_tiles ? all : 1, out.texels);
  });

  Bc1AtlasStats total;
  double squared_error = 0;  // summed in tile order: the same bits for every thread count
  for (size_t i = 0; i < tiles.size(); ++i) {
    LFM_RETURN_IF_ERROR(tiles[i].status);
    out.tile_scale_bias[i] = tiles[i].sb;
    squared_error += tiles[i].squared_error;
    total.max_error = std::max(total.max_error, tiles[i].max_error);
    total.peak = std::max(total.peak, tiles[i].peak);
  }
  const double samples = double(atlas.tile_count) * atlas.tile_width * atlas.tile_height * 3;
  total.rms = std::sqrt(squared_error / samples);
  total.psnr_db = total.rms == 0    ? kPsnrCapDb
                  : total.peak == 0 ? 0.0
                                    : std::min(kPsnrCapDb, 20 * std::log10(total.peak / total.rms));
  if (stats) *stats = total;
  return out;
}

}  // namespace lfm
