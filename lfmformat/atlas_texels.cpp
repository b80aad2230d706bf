#include "lfmformat/atlas_texels.h"

#include "lfmformat/bc1_decode.h"
#include "lfmformat/half_float.h"

namespace lfm {

std::vector<float> decodeAtlasRgb(const Atlas& atlas) {
  const size_t texels = size_t(atlas.width) * atlas.height;
  std::vector<float> rgb(texels * 3);
  switch (atlas.format) {
    case TexelFormat::Rgba16f:
      for (size_t i = 0; i < texels; ++i)
        for (size_t c = 0; c < 3; ++c) {
          const uint8_t* p = &atlas.texels[i * 8 + c * 2];
          rgb[i * 3 + c] = halfToFloat(uint16_t(p[0] | (p[1] << 8)));
        }
      break;
    case TexelFormat::Rgba8:
      for (size_t i = 0; i < texels; ++i)
        for (size_t c = 0; c < 3; ++c) rgb[i * 3 + c] = float(atlas.texels[i * 4 + c]) / 255.0f;
      break;
    case TexelFormat::Bc1Rgb: {
      const std::vector<uint8_t> rgba = decodeBc1ToRgba8(atlas.texels, atlas.width, atlas.height);
      for (size_t i = 0; i < texels; ++i)
        for (size_t c = 0; c < 3; ++c) rgb[i * 3 + c] = float(rgba[i * 4 + c]) / 255.0f;
      break;
    }
  }
  return rgb;
}

}  // namespace lfm
