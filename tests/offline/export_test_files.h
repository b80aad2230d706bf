#pragma once
// .lfm models for the export tests: the sample file and variants of its diffuse layer in each
// texel format, built in code so every texel is known.

#include <cstring>
#include <random>

#include "lfmformat/half_float.h"
#include "lfmformat/model.h"
#include "lfmformat/sample_file.h"

namespace lfm::export_testing {

// A diffuse atlas of 8 × 8 tiles with gutter 1 (S = 6, the converter's BC1 layout), 4 × 2 tiles.
inline Atlas diffuseAtlas(TexelFormat format, uint32_t seed) {
  Atlas a;
  a.usage = AtlasUsage::Diffuse;
  a.format = format;
  a.width = 32;
  a.height = 16;
  a.tile_width = a.tile_height = 8;
  a.tile_count = 8;
  a.gutter = 1;
  a.texels.resize(texelBytes(format, a.width, a.height));
  std::mt19937 random(seed);
  if (format == TexelFormat::Rgba16f) {
    // Radiance beyond [0, 1] on both sides, to exercise the clamp.
    std::uniform_real_distribution<float> value(-0.25f, 1.5f);
    for (size_t i = 0; i + 1 < a.texels.size(); i += 2) {
      const uint16_t h = floatToHalf(value(random));
      std::memcpy(&a.texels[i], &h, 2);
    }
  } else {
    // Any 8 bytes are a BC1 block (both colour modes occur), any 4 an RGBA8 texel.
    for (uint8_t& byte : a.texels) byte = uint8_t(random());
  }
  return a;
}

// The sample file with its diffuse layer in two BC1 atlases (ids 3 and 4) with per-tile
// scale/bias that keeps the radiance inside [0, 1]; triangle 7 has no diffuse map.
inline LfmFile sampleWithBc1Diffuse() {
  LfmFile f = makeSampleLfm();
  for (uint32_t seed : {3u, 4u}) {
    Atlas a = diffuseAtlas(TexelFormat::Bc1Rgb, seed);
    for (uint32_t i = 0; i < a.tile_count; ++i)
      a.tile_scale_bias.push_back({{0.3f + 0.04f * i, 0.6f, 0.5f}, {0.05f, 0.3f, 0.1f + 0.02f * i}});
    f.atlases.push_back(std::move(a));
  }
  for (uint32_t t = 0; t < 8; ++t) f.diffuse[t] = t == 7 ? TileRef{} : TileRef{3 + t % 2, t};
  return f;
}

// The sample file with its diffuse layer in an RGBA16F atlas (id 3) holding values in
// [−0.25, 1.5].
inline LfmFile sampleWithHalfDiffuse() {
  LfmFile f = makeSampleLfm();
  f.atlases.push_back(diffuseAtlas(TexelFormat::Rgba16f, 5));
  for (uint32_t t = 0; t < 8; ++t) f.diffuse[t] = {3, 7 - t};
  return f;
}

}  // namespace lfm::export_testing
