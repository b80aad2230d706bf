#include "renderer/render_compare.h"

#include <algorithm>
#include <cmath>

namespace lfm::render_testing {

FrameComparison compareWithReference(const renderer::FrameImages& frame, const Image& reference) {
  FrameComparison out;
  double sum = 0;
  auto covered = [&](int x, int y) {
    if (x < 0 || y < 0 || x >= int(reference.width) || y >= int(reference.height)) return false;
    return reference.pixel(uint32_t(x), uint32_t(y))[3] > 0.5f;
  };
  for (uint32_t y = 0; y < reference.height; ++y)
    for (uint32_t x = 0; x < reference.width; ++x) {
      bool interior = true;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) interior = interior && covered(int(x) + dx, int(y) + dy);
      if (!interior) continue;
      ++out.interior_pixels;
      const float* ref = reference.pixel(x, y);
      const float* gpu = &frame.accumulation[(size_t(y) * frame.width + x) * 4];
      if (!(gpu[3] > 0.5f)) ++out.coverage_mismatch;
      for (int c = 0; c < 3; ++c) {
        out.max_linear_error = std::max(out.max_linear_error, double(std::abs(gpu[c] - ref[c])));
        const double a = linearToSrgb(std::clamp(gpu[c], 0.0f, 1.0f));
        const double b = linearToSrgb(std::clamp(ref[c], 0.0f, 1.0f));
        sum += (a - b) * (a - b);
        out.max_error_steps = std::max(out.max_error_steps, std::abs(a - b) * 255.0);
      }
    }
  const double mse = out.interior_pixels ? sum / (3.0 * out.interior_pixels) : 0;
  out.psnr_db = mse > 0 ? 10 * std::log10(1.0 / mse) : 200.0;
  return out;
}

}  // namespace lfm::render_testing
