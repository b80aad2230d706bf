#pragma once
// Lower bounds on squared distances from a few principal directions, so the vector quantiser's
// nearest-code-vector search computes exact distances only where a code vector can still win.
//
// With P an orthonormal basis of d principal directions of the (centred) data and y = x − mean,
//   ‖x − c‖ ≥ sqrt(‖P(yx − yc)‖² + (‖Q yx‖ − ‖Q yc‖)²),   Q the complement of P,
// which is tight for light-field maps: they are smooth, so P holds most of their energy and the
// residuals ‖Q y‖ are mostly noise. Every quantity is computed in float (the products as GEMMs)
// with worst-case rounding bounds folded in, so a code vector the bound rules out is truly farther
// than the exact (double) distance it is compared with.

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace lfm {

// Per-vector quantities the bound needs, for a set of vectors centred on one mean.
struct ProjectedSet {
  Eigen::MatrixXf z;            // d × count: P y, in float
  std::vector<double> norm;     // ‖y‖
  std::vector<double> z_norm2;  // ‖z‖², in double from the float z
  std::vector<double> error;    // bound on ‖z − P̃y‖ (P̃ the exact orthonormal basis near P): rounding
  std::vector<double> residual_low, residual_high;  // bounds on ‖Q̃ y‖
  std::vector<uint8_t> finite;  // 0 where float overflowed: such a vector or code vector gets no bound
};

struct VqProjection {
  size_t dim = 0;
  Eigen::MatrixXf basis;  // dim × d, orthonormal columns; d = 0: no projection (small dimension)
  size_t rank() const { return size_t(basis.cols()); }

  // Projects rows (count × dim, row-major) centred on `mean`.
  ProjectedSet project(const float* rows, size_t count, const float* mean) const;
};

// d = min(32, dim / 4) principal directions of the rows (a deterministic subset of at most 1024,
// randomized range finder seeded by `seed`); none when dim < 64, where the direct distance GEMM
// is as cheap.
VqProjection principalProjection(const float* rows, size_t count, size_t dim, const float* mean, uint64_t seed);

}  // namespace lfm
