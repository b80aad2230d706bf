#include "offline/capture/image_error.h"

#include <cmath>
#include <cstdlib>
#include <limits>
#include <string>

namespace lfm {

ImageErrorSums& ImageErrorSums::operator+=(const ImageErrorSums& other) {
  foreground_pixels += other.foreground_pixels;
  squared_error += other.squared_error;
  absolute_error += other.absolute_error;
  return *this;
}

Result<ImageErrorSums> foregroundError(const Rgba8Image& render, const Rgba8Image& reference) {
  if (render.width != reference.width || render.height != reference.height) {
    return invalidArgument("render is " + std::to_string(render.width) + "x" + std::to_string(render.height) +
                           " but the reference is " + std::to_string(reference.width) + "x" +
                           std::to_string(reference.height));
  }
  const size_t pixels = size_t(render.width) * render.height;
  if (render.pixels.size() != pixels * 4 || reference.pixels.size() != pixels * 4) {
    return invalidArgument("image pixel buffers do not hold width x height x 4 bytes");
  }
  ImageErrorSums sums;
  // Integer sums are exact (≤ 3 · 255² per pixel), so pooling order cannot change the result.
  uint64_t squared = 0, absolute = 0;
  for (size_t i = 0; i < pixels; ++i) {
    const uint8_t* ref = &reference.pixels[i * 4];
    if (!isForeground(ref[3])) continue;
    const uint8_t* out = &render.pixels[i * 4];
    ++sums.foreground_pixels;
    for (int c = 0; c < 3; ++c) {
      const int difference = int(out[c]) - int(ref[c]);
      squared += uint64_t(difference * difference);
      absolute += uint64_t(std::abs(difference));
    }
  }
  sums.squared_error = double(squared);
  sums.absolute_error = double(absolute);
  return sums;
}

Result<ImageErrorSums> foregroundError(const Image& render, const Image& reference) {
  return foregroundError(toSrgb8(render), toSrgb8(reference));
}

double psnrDb(const ImageErrorSums& sums) {
  if (sums.foreground_pixels == 0) return std::numeric_limits<double>::quiet_NaN();
  if (sums.squared_error == 0) return std::numeric_limits<double>::infinity();
  const double mse = sums.squared_error / (3.0 * double(sums.foreground_pixels));
  return 10.0 * std::log10(255.0 * 255.0 / mse);
}

double averagePixelError(const ImageErrorSums& sums) {
  if (sums.foreground_pixels == 0) return std::numeric_limits<double>::quiet_NaN();
  return sums.absolute_error / (3.0 * double(sums.foreground_pixels));
}

}  // namespace lfm
