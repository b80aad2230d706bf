#include "lfmformat/model.h"

namespace lfm {

uint64_t texelBytes(TexelFormat format, uint32_t width, uint32_t height) {
  switch (format) {
    case TexelFormat::Bc1Rgb: return uint64_t((width + 3) / 4) * ((height + 3) / 4) * 8;
    case TexelFormat::Rgba8: return uint64_t(width) * height * 4;
    case TexelFormat::Rgba16f: return uint64_t(width) * height * 8;
  }
  return 0;
}

}  // namespace lfm
