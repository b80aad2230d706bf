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

// F = I · W (never formed). The base is F's row minimum over the grid views, rounded down to
// `precision` (the largest stored value ≤ the minimum), so F' = F − base · 1ᵀ ≥ 0 holds for the
// stored base. Then K non-negative terms by Lee and Seung's multiplicative updates, alternating
// U and V (each half step repeated a few times while its expensive product with F' is reused),
// products through F' = (I − base·1ᵀ)·W; a safe ε in both parts of each ratio (0/0 stays 1), a
// strictly positive seeded start scaled to F''s RMS, and max|u_k| = max|v_k| rebalanced every
// iteration. Ends when the objective's relative decrease in one iteration is < tolerance
// (tolerance ≤ 0: run all max_iterations) or it reaches 0. Terms are ordered by energy
// (‖u‖·‖v‖, largest first), u and v rounded to `precision`; terms whose energy or rounded
// factors are zero are dropped, and F' below 1e-13 ‖F‖² (constant or zero input) gets no terms.
// error_energy always has 2 entries: k = 0 (base only) and k = K_c (all stored terms), squared
// Frobenius norms in double. M = 0, V = 0 or N² = 0: M zeros, no terms, error_energy = {0, 0}.
// samples must be finite; deterministic for a given seed (and build).
ChannelFactors factorNmf(const Eigen::MatrixXf& samples, const ViewInterpolation& interpolation,
                         const NmfOptions& options);

// The objective ‖F − base·1ᵀ − U Vᵀ‖²_F (unrounded factors) after each iteration of the last
// factorNmf call on this thread; empty when that call ran no iteration. Tests check it never
// increases. The reference stays valid until the next factorNmf call on the same thread.
const std::vector<double>& lastNmfObjectiveHistory();

}  // namespace lfm
