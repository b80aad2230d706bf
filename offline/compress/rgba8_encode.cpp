#include "offline/compress/rgba8_encode.h"

#include <algorithm>
#include <cmath>

#include "lfmformat/atlas_texels.h"

namespace lfm {

namespace {

struct TileArea {
  uint32_t x0, y0;
};

TileArea tileArea(const Atlas& atlas, uint32_t tile) {
  const uint32_t columns = atlas.width / atlas.tile_width;
  return {(tile % columns) * atlas.tile_width, (tile / columns) * atlas.tile_height};
}

Status checkAtlas(const Atlas& atlas, const char* who) {
  if (atlas.tile_width == 0 || atlas.tile_height == 0 || atlas.tile_width > atlas.width ||
      atlas.tile_height > atlas.height)
    return invalidArgument(std::string(who) + ": tiles must be 1 … the atlas's size");
  const uint64_t grid = uint64_t(atlas.width / atlas.tile_width) * (atlas.height / atlas.tile_height);
  if (atlas.tile_count == 0 || atlas.tile_count > grid)
    return invalidArgument(std::string(who) + ": tile_count " + std::to_string(atlas.tile_count) + " outside 1 … " +
                           std::to_string(grid));
  if (atlas.texels.size() != texelBytes(atlas.format, atlas.width, atlas.height))
    return invalidArgument(std::string(who) + ": texel bytes do not match the atlas's format and size");
  if (!atlas.tile_scale_bias.empty() && atlas.tile_scale_bias.size() != atlas.tile_count)
    return invalidArgument(std::string(who) + ": tile_scale_bias must be empty or one per tile");
  return Status::ok();
}

// Decoded RGB (stored × scale + bias) of every texel of every tile; texels outside tiles stay 0.
std::vector<float> decodedTexels(const Atlas& atlas, const ScaleBias& term) {
  std::vector<float> rgb = decodeAtlasRgb(atlas);
  for (uint32_t tile = 0; tile < atlas.tile_count; ++tile) {
    const ScaleBias& sb = tileScaleBias(atlas, tile, term);
    const TileArea area = tileArea(atlas, tile);
    for (uint32_t y = area.y0; y < area.y0 + atlas.tile_height; ++y)
      for (uint32_t x = area.x0; x < area.x0 + atlas.tile_width; ++x)
        for (int c = 0; c < 3; ++c) {
          float& value = rgb[(size_t(y) * atlas.width + x) * 3 + size_t(c)];
          value = value * sb.scale[c] + sb.bias[c];
        }
  }
  return rgb;
}

}  // namespace

Result<Atlas> compressAtlasRgba8(const Atlas& atlas, const ScaleBias& term) {
  LFM_RETURN_IF_ERROR(checkAtlas(atlas, "compressAtlasRgba8"));
  const std::vector<float> decoded = decodedTexels(atlas, term);
  Atlas out;
  out.usage = atlas.usage;
  out.format = TexelFormat::Rgba8;
  out.width = atlas.width;
  out.height = atlas.height;
  out.tile_width = atlas.tile_width;
  out.tile_height = atlas.tile_height;
  out.tile_count = atlas.tile_count;
  out.gutter = atlas.gutter;
  out.texels.assign(texelBytes(TexelFormat::Rgba8, atlas.width, atlas.height), 0);
  for (size_t i = 3; i < out.texels.size(); i += 4) out.texels[i] = 255;
  out.tile_scale_bias.resize(atlas.tile_count);
  for (uint32_t tile = 0; tile < atlas.tile_count; ++tile) {
    const TileArea area = tileArea(atlas, tile);
    ScaleBias& sb = out.tile_scale_bias[tile];
    for (int c = 0; c < 3; ++c) {
      float lo = INFINITY, hi = -INFINITY;
      for (uint32_t y = area.y0; y < area.y0 + atlas.tile_height; ++y)
        for (uint32_t x = area.x0; x < area.x0 + atlas.tile_width; ++x) {
          const float v = decoded[(size_t(y) * atlas.width + x) * 3 + size_t(c)];
          if (!std::isfinite(v)) return invalidArgument("compressAtlasRgba8: a non-finite texel in tile " + std::to_string(tile));
          lo = std::min(lo, v);
          hi = std::max(hi, v);
        }
      const double range = double(hi) - double(lo);
      if (!std::isfinite(float(range))) return invalidArgument("compressAtlasRgba8: tile " + std::to_string(tile) + "'s range overflows float");
      sb.bias[c] = lo;
      sb.scale[c] = float(range);
      for (uint32_t y = area.y0; y < area.y0 + atlas.tile_height; ++y)
        for (uint32_t x = area.x0; x < area.x0 + atlas.tile_width; ++x) {
          const size_t at = size_t(y) * atlas.width + x;
          const double unit = range > 0 ? (double(decoded[at * 3 + size_t(c)]) - lo) / range : 0.0;
          out.texels[at * 4 + size_t(c)] = uint8_t(std::lround(std::clamp(unit, 0.0, 1.0) * 255.0));
        }
    }
  }
  return out;
}

Result<std::vector<double>> tileSquaredErrors(const Atlas& before, const Atlas& after, const ScaleBias& term) {
  LFM_RETURN_IF_ERROR(checkAtlas(before, "tileSquaredErrors"));
  LFM_RETURN_IF_ERROR(checkAtlas(after, "tileSquaredErrors"));
  if (before.width != after.width || before.height != after.height || before.tile_width != after.tile_width ||
      before.tile_height != after.tile_height || before.tile_count != after.tile_count || before.usage != after.usage)
    return invalidArgument("tileSquaredErrors: the atlases differ in usage, size or tiles");
  const std::vector<float> a = decodedTexels(before, term), b = decodedTexels(after, term);
  std::vector<double> errors(before.tile_count, 0.0);
  for (uint32_t tile = 0; tile < before.tile_count; ++tile) {
    const TileArea area = tileArea(before, tile);
    double sum = 0;
    for (uint32_t y = area.y0; y < area.y0 + before.tile_height; ++y)
      for (uint32_t x = area.x0; x < area.x0 + before.tile_width; ++x)
        for (int c = 0; c < 3; ++c) {
          const size_t at = (size_t(y) * before.width + x) * 3 + size_t(c);
          const double d = double(b[at]) - double(a[at]);
          sum += d * d;
        }
    errors[tile] = sum;
  }
  return errors;
}

}  // namespace lfm
