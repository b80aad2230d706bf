#include "offline/fit/map_precision.h"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>

namespace lfm {

float roundToPrecision(float value, MapPrecision precision) {
  if (precision == MapPrecision::Float32 || !std::isfinite(value)) return value;
  constexpr float kHalfMax = 65504.0f;
  const float clamped = std::clamp(value, -kHalfMax, kHalfMax);
  return static_cast<float>(Eigen::half(clamped));  // Eigen::half rounds to nearest even
}

void roundToPrecision(Eigen::Ref<Eigen::VectorXf> values, MapPrecision precision) {
  if (precision == MapPrecision::Float32) return;
  for (Eigen::Index i = 0; i < values.size(); ++i) values[i] = roundToPrecision(values[i], precision);
}

}  // namespace lfm
