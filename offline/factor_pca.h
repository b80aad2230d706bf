#pragma once
// PCA factorisation of one colour channel of a vertex light-field matrix (Algorithm 4.1, §4.3.1).

#include <cstdint>

#include "offline/light_field.h"

namespace lfm {

struct PcaOptions {
  int max_terms = 3;                               // K
  MapPrecision precision = MapPrecision::Float16;  // u, v and the mean are rounded to this
  uint64_t seed = 1;                               // start vectors; the caller derives it per vertex
  int max_iterations = 300;                        // power iterations per term
  double tolerance = 1e-9;                         // relative change of the eigenvalue that ends them
};

// F = I · W (never formed). The mean column (F's average over the N² grid views) is the base;
// then up to K terms by deflation: power iteration on the smaller Gram side of the residual,
// λ split between u and v by Algorithm 4.1's α (equal largest magnitudes), sign rule: the entry
// of u with the largest magnitude (lowest index on ties) is positive; u and v rounded to
// `precision` before the next residual is formed. Stops early, with fewer terms, when the
// residual is numerically zero (rank below K). error_energy has K_c + 1 entries (k = 0 … K_c),
// each the squared Frobenius norm of F minus the rounded approximation with k terms.
// Deterministic for a given seed.
ChannelFactors factorPca(const Eigen::MatrixXf& samples, const ViewInterpolation& interpolation,
                         const PcaOptions& options);

}  // namespace lfm
