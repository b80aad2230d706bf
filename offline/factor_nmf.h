#pragma once
// NMF factorisation of one colour channel of a vertex light-field matrix (Algorithm 4.2, §4.3.2).

#include <cstdint>

#include "offline/light_field.h"

namespace lfm {

struct NmfOptions {
  int terms = 3;                                   // K
  MapPrecision precision = MapPrecision::Float16;  // u, v and the minimum are rounded to this
  uint64_t seed = 1;
  int max_iterations = 500;
  double tolerance = 1e-5;  // relative decrease of the objective per iteration that ends them
};

// F = I · W (never formed). The base is F's row minimum over the grid views, so F − base · 1ᵀ ≥ 0;
// then K non-negative terms by Lee and Seung's multiplicative updates (safe epsilon in the
// denominators, strictly positive seeded start that cannot stick at zero), the scale ambiguity
// normalised, terms ordered by energy (‖u‖·‖v‖, largest first), u and v rounded to `precision`.
// error_energy has 2 entries: k = 0 (base only) and k = K_c (all terms), squared Frobenius norms.
ChannelFactors factorNmf(const Eigen::MatrixXf& samples, const ViewInterpolation& interpolation,
                         const NmfOptions& options);

// The objective ‖F − base·1ᵀ − U Vᵀ‖²_F after each iteration of the last factorNmf call on this
// thread (tests check it never increases).
const std::vector<double>& lastNmfObjectiveHistory();

}  // namespace lfm
