#pragma once
// Image error against a captured photograph, in the dissertation's convention (§6.3): over the
// reference's foreground pixels only (alpha > 0.5), on the 8-bit sRGB values a viewer shows.

#include "offline/capture/image.h"

namespace lfm {

struct ImageError {
  double psnr_db = 0;  // 10·log10(1 / MSE), sRGB values in [0, 1]; 200 when identical
  double ape = 0;      // average absolute error, in 8-bit steps
  size_t pixels = 0;   // foreground pixels compared
};

// rendered and reference: linear RGBA of the same size. Linear values are clamped to [0, 1] and
// sRGB-encoded; foreground the render leaves empty (black) counts as error, not as skipped.
// No foreground pixels: psnr 200, ape 0, pixels 0.
ImageError foregroundError(const Image& rendered, const Image& reference);

}  // namespace lfm
