#pragma once
// Rounding to the precision light-field maps are stored at.

#include <Eigen/Core>

#include "offline/fit/light_field.h"

namespace lfm {

// Nearest value the precision represents (Float16: round to nearest even binary16, finite
// values beyond ±65504 saturate to ±65504).
float roundToPrecision(float value, MapPrecision precision);
void roundToPrecision(Eigen::Ref<Eigen::VectorXf> values, MapPrecision precision);

}  // namespace lfm
