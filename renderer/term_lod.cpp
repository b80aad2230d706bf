#include "renderer/term_lod.h"

#include <algorithm>
#include <cmath>

namespace lfm::renderer {

namespace {

double srgbEncode(double linear) {
  const double x = std::clamp(linear, 0.0, 1.0);
  return x <= 0.0031308 ? 12.92 * x : 1.055 * std::pow(x, 1.0 / 2.4) - 0.055;
}

}  // namespace

double projectedBoxPixels(const ViewCamera& c, const Vec3& lo, const Vec3& hi) {
  double x0 = INFINITY, y0 = INFINITY, x1 = -INFINITY, y1 = -INFINITY;
  for (int i = 0; i < 8; ++i) {
    const double w[3] = {(i & 1) ? hi.x : lo.x, (i & 2) ? hi.y : lo.y, (i & 4) ? hi.z : lo.z};
    double p[3] = {0, 0, 0};  // camera = Rᵀ (world − C)
    for (int r = 0; r < 3; ++r)
      for (int k = 0; k < 3; ++k) p[r] += c.rotation[size_t(k * 3 + r)] * (w[k] - c.position[size_t(k)]);
    if (!(p[2] > 0)) return INFINITY;  // also NaN
    const double u = c.fx * p[0] / p[2] + c.cx, v = c.fy * p[1] / p[2] + c.cy;
    if (!std::isfinite(u) || !std::isfinite(v)) return INFINITY;
    x0 = std::min(x0, u), x1 = std::max(x1, u), y0 = std::min(y0, v), y1 = std::max(y1, v);
  }
  const double width = std::clamp(x1, 0.0, double(c.width)) - std::clamp(x0, 0.0, double(c.width));
  const double height = std::clamp(y1, 0.0, double(c.height)) - std::clamp(y0, 0.0, double(c.height));
  return width * height;
}

double srgbSteps(double level, double change) {
  const double base = srgbEncode(level), magnitude = std::abs(change);
  return 255.0 * std::max(srgbEncode(level + magnitude) - base, base - srgbEncode(level - magnitude));
}

uint32_t termLodCount(const SegmentTermStats& stats, uint32_t stored_terms, double pixels, double exposure,
                      const TermLodLimits& limits) {
  if (!std::isfinite(pixels)) return stored_terms;
  // tail[k] = Σ_{k ≤ j < stored_terms} amplitude[j], from the last term backwards; the smallest k
  // whose tail is cheap enough wins, and tails only grow as k falls, so stop at the first too dear.
  const double level = exposure * stats.diffuse_level;
  double tail = 0;
  uint32_t count = stored_terms;
  for (uint32_t k = stored_terms; k > 0; --k) {
    const double a = k - 1 < stats.amplitude.size() ? std::abs(double(stats.amplitude[k - 1])) : 0.0;
    tail += a;
    const double steps = srgbSteps(level, exposure * tail);
    if (!(steps <= limits.max_steps && std::max(pixels, 0.0) * steps <= limits.pixel_steps)) break;
    count = k - 1;
  }
  return count;
}

}  // namespace lfm::renderer
