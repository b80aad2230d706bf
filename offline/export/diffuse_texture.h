#pragma once
// The diffuse layer of an .lfm as an ordinary texture: a diffuse atlas decoded texel by texel
// and encoded to 8-bit sRGB, with the texture coordinates at which the CPU reference decoder
// reads a triangle's corners (docs/light-field-maps.md, "Surface maps"), so that a glTF viewer's
// bilinear lookup of the texture reads the same texels the decoder does.

#include <array>
#include <cstdint>

#include "lfmformat/model.h"
#include "offline/capture/image.h"

namespace lfm {

// atlas: a well-formed diffuse atlas (validateModel), any texel format. Returns width × height
// RGBA8 texels: each texel's stored RGB × its tile's scale + bias (identity for an atlas without
// per-tile values and for texels outside every tile, as the decoder's diffuse lookup does),
// clamped to [0, 1], sRGB-encoded and rounded to nearest (toSrgb8); alpha 255.
Rgba8Image bakeDiffuseTexture(const Atlas& atlas);

// Texel coordinates (x right, y down; the atlas's top-left corner is (0, 0), texel centres at
// + 0.5) of corners 0, 1 and 2 of a triangle whose diffuse map is `tile` (< atlas.tile_count):
// the tile's nodes (0, 0), (S − 1, 0) and (0, S − 1), S = tile_width − 2 · gutter. Divided by
// the atlas's width and height they are glTF texture coordinates.
std::array<std::array<float, 2>, 3> diffuseCornerTexels(const Atlas& atlas, uint32_t tile);

}  // namespace lfm
