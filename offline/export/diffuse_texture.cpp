#include "offline/export/diffuse_texture.h"

#include <algorithm>

#include "lfmformat/atlas_texels.h"

namespace lfm {
namespace {

// The tile whose rectangle holds texel (x, y), or tile_count when none does.
uint32_t tileAt(const Atlas& atlas, uint32_t x, uint32_t y) {
  const uint32_t column = x / atlas.tile_width, row = y / atlas.tile_height;
  if (column >= atlas.tileColumns()) return atlas.tile_count;
  return std::min(row * atlas.tileColumns() + column, atlas.tile_count);
}

}  // namespace

Rgba8Image bakeDiffuseTexture(const Atlas& atlas) {
  const std::vector<float> rgb = decodeAtlasRgb(atlas);
  Rgba8Image out{atlas.width, atlas.height, {}};
  out.pixels.reserve(size_t(atlas.width) * atlas.height * 4);
  // Row by row through toSrgb8 (the one quantiser), so that a 16384² atlas needs no second
  // float copy beside its decoded texels.
  Image row;
  row.width = atlas.width;
  row.height = 1;
  row.rgba.assign(size_t(atlas.width) * 4, 1.0f);
  for (uint32_t y = 0; y < atlas.height; ++y) {
    for (uint32_t x = 0; x < atlas.width; ++x) {
      const float* texel = &rgb[(size_t(y) * atlas.width + x) * 3];
      // Scale/bias is linear, so applying it per texel before filtering equals the decoder's
      // applying it after: bilinear weights sum to 1.
      const uint32_t tile = tileAt(atlas, x, y);
      const ScaleBias identity;
      const ScaleBias& sb = tile < atlas.tile_count ? tileScaleBias(atlas, tile, identity) : identity;
      for (int c = 0; c < 3; ++c) row.rgba[size_t(x) * 4 + size_t(c)] = texel[c] * sb.scale[c] + sb.bias[c];
    }
    const Rgba8Image encoded = toSrgb8(row);
    out.pixels.insert(out.pixels.end(), encoded.pixels.begin(), encoded.pixels.end());
  }
  return out;
}

std::array<std::array<float, 2>, 3> diffuseCornerTexels(const Atlas& atlas, uint32_t tile) {
  const uint32_t columns = atlas.tileColumns();
  const float x = float((tile % columns) * atlas.tile_width + atlas.gutter) + 0.5f;
  const float y = float((tile / columns) * atlas.tile_height + atlas.gutter) + 0.5f;
  // The decoder takes the diffuse map's resolution from its tile's width (reference_decoder.h).
  const float span = float(atlas.tile_width - 2 * atlas.gutter) - 1.0f;
  return {{{x, y}, {x + span, y}, {x, y + span}}};
}

}  // namespace lfm
