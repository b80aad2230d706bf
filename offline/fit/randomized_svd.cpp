#include "offline/fit/randomized_svd.h"

#include <Eigen/QR>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <numbers>

#include "offline/capture/splitmix64.h"

namespace lfm {
namespace {

// Standard normal entries (Box–Muller): the range finder's error bounds assume a Gaussian test
// matrix.
Eigen::MatrixXf gaussianMatrix(Eigen::Index rows, Eigen::Index cols, uint64_t seed) {
  uint64_t state = seed;
  Eigen::MatrixXf m(rows, cols);
  float* data = m.data();
  const Eigen::Index size = m.size();
  for (Eigen::Index i = 0; i < size; i += 2) {
    const double u1 = (double(splitMix64(state) >> 11) + 1.0) * 0x1.0p-53;  // (0, 1]
    const double u2 = double(splitMix64(state) >> 11) * 0x1.0p-53;
    const double radius = std::sqrt(-2.0 * std::log(u1));
    data[i] = float(radius * std::cos(2.0 * std::numbers::pi * u2));
    if (i + 1 < size) data[i + 1] = float(radius * std::sin(2.0 * std::numbers::pi * u2));
  }
  return m;
}

// Orthonormal basis of the columns (Householder QR, thin Q); stays orthonormal even when the
// columns are dependent, which Gram–Schmidt would not.
Eigen::MatrixXf orthonormalBasis(const Eigen::MatrixXf& columns) {
  const Eigen::HouseholderQR<Eigen::MatrixXf> qr(columns);
  return qr.householderQ() * Eigen::MatrixXf::Identity(columns.rows(), columns.cols());
}

}  // namespace

TruncatedSvd randomizedSvd(const Eigen::MatrixXf& matrix, int rank, int oversample, int power_iterations,
                           uint64_t seed) {
  const Eigen::Index rows = matrix.rows(), cols = matrix.cols();
  const Eigen::Index smaller = std::min(rows, cols);
  const Eigen::Index k = std::clamp<Eigen::Index>(rank, 0, smaller);
  TruncatedSvd out;
  if (k == 0) {
    out.u.resize(rows, 0);
    out.singular.resize(0);
    out.v.resize(cols, 0);
    return out;
  }
  const Eigen::Index sketch = std::min<Eigen::Index>(k + std::max(oversample, 0), smaller);

  // Range finder with subspace (power) iterations, re-orthonormalised after every product so
  // that float rounding does not collapse the basis onto the top singular vector.
  Eigen::MatrixXf q = orthonormalBasis(matrix * gaussianMatrix(cols, sketch, seed));
  for (int i = 0; i < power_iterations; ++i) {
    const Eigen::MatrixXf z = orthonormalBasis(matrix.transpose() * q);
    q = orthonormalBasis(matrix * z);
  }
  const Eigen::MatrixXf projected = q.transpose() * matrix;  // sketch × cols
  const Eigen::JacobiSVD<Eigen::MatrixXf> svd(projected, Eigen::ComputeThinU | Eigen::ComputeThinV);
  out.u = q * svd.matrixU().leftCols(k);
  out.singular = svd.singularValues().head(k);
  out.v = svd.matrixV().leftCols(k);
  return out;
}

}  // namespace lfm
