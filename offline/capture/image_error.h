#pragma once
// The project's one image metric: error of a rendered image against a capture's reference, by the
// dissertation's convention (§6.3): over the reference's foreground pixels (alpha > 0.5), in 8-bit
// sRGB as a viewer shows them and as the images are stored, RGB only, pooled over all pixels of all
// views (not averaged per view). A foreground pixel the render left empty is compared as the black
// it is, so missing geometry costs error instead of being skipped; background pixels are ignored.
// lfmview's benchmark and lfmconvert's test-view figures both report it.

#include <cstdint>

#include "lfmformat/status.h"
#include "offline/capture/image.h"

namespace lfm {

// Sums that pool over any number of image pairs (PSNR over all foreground pixels of all views).
struct ImageErrorSums {
  uint64_t foreground_pixels = 0;
  double squared_error = 0;   // Σ over foreground pixels and R, G, B of (render − reference)², 8-bit units
  double absolute_error = 0;  // Σ of |render − reference| over the same

  ImageErrorSums& operator+=(const ImageErrorSums& other);
};

// Reference alpha above 0.5, i.e. 128 … 255 in 8 bits.
inline bool isForeground(uint8_t reference_alpha) { return reference_alpha >= 128; }

// Errors: InvalidArgument when the sizes differ (the message gives both).
Result<ImageErrorSums> foregroundError(const Rgba8Image& render, const Rgba8Image& reference);
// Linear images, compared as toSrgb8 shows them.
Result<ImageErrorSums> foregroundError(const Image& render, const Image& reference);

// 10 · log10(255² / mean squared error) in dB over foreground channels: +infinity for identical
// foregrounds, NaN without foreground pixels.
double psnrDb(const ImageErrorSums& sums);
// Mean absolute 8-bit error over foreground R, G, B (0 … 255); NaN without foreground pixels.
double averagePixelError(const ImageErrorSums& sums);

}  // namespace lfm
