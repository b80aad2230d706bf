#pragma once
// An atlas's stored texels as float RGB, whatever its format: what every CPU consumer of an
// .lfm (reference decoder, compression error measurements, the renderer's term amplitudes) reads. BC1 goes through the one
// reference decoder (lfmformat/bc1_decode.h), UNORM values are stored / 255.

#include <cstdint>
#include <vector>

#include "lfmformat/model.h"

namespace lfm {

// width × height × 3 floats, rows top to bottom, before any scale/bias. The atlas must be
// well formed (validateModel): texels exactly texelBytes(format, width, height).
std::vector<float> decodeAtlasRgb(const Atlas& atlas);

// The scale/bias that decodes `tile` of `atlas`: its per-tile entry, else `fallback`.
inline const ScaleBias& tileScaleBias(const Atlas& atlas, uint32_t tile, const ScaleBias& fallback) {
  return atlas.tile_scale_bias.empty() ? fallback : atlas.tile_scale_bias[tile];
}

}  // namespace lfm
