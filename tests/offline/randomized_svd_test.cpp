#include "offline/fit/randomized_svd.h"

#include <gtest/gtest.h>

#include <Eigen/QR>
#include <Eigen/SVD>
#include <cmath>
#include <random>

namespace lfm {
namespace {

using Eigen::MatrixXd;
using Eigen::MatrixXf;

MatrixXd orthonormalColumns(int rows, int cols, std::mt19937& rng) {
  std::normal_distribution<double> normal;
  MatrixXd y(rows, cols);
  for (Eigen::Index i = 0; i < y.size(); ++i) y.data()[i] = normal(rng);
  const Eigen::HouseholderQR<MatrixXd> qr(y);
  return qr.householderQ() * MatrixXd::Identity(rows, cols);
}

// σ_i = 2⁻ⁱ: the range finder with two power iterations resolves the top singular values to
// (σ_{k+p+1}/σ_k)^{2q+1} ≈ 2⁻²⁵ relative, so float rounding (~1e-6) dominates.
MatrixXf fastDecaying(int rows, int cols, std::mt19937& rng) {
  const int r = std::min(rows, cols);
  Eigen::VectorXd sigma(r);
  for (int i = 0; i < r; ++i) sigma[i] = std::pow(0.5, i);
  return (orthonormalColumns(rows, r, rng) * sigma.asDiagonal() * orthonormalColumns(cols, r, rng).transpose())
      .cast<float>();
}

TEST(RandomizedSvd, SingularValuesMatchJacobiOnFastDecayingSpectrum) {
  std::mt19937 rng(41);
  for (const auto& [rows, cols] : {std::pair{80, 200}, std::pair{150, 60}}) {
    const MatrixXf a = fastDecaying(rows, cols, rng);
    const TruncatedSvd svd = randomizedSvd(a, 5);
    const Eigen::VectorXf exact = Eigen::JacobiSVD<MatrixXf>(a).singularValues();
    ASSERT_EQ(svd.singular.size(), 5);
    ASSERT_EQ(svd.u.rows(), rows);
    ASSERT_EQ(svd.v.rows(), cols);
    for (int i = 0; i < 5; ++i) {
      EXPECT_NEAR(svd.singular[i], exact[i], 1e-3f * exact[i]) << i;  // the tolerance
      if (i > 0) {
        EXPECT_LE(svd.singular[i], svd.singular[i - 1]);
      }
      // And the vectors are singular vectors: A v = σ u.
      EXPECT_LT((a * svd.v.col(i) - svd.singular[i] * svd.u.col(i)).norm(), 1e-3f * exact[0]) << i;
    }
  }
}

TEST(RandomizedSvd, ColumnsAreOrthonormal) {
  std::mt19937 rng(42);
  std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
  MatrixXf a(70, 130);
  for (Eigen::Index i = 0; i < a.size(); ++i) a.data()[i] = unit(rng);  // flat spectrum, worst case
  const TruncatedSvd svd = randomizedSvd(a, 6);
  // Householder QR and Jacobi rotations keep float orthonormality to a few ulp · dimension.
  EXPECT_TRUE((svd.u.transpose() * svd.u).isIdentity(1e-5f));
  EXPECT_TRUE((svd.v.transpose() * svd.v).isIdentity(1e-5f));
}

TEST(RandomizedSvd, DegenerateRanksAndMatrices) {
  std::mt19937 rng(43);
  const MatrixXf a = fastDecaying(6, 9, rng);
  const TruncatedSvd none = randomizedSvd(a, 0);
  EXPECT_EQ(none.singular.size(), 0);
  EXPECT_EQ(none.u.rows(), 6);
  EXPECT_EQ(none.v.rows(), 9);
  const TruncatedSvd all = randomizedSvd(a, 20);  // clamped to min(M, N)
  ASSERT_EQ(all.singular.size(), 6);
  EXPECT_TRUE((all.u * all.singular.asDiagonal() * all.v.transpose()).isApprox(a, 1e-5f));
  const TruncatedSvd zero = randomizedSvd(MatrixXf::Zero(10, 12), 3);
  ASSERT_EQ(zero.singular.size(), 3);
  EXPECT_TRUE(zero.singular.isZero(0.0f));
  EXPECT_TRUE(zero.u.allFinite() && zero.v.allFinite());
  EXPECT_TRUE((zero.u.transpose() * zero.u).isIdentity(1e-6f));
}

TEST(RandomizedSvd, SameSeedGivesSameResult) {
  std::mt19937 rng(44);
  const MatrixXf a = fastDecaying(40, 50, rng);
  const TruncatedSvd x = randomizedSvd(a, 4, 5, 2, 7);
  const TruncatedSvd y = randomizedSvd(a, 4, 5, 2, 7);
  EXPECT_EQ(x.singular, y.singular);
  EXPECT_EQ(x.u, y.u);
  EXPECT_EQ(x.v, y.v);
}

}  // namespace
}  // namespace lfm
