#include "offline/compress/vq_projection.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "offline/capture/splitmix64.h"

namespace lfm {
namespace {

constexpr size_t kMaxRank = 32;           // GEMM cost grows with it; the residual term covers the rest
constexpr size_t kMinDimension = 64;      // below this the direct distance GEMM costs about as much
constexpr size_t kSampleRows = 1024;      // rows the basis is found from
constexpr size_t kOversample = 8;         // extra range-finder columns
constexpr size_t kProjectBlock = 1024;    // rows projected per GEMM
constexpr double kUnit = 0x1p-24;         // float unit roundoff

}  // namespace

VqProjection principalProjection(const float* rows, size_t count, size_t dim, const float* mean, uint64_t seed) {
  VqProjection p;
  p.dim = dim;
  if (dim < kMinDimension) return p;
  const size_t rank = std::min(kMaxRank, dim / 4), cols = rank + kOversample;
  const size_t samples = std::min(count, kSampleRows);
  // dim × samples, centred; rows spread evenly over the input (deterministic).
  Eigen::MatrixXf a(static_cast<Eigen::Index>(dim), static_cast<Eigen::Index>(samples));
  for (size_t s = 0; s < samples; ++s) {
    const float* x = rows + (s * count / samples) * dim;
    for (size_t i = 0; i < dim; ++i) a(Eigen::Index(i), Eigen::Index(s)) = x[i] - mean[i];
  }
  // Randomized range finder with two power iterations; orthonormalised in double, since the
  // bound needs a basis orthonormal to well below float precision.
  Eigen::MatrixXf omega(static_cast<Eigen::Index>(samples), static_cast<Eigen::Index>(cols));
  uint64_t state = seed ^ 0x5851F42D4C957F2Dull;
  for (Eigen::Index i = 0; i < omega.size(); ++i) omega.data()[i] = float(double(splitMix64(state) >> 11) * 0x1p-52 - 1);
  Eigen::MatrixXd q = (a * omega).cast<double>();
  for (int it = 0;; ++it) {
    q = Eigen::HouseholderQR<Eigen::MatrixXd>(q).householderQ() * Eigen::MatrixXd::Identity(q.rows(), q.cols());
    if (it == 2) break;
    const Eigen::MatrixXf qf = q.cast<float>();
    q = (a * (a.transpose() * qf)).cast<double>();
  }
  // Rayleigh–Ritz: the leading directions within the found range.
  const Eigen::MatrixXd b = (q.cast<float>().transpose() * a).cast<double>();  // cols × samples
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(b * b.transpose());
  const Eigen::MatrixXd top = eig.eigenvectors().rightCols(Eigen::Index(rank));  // ascending eigenvalues
  Eigen::MatrixXd basis = q * top;
  basis = Eigen::HouseholderQR<Eigen::MatrixXd>(basis).householderQ() *
          Eigen::MatrixXd::Identity(basis.rows(), basis.cols());  // re-orthonormalise after the product
  if (!basis.allFinite()) return p;  // degenerate input: no bound, the direct search still works
  p.basis = basis.cast<float>();
  return p;
}

ProjectedSet VqProjection::project(const float* rows, size_t count, const float* mean) const {
  const size_t d = rank();
  ProjectedSet s;
  s.z.resize(Eigen::Index(d), Eigen::Index(count));
  s.norm.resize(count);
  s.z_norm2.resize(count);
  s.error.resize(count);
  s.residual_low.resize(count);
  s.residual_high.resize(count);
  s.finite.resize(count);
  // ‖z − P̃y‖ ≤ √d (γ_dim + u) ‖y‖: the GEMM's worst-case error per component (Cauchy–Schwarz,
  // unit columns) plus the basis' rounding to float, with a little room for P's column norms.
  const double gamma = double(dim + 2) * kUnit / (1 - double(dim + 2) * kUnit);
  const double error_factor = std::sqrt(double(d)) * (gamma + kUnit) * 1.01 + 1e-12;
  Eigen::MatrixXf y(Eigen::Index(dim), 0);
  for (size_t first = 0; first < count; first += kProjectBlock) {
    const size_t n = std::min(kProjectBlock, count - first);
    y.resize(Eigen::Index(dim), Eigen::Index(n));
    for (size_t j = 0; j < n; ++j)
      for (size_t i = 0; i < dim; ++i) y.data()[j * dim + i] = rows[(first + j) * dim + i] - mean[i];
    s.z.middleCols(Eigen::Index(first), Eigen::Index(n)).noalias() = basis.transpose() * y;
    for (size_t j = 0; j < n; ++j) {
      const size_t v = first + j;
      double norm2 = 0, z2 = 0;
      for (size_t i = 0; i < dim; ++i) norm2 += double(y.data()[j * dim + i]) * y.data()[j * dim + i];
      for (size_t i = 0; i < d; ++i) z2 += double(s.z(Eigen::Index(i), Eigen::Index(v))) * s.z(Eigen::Index(i), Eigen::Index(v));
      const double norm = std::sqrt(norm2), e = error_factor * norm, z = std::sqrt(z2);
      s.norm[v] = norm;
      s.z_norm2[v] = z2;
      s.error[v] = e;
      // ‖Q̃y‖² = ‖y‖² − ‖P̃y‖², with ‖P̃y‖ within e of ‖z‖ (‖y‖² in double: 1e-15 relative).
      s.residual_low[v] = std::sqrt(std::max(0.0, norm2 * (1 - 1e-15) - (z + e) * (z + e)));
      const double z_low = std::max(0.0, z - e);
      s.residual_high[v] = std::sqrt(std::max(0.0, norm2 * (1 + 1e-15) - z_low * z_low));
      s.finite[v] = std::isfinite(norm2) && std::isfinite(z2) && std::isfinite(e);
    }
  }
  return s;
}

}  // namespace lfm
