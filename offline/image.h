#pragma once
// Images as the offline stages use them: linear-light float RGBA, rows top to bottom.
// Loading linearises 8- and 16-bit integer files (sRGB) and keeps float files (EXR) as they are.

#include <cstdint>
#include <string>
#include <vector>

#include "lfmformat/status.h"

namespace lfm {

struct Image {
  uint32_t width = 0, height = 0;
  std::vector<float> rgba;  // width × height × 4, linear; alpha = coverage (1 where no alpha channel)

  float* pixel(uint32_t x, uint32_t y) { return &rgba[(size_t(y) * width + x) * 4]; }
  const float* pixel(uint32_t x, uint32_t y) const { return &rgba[(size_t(y) * width + x) * 4]; }
};

float srgbToLinear(float v);
float linearToSrgb(float v);

// Reads PNG, JPEG, EXR, TIFF (anything OpenImageIO reads). Errors name the path.
Result<Image> loadImage(const std::string& path);

// Applies a mask image (any format; its first channel > 0.5 = foreground) to image's alpha.
// The mask must have the image's size.
Status applyMask(const std::string& mask_path, Image* image);

// Writes an 8-bit sRGB PNG with alpha (crash-safe: temporary file then rename).
Status writePngSrgb(const std::string& path, const Image& image);

// Writes a linear float EXR (crash-safe).
Status writeExr(const std::string& path, const Image& image);

}  // namespace lfm
