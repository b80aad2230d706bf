#include "offline/export/diffuse_texture.h"

#include "offline/decode/atlas_texels.h"

namespace lfm {

Rgba8Image bakeDiffuseTexture(const Atlas& atlas) {
  Image decoded;
  decoded.width = atlas.width;
  decoded.height = atlas.height;
  decoded.rgba.assign(size_t(atlas.width) * atlas.height * 4, 1.0f);
  const std::vector<float> rgb = decodeAtlasRgb(atlas);
  for (size_t i = 0; i < size_t(atlas.width) * atlas.height; ++i)
    for (size_t c = 0; c < 3; ++c) decoded.rgba[i * 4 + c] = rgb[i * 3 + c];
  // Scale/bias is linear, so applying it per texel before filtering equals the decoder's
  // applying it after: bilinear weights sum to 1.
  const uint32_t columns = atlas.tileColumns();
  for (uint32_t tile = 0; tile < atlas.tile_count && !atlas.tile_scale_bias.empty(); ++tile) {
    const ScaleBias& sb = atlas.tile_scale_bias[tile];
    const uint32_t x0 = (tile % columns) * atlas.tile_width, y0 = (tile / columns) * atlas.tile_height;
    for (uint32_t y = y0; y < y0 + atlas.tile_height; ++y)
      for (uint32_t x = x0; x < x0 + atlas.tile_width; ++x) {
        float* texel = decoded.pixel(x, y);
        for (int c = 0; c < 3; ++c) texel[c] = texel[c] * sb.scale[c] + sb.bias[c];
      }
  }
  return toSrgb8(decoded);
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
