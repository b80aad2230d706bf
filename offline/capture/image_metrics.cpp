#include "offline/capture/image_metrics.h"

#include <algorithm>
#include <cmath>

namespace lfm {

ImageError foregroundError(const Image& rendered, const Image& reference) {
  ImageError e;
  double squares = 0, absolutes = 0;
  for (size_t p = 0; p + 3 < reference.rgba.size() && p + 3 < rendered.rgba.size(); p += 4) {
    if (!(reference.rgba[p + 3] > 0.5f)) continue;
    for (size_t c = 0; c < 3; ++c) {
      const double a = linearToSrgb(std::clamp(rendered.rgba[p + c], 0.0f, 1.0f));
      const double b = linearToSrgb(std::clamp(reference.rgba[p + c], 0.0f, 1.0f));
      squares += (a - b) * (a - b);
      absolutes += std::abs(a - b);
    }
    ++e.pixels;
  }
  if (e.pixels == 0 || squares == 0) {
    e.psnr_db = 200;
    return e;
  }
  e.psnr_db = std::min(200.0, 10 * std::log10(3.0 * double(e.pixels) / squares));
  e.ape = 255.0 * absolutes / (3.0 * double(e.pixels));
  return e;
}

}  // namespace lfm
