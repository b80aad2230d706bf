#pragma once
// PCA factorisation of one colour channel of a vertex light-field matrix (Algorithm 4.1, §4.3.1).

#include <cstdint>

#include "offline/fit/light_field.h"

namespace lfm {

struct PcaOptions {
  int max_terms = 3;                               // K
  MapPrecision precision = MapPrecision::Float16;  // u, v and the mean are rounded to this
  uint64_t seed = 1;                               // start vectors; the caller derives it per vertex
  int max_iterations = 300;                        // power iterations per term
  double tolerance = 1e-9;                         // relative change of the eigenvalue that ends them
};

// F = I · W (never formed). The mean column (F's average over the N² grid views) is the base;
// then up to K terms by deflation. Each term is the top eigenvector of the residual's M × M Gram
// R Rᵀ = A (B Bᵀ) Aᵀ, applied in factored form (R = A·B with B = [W; dense rows], O(M·V) per
// product, the Gram never formed), found by power iteration with a Rayleigh–Ritz step over its
// Krylov iterates (Lanczos); it ends when the eigenvalue estimate changes by ≤ tolerance
// (relative) or after max_iterations products. λ is split between u and v by Algorithm 4.1's α
// (equal largest magnitudes); sign rule: the entry of u with the largest magnitude (lowest index
// on ties, judged on the stored values) is positive; u and v are rounded to `precision` before
// the next residual is formed.
// Stops early, with fewer terms, when the residual or the next term's σ² is below 1e-13 ‖F‖²
// (numerically zero: rank below K, constant or all-zero input), or when the rounded term would
// not lower the error (so error_energy never increases with k). error_energy has K_c + 1 entries
// (k = 0 … K_c), each ‖F − rounded approximation with k terms‖²_F, accumulated in double.
// M = 0, V = 0 or N² = 0: base of M zeros, no terms, error_energy = {0}.
// samples must be finite (M × V, V = interpolation.view_count); every non-zero weight must name
// a view < V. Deterministic for a given seed (and build).
ChannelFactors factorPca(const Eigen::MatrixXf& samples, const ViewInterpolation& interpolation,
                         const PcaOptions& options);

}  // namespace lfm
