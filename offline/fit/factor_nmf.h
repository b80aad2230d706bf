#pragma once
// NMF factorisation of one colour channel of a vertex light-field matrix (Algorithm 4.2, §4.3.2).

#include <cstdint>

#include "offline/fit/light_field.h"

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
// stored base. Then K non-negative terms by HALS (hierarchical alternating least squares,
// Cichocki and Phan, with Gillis and Glineur's repeated inner passes), alternating U and V: each
// outer iteration forms F'V, VᵀV, F'ᵀU and UᵀU once, products through F' = (I − base·1ᵀ)·W (the
// same cost as a multiplicative-update iteration), then updates one column at a time by its
// exact non-negative least-squares minimiser, so the objective never increases and it converges
// in far fewer iterations than Lee and Seung's multiplicative updates. Floor 0 (an additive step
// can leave 0 again); a term whose u_k or v_k becomes all zero is re-seeded without changing the
// objective. Strictly positive seeded start scaled to F''s RMS; max|u_k| = max|v_k| rebalanced
// every iteration. Ends when the objective's relative decrease in one iteration is < tolerance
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
