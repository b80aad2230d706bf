#pragma once
// RGBA8 atlases with per-tile scale/bias: the form a rate–distortion allocator picks for a map
// group whose BC1 error costs more than the bytes BC1 saves (8 bits per channel against BC1's
// 5:6:5 endpoints and 2-bit indices; 4 bytes per texel against 0.5).

#include <vector>

#include "lfmformat/model.h"
#include "lfmformat/status.h"

namespace lfm {

// The RGBA8 version of an RGBA16F, RGBA8 or BC1 atlas, decoded with its per-tile scale/bias or
// else `term`. Per tile (gutter included) and channel: bias = min, scale = max − min, values
// rounded to the nearest of 256 steps (a constant channel: scale 0, bias its value, exact).
// Keeps usage, sizes, tiles and gutter; has tile_count scale/bias entries; texels outside every
// tile are black, alpha 255. Errors (InvalidArgument): an atlas validateModel would reject, a
// non-finite decoded value.
Result<Atlas> compressAtlasRgba8(const Atlas& atlas, const ScaleBias& term);

// Per tile of `before` (tile_count entries): Σ over the tile's texels (gutter included) and RGB
// of (decoded after − decoded before)², each decoded with its own per-tile scale/bias or `term`.
// The two atlases must share usage, sizes and tiles (InvalidArgument otherwise).
Result<std::vector<double>> tileSquaredErrors(const Atlas& before, const Atlas& after, const ScaleBias& term);

}  // namespace lfm
