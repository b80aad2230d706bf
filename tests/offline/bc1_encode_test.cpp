// BC1 encoding (offline/bc1_encode.h). Every error is measured through the project's one
// reference decoder (decodeBc1ToRgba8), the decoder the converter, the CPU reference decoder and
// the renderer's fallback use.

#include "offline/compress/bc1_encode.h"

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <functional>
#include <random>
#include <thread>

#include "lfmformat/bc1_decode.h"
#include "lfmformat/validate.h"

namespace {

using lfm::Atlas;
using lfm::Bc1AtlasStats;
using lfm::Bc1Quality;
using lfm::ScaleBias;
using lfm::TexelFormat;

constexpr Bc1Quality kModes[] = {Bc1Quality::ClusterFit, Bc1Quality::RangeFit, Bc1Quality::StbDxt};

const char* modeName(Bc1Quality q) {
  return q == Bc1Quality::ClusterFit ? "ClusterFit" : q == Bc1Quality::RangeFit ? "RangeFit" : "StbDxt";
}

int widen5(int q) { return (q << 3) | (q >> 2); }
int widen6(int q) { return (q << 2) | (q >> 4); }

// width × height RGBA8 from fn(x, y, channel) → 0 … 255; alpha 255.
std::vector<uint8_t> image(uint32_t width, uint32_t height, const std::function<int(uint32_t, uint32_t, int)>& fn) {
  std::vector<uint8_t> rgba(size_t(width) * height * 4, 255);
  for (uint32_t y = 0; y < height; ++y)
    for (uint32_t x = 0; x < width; ++x)
      for (int c = 0; c < 3; ++c) rgba[(size_t(y) * width + x) * 4 + size_t(c)] = uint8_t(fn(x, y, c));
  return rgba;
}

std::vector<uint8_t> roundTrip(const std::vector<uint8_t>& rgba, uint32_t width, uint32_t height, Bc1Quality q) {
  return lfm::decodeBc1ToRgba8(lfm::encodeBc1(rgba.data(), width, height, q, 0), width, height);
}

struct ImageError {
  double rms = 0;
  int max = 0;
  int max_per_channel[3] = {0, 0, 0};
  int max_texel_squared = 0;  // largest R² + G² + B² error of one texel
};

ImageError compare(const std::vector<uint8_t>& a, const std::vector<uint8_t>& b) {
  ImageError e;
  double sum = 0;
  for (size_t i = 0; i < a.size(); i += 4) {
    int texel = 0;
    for (size_t c = 0; c < 3; ++c) {
      const int d = std::abs(int(a[i + c]) - int(b[i + c]));
      texel += d * d;
      e.max = std::max(e.max, d);
      e.max_per_channel[c] = std::max(e.max_per_channel[c], d);
    }
    sum += texel;
    e.max_texel_squared = std::max(e.max_texel_squared, texel);
  }
  e.rms = std::sqrt(sum / double(a.size() / 4 * 3));
  return e;
}

// Smooth content: low-frequency sines with a different direction per channel, 0 … 255.
int smooth(uint32_t x, uint32_t y, int c) {
  const double phase = 0.9 * c;
  const double v = 0.5 + 0.25 * std::sin(0.021 * x * (c + 1) + phase) + 0.25 * std::cos(0.017 * y * (3 - c) - phase);
  return int(std::lround(255 * std::clamp(v, 0.0, 1.0)));
}

// ---------------------------------------------------------------------------------------------
// encodeBc1

// Every one of the 65536 5:6:5 colours, one solid block each: the encoders must find the exact
// endpoint, whatever the 1/3 interpolation would give.
TEST(Bc1Encode, SolidRepresentableColoursRoundTripExactly) {
  const uint32_t side = 256 * 4;  // 256 × 256 blocks
  const std::vector<uint8_t> rgba = image(side, side, [](uint32_t x, uint32_t y, int c) {
    const uint32_t colour = (y / 4) * 256 + x / 4;  // r5 g6 b5
    return c == 0 ? widen5(int(colour >> 11)) : c == 1 ? widen6(int(colour >> 5) & 63) : widen5(int(colour & 31));
  });
  for (Bc1Quality q : kModes) {
    const ImageError e = compare(rgba, roundTrip(rgba, side, side, q));
    EXPECT_EQ(e.max, 0) << modeName(q);
  }
}

// Any solid 8-bit colour. Bound: the 5-bit grid widened by bit replication (0, 8, 16, 24, 33, …)
// has gaps of 8 or 9, so the nearest endpoint is ≤ 4 away; the 6-bit grid's gaps are 4 or 5,
// so ≤ 2. The 1/3 and 2/3 points between neighbouring endpoints (rounded to nearest by the
// decoder) split each gap in three, and a good encoder finds one within about 1–2 levels.
TEST(Bc1Encode, ArbitrarySolidColoursWithinQuantisationBound) {
  const uint32_t side = 256 * 4;  // block (i, j): red i, green j, blue (i + 3j) mod 256
  const std::vector<uint8_t> rgba = image(side, side, [](uint32_t x, uint32_t y, int c) {
    const int i = int(x / 4), j = int(y / 4);
    return c == 0 ? i : c == 1 ? j : (i + 3 * j) % 256;
  });
  for (Bc1Quality q : kModes) {
    const ImageError e = compare(rgba, roundTrip(rgba, side, side, q));
    EXPECT_LE(e.max_per_channel[0], 4) << modeName(q);
    EXPECT_LE(e.max_per_channel[1], 2) << modeName(q);
    EXPECT_LE(e.max_per_channel[2], 4) << modeName(q);
    std::printf("[solid 8-bit] %-10s max error R %d G %d B %d, rms %.3f\n", modeName(q), e.max_per_channel[0],
                e.max_per_channel[1], e.max_per_channel[2], e.rms);
  }
}

// The caller's alpha is ignored: with alpha < 128 squish's kDxt1 would pick the 3-colour mode's
// index 3 ("transparent"), which BC1_RGB decodes as black.
TEST(Bc1Encode, TransparentInputAlphaStillDecodesToTheColour) {
  std::vector<uint8_t> rgba = image(8, 8, [](uint32_t x, uint32_t, int c) { return c == 0 ? 200 : int(x * 30); });
  for (size_t i = 3; i < rgba.size(); i += 4) rgba[i] = uint8_t(i % 3 == 0 ? 0 : 100);
  for (Bc1Quality q : kModes) {
    const std::vector<uint8_t> decoded = roundTrip(rgba, 8, 8, q);
    for (size_t i = 0; i < decoded.size(); i += 4) EXPECT_GE(decoded[i], 190) << modeName(q) << " texel " << i / 4;
  }
}

// Sizes that are not multiples of 4: the edge blocks repeat the last row and column.
TEST(Bc1Encode, PartialEdgeBlocks) {
  const std::vector<uint8_t> rgba =
      image(6, 5, [](uint32_t, uint32_t, int c) { return c == 1 ? widen6(19) : widen5(7 + c); });
  for (Bc1Quality q : kModes) {
    const std::vector<uint8_t> blocks = lfm::encodeBc1(rgba.data(), 6, 5, q, 1);
    ASSERT_EQ(blocks.size(), 2u * 2 * 8);
    EXPECT_EQ(compare(rgba, lfm::decodeBc1ToRgba8(blocks, 6, 5)).max, 0) << modeName(q);
  }
}

// Smooth content whose channels vary in different directions: a block's colours spread over a
// small surface, not a line. Each channel moves ≤ ~22 levels over a block here, so a texel is
// within half of that of the palette line plus 4 levels of endpoint grid: ≤ 15. RMS measured
// 2.0 (cluster fit) … 2.25 (range fit); bound 2.5.
TEST(Bc1Encode, SmoothGradientErrorBounds) {
  const std::vector<uint8_t> rgba = image(256, 256, smooth);
  double rms[3] = {};
  for (Bc1Quality q : kModes) {
    const ImageError e = compare(rgba, roundTrip(rgba, 256, 256, q));
    rms[int(q)] = e.rms;
    std::printf("[smooth] %-10s max %d rms %.3f\n", modeName(q), e.max, e.rms);
    EXPECT_LE(e.max, 15) << modeName(q);
    EXPECT_LE(e.rms, 2.5) << modeName(q);
  }
  EXPECT_LE(rms[int(Bc1Quality::ClusterFit)], rms[int(Bc1Quality::RangeFit)]);
}

// Colours varying orthogonally to grey (red up while green or blue goes down): squish's power
// iteration starts at (1, 1, 1) and finds no axis there, which without the encoder's mirroring
// decoded up to 255 levels off (cluster fit 178). With it: like any gradient, ≤ 4 + extent / 2.
TEST(Bc1Encode, ColoursVaryingOrthogonallyToGrey) {
  const auto pattern = [](int which) {
    return image(64, 64, [which](uint32_t x, uint32_t y, int c) {
      const int r = int(x * 4 + y) % 256;  // ≤ 15 levels per block along x, 3 along y
      const int others[2][3] = {{r, 0, 255 - r}, {r, 255 - r, 128}};
      return others[which][c];
    });
  };
  for (int which : {0, 1}) {
    const std::vector<uint8_t> rgba = pattern(which);
    for (Bc1Quality q : kModes) {
      const ImageError e = compare(rgba, roundTrip(rgba, 64, 64, q));
      std::printf("[orthogonal to grey %d] %-10s max %d rms %.3f\n", which, modeName(q), e.max, e.rms);
      EXPECT_LE(e.max, 12) << modeName(q) << " pattern " << which;
      EXPECT_LE(e.rms, 3.5) << modeName(q) << " pattern " << which;
    }
  }
}

// Three evenly spaced colours with green up and blue down: squish picks the 3-colour mode (its
// midpoint entry is exact) on the mirrored block (green complemented), and mirroring back
// reverses the endpoints' order, so the encoder must swap them and remap indices 0 ↔ 1 to keep
// the 3-colour mode. Error ≤ 1: the midpoint's rounding, mirrored. stb_dxt uses only the
// 4-colour mode, whose 1/3 points miss the midpoint by 1/6 of the extent (≈ 43).
TEST(Bc1Encode, ThreeColourModeSurvivesMirroring) {
  const int colours[3][3] = {{99, 0, 255}, {99, 128, 128}, {99, 255, 0}};
  const std::vector<uint8_t> rgba =
      image(4, 4, [&](uint32_t x, uint32_t y, int c) { return colours[(x + 2 * y) % 3][c]; });
  for (Bc1Quality q : kModes) {
    const std::vector<uint8_t> block = lfm::encodeBc1(rgba.data(), 4, 4, q, 1);
    const int c0 = block[0] | (block[1] << 8), c1 = block[2] | (block[3] << 8);
    const ImageError e = compare(rgba, lfm::decodeBc1ToRgba8(block, 4, 4));
    if (q == Bc1Quality::StbDxt) {
      EXPECT_LE(e.max, 47);
      continue;
    }
    EXPECT_LE(c0, c1) << modeName(q) << ": 3-colour mode";
    EXPECT_LE(e.max, 1) << modeName(q);
  }
}

// Uniform noise: 16 unrelated colours per block against four palette entries on one line. The
// block's mean colour alone has an RMS of 255/√12 ≈ 73.6 per channel; BC1's line through the
// colours must do clearly better (bound 66, measured 52 cluster fit, 61 range fit), and cluster
// fit must beat range fit on aggregate (range fit takes its endpoints from the extent along
// the principal axis without minimising the error).
TEST(Bc1Encode, NoiseErrorAndClusterFitBeatsRangeFit) {
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> byte(0, 255);
  std::vector<uint8_t> rgba = image(256, 256, [&](uint32_t, uint32_t, int) { return byte(rng); });
  double rms[3] = {};
  for (Bc1Quality q : kModes) {
    const ImageError e = compare(rgba, roundTrip(rgba, 256, 256, q));
    rms[int(q)] = e.rms;
    std::printf("[noise] %-10s max %d rms %.3f\n", modeName(q), e.max, e.rms);
    EXPECT_LT(e.rms, 66.0) << modeName(q);
  }
  EXPECT_LE(rms[int(Bc1Quality::ClusterFit)], rms[int(Bc1Quality::RangeFit)]);

  // Structured random blocks too: a random colour line plus noise of random amplitude per block.
  std::normal_distribution<double> normal(0, 1);
  std::vector<uint8_t> lines(size_t(256) * 256 * 4, 255);
  for (uint32_t b = 0; b < 64 * 64; ++b) {
    double base[3], dir[3];
    for (int c = 0; c < 3; ++c) base[c] = byte(rng), dir[c] = normal(rng) * 40;
    const double noise = byte(rng) / 16.0;
    for (uint32_t t = 0; t < 16; ++t) {
      const double s = normal(rng);
      const size_t x = (b % 64) * 4 + t % 4, y = (b / 64) * 4 + t / 4;
      for (int c = 0; c < 3; ++c)
        lines[(y * 256 + x) * 4 + size_t(c)] =
            uint8_t(std::clamp(std::lround(base[c] + s * dir[c] + normal(rng) * noise), 0L, 255L));
    }
  }
  const ImageError cluster = compare(lines, roundTrip(lines, 256, 256, Bc1Quality::ClusterFit));
  const ImageError range = compare(lines, roundTrip(lines, 256, 256, Bc1Quality::RangeFit));
  std::printf("[line+noise] ClusterFit rms %.3f RangeFit rms %.3f\n", cluster.rms, range.rms);
  EXPECT_LT(cluster.rms, range.rms);
}

// Two colours per block. With endpoints on the two colours the error is each colour's endpoint
// rounding: 0 for 5:6:5 colours, else ≤ 4 / 2 / 4 levels (R / G / B); range fit and stb_dxt
// get exactly that. Squish's cluster fit models the 1/3 points without the decoder's rounding,
// so it may pick an exact-looking 1/3 point that decodes 1 level off, and it minimises the
// summed RGB error, trading one channel against another: bound it per texel by the nearest-
// endpoint R² + G² + B² (16 + 4 + 16 = 36), and per channel by 1 (5:6:5) or 5.
TEST(Bc1Encode, TwoColourBlocks) {
  std::mt19937 rng(3);
  std::uniform_int_distribution<int> byte(0, 255), r5(0, 31), g6(0, 63);
  for (bool representable : {true, false}) {
    std::vector<std::array<int, 6>> pairs(64 * 64);
    for (auto& p : pairs)
      p = representable ? std::array<int, 6>{widen5(r5(rng)), widen6(g6(rng)), widen5(r5(rng)),
                                             widen5(r5(rng)), widen6(g6(rng)), widen5(r5(rng))}
                        : std::array<int, 6>{byte(rng), byte(rng), byte(rng), byte(rng), byte(rng), byte(rng)};
    const std::vector<uint8_t> rgba = image(256, 256, [&](uint32_t x, uint32_t y, int c) {
      const auto& p = pairs[(y / 4) * 64 + x / 4];
      return p[size_t(((x + 3 * y) % 3 == 0 ? 0 : 3) + c)];  // an irregular 2-colour pattern
    });
    for (Bc1Quality q : kModes) {
      const ImageError e = compare(rgba, roundTrip(rgba, 256, 256, q));
      std::printf("[two colours%s] %-10s max R %d G %d B %d, texel R²+G²+B² %d, rms %.3f\n",
                  representable ? ", 5:6:5" : "", modeName(q), e.max_per_channel[0], e.max_per_channel[1],
                  e.max_per_channel[2], e.max_texel_squared, e.rms);
      if (q == Bc1Quality::ClusterFit) {
        for (int c = 0; c < 3; ++c) EXPECT_LE(e.max_per_channel[c], representable ? 1 : 5) << c;
        if (!representable) {
          EXPECT_LE(e.max_texel_squared, 36);
        }
      } else {
        const int bound[3] = {representable ? 0 : 4, representable ? 0 : 2, representable ? 0 : 4};
        for (int c = 0; c < 3; ++c) EXPECT_LE(e.max_per_channel[c], bound[c]) << modeName(q) << c;
      }
    }
  }
}

TEST(Bc1Encode, DeterministicAcrossThreadCounts) {
  std::mt19937 rng(11);
  std::uniform_int_distribution<int> jitter(-20, 20);
  const std::vector<uint8_t> rgba =
      image(128, 96, [&](uint32_t x, uint32_t y, int c) { return std::clamp(smooth(x, y, c) + jitter(rng), 0, 255); });
  for (Bc1Quality q : kModes) {
    const std::vector<uint8_t> one = lfm::encodeBc1(rgba.data(), 128, 96, q, 1);
    for (unsigned threads : {2u, 5u, 0u}) EXPECT_EQ(one, lfm::encodeBc1(rgba.data(), 128, 96, q, threads));
  }
}

// ---------------------------------------------------------------------------------------------
// compressAtlasBc1

uint16_t halfBits(float v) { return Eigen::numext::bit_cast<uint16_t>(Eigen::half(v)); }
float roundHalf(float v) { return float(Eigen::half(v)); }

// An RGBA16F atlas whose stored values are fn(tile, x, y, channel) (x, y inside the tile).
Atlas halfAtlas(uint32_t width, uint32_t height, uint32_t tile_width, uint32_t tile_height, uint32_t tile_count,
                const std::function<float(uint32_t, uint32_t, uint32_t, int)>& fn) {
  Atlas a;
  a.format = TexelFormat::Rgba16f;
  a.width = width, a.height = height, a.tile_width = tile_width, a.tile_height = tile_height;
  a.tile_count = tile_count;
  a.gutter = 1;
  a.texels.assign(size_t(width) * height * 8, 0);
  const uint32_t columns = width / tile_width;
  for (uint32_t t = 0; t < tile_count; ++t)
    for (uint32_t y = 0; y < tile_height; ++y)
      for (uint32_t x = 0; x < tile_width; ++x)
        for (int c = 0; c < 4; ++c) {
          const uint16_t h = c == 3 ? 0x3C00 : halfBits(fn(t, x, y, c));
          const size_t texel = size_t((t / columns) * tile_height + y) * width + (t % columns) * tile_width + x;
          a.texels[texel * 8 + size_t(c) * 2] = uint8_t(h & 0xFF);
          a.texels[texel * 8 + size_t(c) * 2 + 1] = uint8_t(h >> 8);
        }
  return a;
}

// value(tile, x, y, c) of any atlas, decoded the way a renderer does: stored × scale + bias.
struct Decoded {
  std::vector<float> rgb;  // width × height × 3, before scale/bias
  const Atlas* atlas;
  ScaleBias fallback;

  explicit Decoded(const Atlas& a, ScaleBias f = {}) : atlas(&a), fallback(f) {
    const size_t n = size_t(a.width) * a.height;
    rgb.resize(n * 3);
    const std::vector<uint8_t> bc1 =
        a.format == TexelFormat::Bc1Rgb ? lfm::decodeBc1ToRgba8(a.texels, a.width, a.height) : std::vector<uint8_t>{};
    for (size_t i = 0; i < n; ++i)
      for (size_t c = 0; c < 3; ++c) {
        if (a.format == TexelFormat::Bc1Rgb) rgb[i * 3 + c] = float(bc1[i * 4 + c]) / 255.0f;
        if (a.format == TexelFormat::Rgba8) rgb[i * 3 + c] = float(a.texels[i * 4 + c]) / 255.0f;
        if (a.format == TexelFormat::Rgba16f)
          rgb[i * 3 + c] = float(Eigen::numext::bit_cast<Eigen::half>(
              uint16_t(a.texels[i * 8 + c * 2] | (a.texels[i * 8 + c * 2 + 1] << 8))));
      }
  }
  float stored(uint32_t tile, uint32_t x, uint32_t y, int c) const {
    const uint32_t columns = atlas->width / atlas->tile_width;
    const size_t texel =
        size_t((tile / columns) * atlas->tile_height + y) * atlas->width + (tile % columns) * atlas->tile_width + x;
    return rgb[texel * 3 + size_t(c)];
  }
  const ScaleBias& sb(uint32_t tile) const {
    return atlas->tile_scale_bias.empty() ? fallback : atlas->tile_scale_bias[tile];
  }
  float value(uint32_t tile, uint32_t x, uint32_t y, int c) const {
    return stored(tile, x, y, c) * sb(tile).scale[c] + sb(tile).bias[c];
  }
};

// What BC1 costs a texel whose block is flat or follows the palette exactly, as a fraction of
// the tile's range: half the widest gap of the widened 5-bit endpoint grid (9 levels → ≤ 4)
// plus the 8-bit quantisation of the input (½ level).
constexpr double kGridAllowance = 4.5 / 255;

// Per tile and channel: the largest |decoded − input|, the input's range, the squared error,
// and `excess`: the largest (|error| − kGridAllowance · range) / (the input's extent over the
// texel's 4×4 block), i.e. how much of a block's own spread the encoder failed to follow.
struct TileChannelError {
  double max_error = 0, range = 0, squared = 0, excess = 0;
};

std::vector<std::array<TileChannelError, 3>> tileErrors(const Decoded& in, const Decoded& out) {
  const Atlas& a = *in.atlas;
  std::vector<std::array<TileChannelError, 3>> errors(a.tile_count);
  for (uint32_t t = 0; t < a.tile_count; ++t)
    for (int c = 0; c < 3; ++c) {
      TileChannelError& e = errors[t][size_t(c)];
      double lo = INFINITY, hi = -INFINITY;
      for (uint32_t y = 0; y < a.tile_height; ++y)
        for (uint32_t x = 0; x < a.tile_width; ++x)
          lo = std::min(lo, double(in.value(t, x, y, c))), hi = std::max(hi, double(in.value(t, x, y, c)));
      e.range = hi - lo;
      for (uint32_t by = 0; by < a.tile_height; by += 4)
        for (uint32_t bx = 0; bx < a.tile_width; bx += 4) {
          double block_lo = INFINITY, block_hi = -INFINITY, block_error = 0;
          for (uint32_t y = by; y < by + 4; ++y)
            for (uint32_t x = bx; x < bx + 4; ++x) {
              const double v = in.value(t, x, y, c), d = std::abs(out.value(t, x, y, c) - v);
              block_lo = std::min(block_lo, v), block_hi = std::max(block_hi, v);
              block_error = std::max(block_error, d);
              e.squared += d * d;
            }
          e.max_error = std::max(e.max_error, block_error);
          const double beyond = block_error - kGridAllowance * e.range;
          if (beyond > 0)
            e.excess = std::max(e.excess, block_hi > block_lo ? beyond / (block_hi - block_lo) : INFINITY);
        }
    }
  return errors;
}

Atlas compressOk(const Atlas& in, Bc1Quality q, Bc1AtlasStats* stats = nullptr, unsigned threads = 0,
                 const ScaleBias& term = {}) {
  lfm::Result<Atlas> out = lfm::compressAtlasBc1(in, term, q, threads, stats);
  EXPECT_TRUE(out.isOk()) << out.status().toString();
  return out.isOk() ? std::move(out).value() : Atlas{};
}

// The file format's own rules accept what the encoder writes (per-tile scale 0 included).
void expectValid(const Atlas& atlas) {
  lfm::LfmFile f;
  f.geometry.positions = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  f.geometry.indices = {0, 1, 2};
  f.atlases = {atlas};
  const lfm::Status s = lfm::validateModel(f);
  EXPECT_TRUE(s.isOk()) << s.toString();
}

// PCA-like values of tile t spanning about [lo, hi]: one smooth 2D pattern with a signed weight
// per channel (the pattern carries a colour, so channels move together or against each other)
// plus a weak independent part per channel.
float pcaLike(uint32_t t, uint32_t x, uint32_t y, int c, float lo, float hi) {
  const float u = float(x) / 19.0f, v = float(y) / 19.0f;
  const float weights[3] = {1.0f, -0.8f, 0.6f};
  const float pattern = std::sin(2.1f * u + float(t)) * std::cos(1.3f * v - 0.5f * float(t));
  const float own = std::sin(1.7f * v * float(c + 1) + float(c) + u);
  return lo + (hi - lo) * (0.5f + 0.45f * weights[c] * pattern + 0.03f * own);
}

// A linear ramp along x, rising or falling per channel.
float ramp(uint32_t, uint32_t x, uint32_t, int c, float lo, float hi) {
  const float s = float(x) / 19.0f;
  return lo + (hi - lo) * (c == 1 ? 1 - s : s);
}

// Three unrelated smooth fields: a block's colours spread over a surface, not a line.
float independent(uint32_t t, uint32_t x, uint32_t y, int c, float lo, float hi) {
  const float u = float(x) / 19.0f, v = float(y) / 19.0f;
  const float s =
      0.5f + 0.3f * std::sin(2.1f * u + 1.3f * float(c) + float(t)) + 0.2f * std::cos(1.7f * v * float(c + 1));
  return lo + (hi - lo) * s;
}

// Tiles of very different ranges side by side (signed PCA values in [−0.37, 0.12], values of
// ~1e-4 and of ~1e3, solid), 20×20 with gutters. Each tile's error scales with its own range:
//  - a linear ramp puts a block's texels on the palette's evenly spaced entries, so only the
//    endpoint grid and input quantisation remain: ≤ kGridAllowance · range (≈ range / 57);
//  - PCA-like colours lie near a line through each block; the palette splits the block's
//    extent in thirds, so a texel is ≤ 1/6 of the extent from an entry, plus the grid
//    allowance. Curvature, the weak off-line part and endpoints that are not error-optimal
//    per channel add to that: measured excess 0.25 (cluster fit), 0.33 (stb), 0.35 (range
//    fit); bound 0.4. So per texel ≈ range/57 + 0.4 × the block's extent, not range/60.
//  - solid channels get scale 0 and decode exactly to the (half-rounded) input.
TEST(Bc1Atlas, SignedAndHighDynamicRangeTilesRoundTrip) {
  const float ranges[4][2] = {{-0.37f, 0.12f}, {1e-4f, 2.5e-4f}, {800.0f, 1200.0f}, {-3e-4f, -1e-4f}};
  const float solid[3] = {-0.123456f, 7.5e-5f, 1234.5f};
  const Atlas in = halfAtlas(80, 40, 20, 20, 8, [&](uint32_t t, uint32_t x, uint32_t y, int c) {
    if (t == 4) return solid[c];
    if (t == 5 && c == 1) return 0.25f;                                       // one constant channel in a varying tile
    if (t >= 6) return ramp(t, x, y, c, ranges[t - 4][0], ranges[t - 4][1]);  // ~1e3 and ~1e-4
    return pcaLike(t, x, y, c, ranges[t % 4][0], ranges[t % 4][1]);
  });
  for (Bc1Quality q : kModes) {
    Bc1AtlasStats stats;
    const Atlas out = compressOk(in, q, &stats);
    ASSERT_EQ(out.tile_scale_bias.size(), 8u);
    EXPECT_EQ(out.format, TexelFormat::Bc1Rgb);
    EXPECT_EQ(out.texels.size(), size_t(80 / 4) * (40 / 4) * 8);
    expectValid(out);
    const Decoded din(in), dout(out);
    const auto errors = tileErrors(din, dout);
    double worst_ramp = 0, worst_excess = 0;
    for (uint32_t t = 0; t < 8; ++t)
      for (int c = 0; c < 3; ++c) {
        const TileChannelError& e = errors[t][size_t(c)];
        const std::string where =
            std::string(modeName(q)) + " tile " + std::to_string(t) + " channel " + std::to_string(c);
        if (e.range == 0) {
          EXPECT_EQ(e.max_error, 0) << where;
        } else if (t >= 6) {
          EXPECT_LE(e.max_error, kGridAllowance * e.range) << where;
          worst_ramp = std::max(worst_ramp, e.max_error / e.range);
        } else {
          EXPECT_LE(e.excess, 0.4) << where;
          worst_excess = std::max(worst_excess, e.excess);
        }
      }
    std::printf("[signed/HDR] %-10s ramps: max error = range / %.1f; PCA-like: excess %.3f of the block extent\n",
                modeName(q), 1 / worst_ramp, worst_excess);
    for (int c = 0; c < 3; ++c) EXPECT_EQ(dout.value(4, 7, 3, c), roundHalf(solid[c])) << modeName(q);
    // Tiles do not share a range: the 1e-4 tile's scale is 1e6 times smaller than the 1e3 tile's.
    EXPECT_LT(out.tile_scale_bias[1].scale[0], 1e-3f);
    EXPECT_GT(out.tile_scale_bias[2].scale[0], 100.0f);
    EXPECT_LT(out.tile_scale_bias[7].scale[0], 1e-3f);
    EXPECT_DOUBLE_EQ(stats.peak, roundHalf(1234.5f));
    std::printf("[signed/HDR] %-10s rms %.4g max %.4g psnr %.2f dB\n", modeName(q), stats.rms, stats.max_error,
                stats.psnr_db);
  }
}

// Unrelated smooth fields per channel: a block's colours spread over a surface that BC1's
// palette line cannot follow, so the error is a large fraction of the block's own extent (up to
// half of it for a texel midway off the line). Bound 0.75: a sanity limit, measured ≤ ~0.6.
TEST(Bc1Atlas, IndependentChannelsErrorStaysWithinBlockExtent) {
  const Atlas in = halfAtlas(40, 40, 20, 20, 4, [](uint32_t t, uint32_t x, uint32_t y, int c) {
    return independent(t, x, y, c, -0.37f, 0.12f);
  });
  for (Bc1Quality q : kModes) {
    const auto errors = tileErrors(Decoded(in), Decoded(compressOk(in, q)));
    double worst = 0, excess = 0;
    for (const auto& tile : errors)
      for (const TileChannelError& e : tile)
        worst = std::max(worst, e.max_error / e.range), excess = std::max(excess, e.excess);
    std::printf("[independent channels] %-10s max error = range / %.1f, excess %.3f of the block extent\n", modeName(q),
                1 / worst, excess);
    EXPECT_LE(excess, 0.75) << modeName(q);
  }
}

// Each tile a distinct constant: decodes exactly per tile (blocks align with tiles, so nothing
// bleeds across a tile border); texels outside every tile are black. 12×8 tiles: not powers of 2.
TEST(Bc1Atlas, TileAddressingWithoutBleeding) {
  const uint32_t tile_count = 13;  // of 4 × 4 = 16 slots
  auto constant = [](uint32_t t, int c) { return float(t) * 0.37f - 2.0f + float(c) * float(t * t) * 1e-3f; };
  const Atlas in =
      halfAtlas(48, 32, 12, 8, tile_count, [&](uint32_t t, uint32_t, uint32_t, int c) { return constant(t, c); });
  for (Bc1Quality q : kModes) {
    Bc1AtlasStats stats;
    const Atlas out = compressOk(in, q, &stats);
    EXPECT_EQ(stats.rms, 0) << modeName(q);
    EXPECT_EQ(stats.psnr_db, 200) << modeName(q);
    const Decoded dout(out);
    for (uint32_t t = 0; t < tile_count; ++t)
      for (uint32_t y = 0; y < 8; ++y)
        for (uint32_t x = 0; x < 12; ++x)
          for (int c = 0; c < 3; ++c) ASSERT_EQ(dout.value(t, x, y, c), roundHalf(constant(t, c))) << t;
    const std::vector<uint8_t> rgba = lfm::decodeBc1ToRgba8(out.texels, 48, 32);
    for (uint32_t y = 24; y < 32; ++y)
      for (uint32_t x = 12; x < 48; ++x)
        for (int c = 0; c < 3; ++c) EXPECT_EQ(rgba[(y * 48 + x) * 4 + size_t(c)], 0);
  }
}

// RGBA8 with the term's scale/bias; RGBA16F with its own per-tile scale/bias; BC1 re-encoded.
TEST(Bc1Atlas, InputFormats) {
  const Atlas half = halfAtlas(40, 20, 20, 20, 2, [](uint32_t t, uint32_t x, uint32_t y, int c) {
    return t == 1 ? 0.75f : pcaLike(t, x, y, c, 0.0f, 1.0f);
  });
  Atlas rgba8 = half;
  rgba8.format = TexelFormat::Rgba8;
  rgba8.texels.assign(40 * 20 * 4, 0);
  const Decoded dhalf(half);
  for (size_t i = 0; i < 40 * 20 * 3; ++i)
    rgba8.texels[i / 3 * 4 + i % 3] = uint8_t(std::lround(dhalf.rgb[i] * 255.0f));
  ScaleBias term;
  for (int c = 0; c < 3; ++c) term.scale[c] = 2.0f + float(c), term.bias[c] = -1.0f;

  Atlas half_per_tile = half;  // per-tile scale/bias on the input replaces the term's
  half_per_tile.tile_scale_bias = {term, ScaleBias{}};

  for (const Atlas* in : {&rgba8, &half_per_tile}) {
    const Atlas out = compressOk(*in, Bc1Quality::ClusterFit, nullptr, 0, in == &rgba8 ? term : ScaleBias{});
    const Decoded din(*in, term), dout(out);
    const auto errors = tileErrors(din, dout);
    // din decodes with the term (scale 2 … 4, bias −1): an encoder that ignored it would be far off.
    for (int c = 0; c < 3; ++c) EXPECT_LE(errors[0][size_t(c)].excess, 0.4) << c;
    for (int c = 0; c < 3; ++c) EXPECT_EQ(errors[1][size_t(c)].max_error, 0) << c;
  }

  // BC1 → BC1: the input is decoded with its per-tile scale/bias; its blocks' colours already
  // lie on a palette line, so re-encoding costs about the endpoint grid; solid tiles stay exact.
  const Atlas once = compressOk(half, Bc1Quality::ClusterFit);
  Bc1AtlasStats stats;
  const Atlas twice = compressOk(once, Bc1Quality::ClusterFit, &stats);
  const auto errors = tileErrors(Decoded(once), Decoded(twice));
  for (int c = 0; c < 3; ++c) EXPECT_LE(errors[0][size_t(c)].max_error, kGridAllowance * errors[0][size_t(c)].range);
  for (int c = 0; c < 3; ++c) EXPECT_EQ(errors[1][size_t(c)].max_error, 0);
  std::printf("[BC1 re-encode] max error %.3g of range %.3g\n", errors[0][0].max_error, errors[0][0].range);
  EXPECT_EQ(Decoded(twice).value(1, 3, 3, 0), 0.75f);
}

TEST(Bc1Atlas, RejectsBadInput) {
  const Atlas good = halfAtlas(16, 16, 8, 8, 4, [](uint32_t, uint32_t, uint32_t, int) { return 0.5f; });
  auto expectRejected = [&](const std::function<void(Atlas&)>& breakIt, const std::string& text) {
    Atlas a = good;
    breakIt(a);
    const lfm::Result<Atlas> r = lfm::compressAtlasBc1(a, {}, Bc1Quality::ClusterFit, 1, nullptr);
    ASSERT_FALSE(r.isOk()) << text;
    EXPECT_EQ(r.status().code(), lfm::StatusCode::InvalidArgument);
    EXPECT_NE(r.status().message().find(text), std::string::npos) << r.status().message();
  };
  expectRejected([](Atlas& a) { a.width = 18, a.texels.resize(18 * 16 * 8); }, "width 18");
  expectRejected([](Atlas& a) { a.height = 14, a.texels.resize(16 * 14 * 8); }, "height 14");
  expectRejected([](Atlas& a) { a.tile_width = 6; }, "tile_width 6");
  expectRejected([](Atlas& a) { a.tile_height = 0; }, "tile_height 0");
  expectRejected([](Atlas& a) { a.tile_width = 32; }, "exceeds");
  expectRejected([](Atlas& a) { a.tile_count = 5; }, "tile_count 5");
  expectRejected([](Atlas& a) { a.texels.pop_back(); }, "texel bytes");
  expectRejected([](Atlas& a) { a.tile_scale_bias.resize(3); }, "tile_scale_bias");
  expectRejected([](Atlas& a) { a.format = TexelFormat(7); }, "unsupported input format 7");
  expectRejected([](Atlas& a) { a.texels[8 * 5 + 1] = 0x7C, a.texels[8 * 5] = 0; }, "non-finite");
  expectRejected(
      [](Atlas& a) {  // tile 2 (texels from (0, 8)) spans −3e38 … 1.5e38: its range is not a float
        a.tile_scale_bias.assign(4, ScaleBias{});
        a.tile_scale_bias[2].scale[0] = 3e38f;
        const size_t texel = 8 * 16;
        a.texels[texel * 8] = 0, a.texels[texel * 8 + 1] = 0xBC;  // stored −1
      },
      "tile 2 range overflows");
}

// The least-squares refit never makes a tile channel worse than the min/max scale/bias it
// started from (applied to the same blocks), and it does improve some.
TEST(Bc1Atlas, RefitNeverIncreasesError) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> uniform(-1, 1);
  const Atlas in = halfAtlas(64, 64, 16, 16, 16, [&](uint32_t t, uint32_t x, uint32_t y, int c) {
    const float smooth_part = pcaLike(t, x, y, c, -0.5f, 0.5f);
    return t % 3 == 0 ? uniform(rng) : t % 3 == 1 ? smooth_part : smooth_part + 0.05f * uniform(rng);
  });
  const Decoded din(in);
  for (Bc1Quality q : kModes) {
    const Atlas out = compressOk(in, q);
    Atlas minmax = out;  // the same blocks decoded with the pre-refit bias = min, scale = max − min
    for (uint32_t t = 0; t < 16; ++t)
      for (int c = 0; c < 3; ++c) {
        float lo = INFINITY, hi = -INFINITY;
        for (uint32_t y = 0; y < 16; ++y)
          for (uint32_t x = 0; x < 16; ++x)
            lo = std::min(lo, din.value(t, x, y, c)), hi = std::max(hi, din.value(t, x, y, c));
        minmax.tile_scale_bias[t].scale[c] = float(double(hi) - lo);
        minmax.tile_scale_bias[t].bias[c] = lo;
      }
    const auto refit = tileErrors(din, Decoded(out)), plain = tileErrors(din, Decoded(minmax));
    int improved = 0;
    for (uint32_t t = 0; t < 16; ++t)
      for (size_t c = 0; c < 3; ++c) {
        EXPECT_LE(refit[t][c].squared, plain[t][c].squared) << modeName(q) << " tile " << t << " channel " << c;
        improved += refit[t][c].squared < plain[t][c].squared * 0.99;
      }
    EXPECT_GT(improved, 0) << modeName(q);  // it is active (range fit gains the most)
    std::printf("[refit] %-10s improved %d of 48 tile channels by > 1%%\n", modeName(q), improved);
  }
}

TEST(Bc1Atlas, DeterministicAcrossThreadCounts) {
  std::mt19937 rng(9);
  std::uniform_real_distribution<float> uniform(-0.1f, 0.1f);
  for (uint32_t tile : {8u, 64u}) {  // many tiles (parallel over tiles) and one (over block rows)
    const Atlas in =
        halfAtlas(64, 64, tile, tile, (64 / tile) * (64 / tile),
                  [&](uint32_t t, uint32_t x, uint32_t y, int c) { return pcaLike(t, x, y, c, -1, 2) + uniform(rng); });
    for (Bc1Quality q : kModes) {
      Bc1AtlasStats s1, sn;
      const Atlas one = compressOk(in, q, &s1, 1);
      for (unsigned threads : {2u, 3u, 0u}) {
        const Atlas many = compressOk(in, q, &sn, threads);
        EXPECT_TRUE(one == many) << modeName(q) << " threads " << threads;
        EXPECT_EQ(std::memcmp(&s1, &sn, sizeof s1), 0) << modeName(q);
      }
    }
  }
}

// Not a tight assertion: prints throughput and PSNR so that a regression shows in the log.
TEST(Bc1Atlas, ThroughputAndPsnr) {
  const uint32_t side = 1024;
  std::mt19937 rng(1);
  std::uniform_int_distribution<int> jitter(-3, 3);
  const std::vector<uint8_t> rgba = image(
      side, side, [&](uint32_t x, uint32_t y, int c) { return std::clamp(smooth(x, y, c) + jitter(rng), 0, 255); });
  const double blocks = double(side / 4) * (side / 4);
  const unsigned all = std::max(1u, std::thread::hardware_concurrency());
  for (Bc1Quality q : kModes)
    for (unsigned threads : {1u, all}) {
      const auto start = std::chrono::steady_clock::now();
      const std::vector<uint8_t> out = lfm::encodeBc1(rgba.data(), side, side, q, threads);
      const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      std::printf("[throughput] %-10s %2u thread(s): %.0f blocks/s\n", modeName(q), threads, blocks / s);
      EXPECT_EQ(out.size(), size_t(blocks) * 8);
    }

  std::uniform_real_distribution<float> noise(-1, 1);
  const Atlas smooth_atlas = halfAtlas(
      256, 256, 32, 32, 64, [](uint32_t t, uint32_t x, uint32_t y, int c) { return pcaLike(t, x, y, c, -0.4f, 0.3f); });
  const Atlas noisy_atlas = halfAtlas(256, 256, 32, 32, 64, [&](uint32_t t, uint32_t x, uint32_t y, int c) {
    return pcaLike(t, x, y, c, -0.4f, 0.3f) + 0.2f * noise(rng);
  });
  for (Bc1Quality q : kModes) {
    Bc1AtlasStats smooth_stats, noisy_stats;
    compressOk(smooth_atlas, q, &smooth_stats);
    compressOk(noisy_atlas, q, &noisy_stats);
    std::printf("[psnr] %-10s smooth %.2f dB (max error %.4f), noisy %.2f dB (max error %.4f)\n", modeName(q),
                smooth_stats.psnr_db, smooth_stats.max_error, noisy_stats.psnr_db, noisy_stats.max_error);
    EXPECT_GT(smooth_stats.psnr_db, 33.0) << modeName(q);
    EXPECT_GT(noisy_stats.psnr_db, 12.0) << modeName(q);
  }
}

}  // namespace
