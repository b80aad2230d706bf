#include "offline/fit/factor_pca.h"

#include <gtest/gtest.h>

#include <Eigen/QR>
#include <Eigen/SVD>
#include <cmath>
#include <cstring>
#include <random>
#include <vector>

#include "factor_test_matrices.h"

namespace lfm {
namespace {

using factor_testing::exactField;
using factor_testing::randomMatrix;
using factor_testing::randomViews;

using Eigen::MatrixXd;
using Eigen::MatrixXf;
using Eigen::VectorXd;

// "PCA error equals the optimum": the power iteration stops on a 1e-9 relative eigenvalue
// change and Float32 rounding of u, v adds ~1e-14 of a term's energy, both far inside 0.5 %; a
// wrong deflation, a lost mean or a missed eigenvector costs whole percents.
constexpr double kOptimalTolerance = 0.005;
// Absolute slack for errors that are themselves at the float noise floor: F's float entries carry
// up to 2⁻⁴⁸ ≈ 3.6e-15 of ‖F‖² of rounding and the factorisation drops terms below 1e-13 ‖F‖².
constexpr double kNoiseFloor = 1e-12;

// N² = V columns, column n is view n with weight 1: F = I exactly.
ViewInterpolation identityViews(int grid_resolution) {
  ViewInterpolation w;
  w.grid_resolution = grid_resolution;
  w.view_count = grid_resolution * grid_resolution;
  w.columns.resize(size_t(w.view_count));
  for (int n = 0; n < w.view_count; ++n) {
    w.columns[n].view = {n, 0, 0};
    w.columns[n].weight = {1.0f, 0.0f, 0.0f};
  }
  return w;
}

double optimalError(const MatrixXd& field, int k) {
  const MatrixXd centered = field.colwise() - field.rowwise().mean();
  const VectorXd s = Eigen::BDCSVD<MatrixXd>(centered).singularValues();
  double sum = 0;
  for (Eigen::Index i = k; i < s.size(); ++i) sum += s[i] * s[i];
  return sum;
}

// ‖F − base·1ᵀ − Σ_{j<k} u_j v_jᵀ‖² with the stored (rounded) factors, densely in double.
double denseError(const MatrixXd& field, const ChannelFactors& f, int k) {
  MatrixXd r = field.colwise() - f.base.cast<double>();
  for (int j = 0; j < k; ++j) r -= f.u[j].cast<double>() * f.v[j].cast<double>().transpose();
  return r.squaredNorm();
}

// Orthonormal columns, each orthogonal to the all-ones vector (so a matrix built on them has a
// zero mean column and its centred spectrum is exactly the one we chose).
MatrixXd orthonormalZeroMean(int rows, int cols, std::mt19937& rng, bool zero_mean) {
  std::normal_distribution<double> normal;
  MatrixXd y(rows, cols);
  for (Eigen::Index i = 0; i < y.size(); ++i) y.data()[i] = normal(rng);
  if (zero_mean) y.rowwise() -= y.colwise().mean();
  const Eigen::HouseholderQR<MatrixXd> qr(y);
  return qr.householderQ() * MatrixXd::Identity(rows, cols);
}

// I (M × V) = a mean profile + Σ σ_i a_i b_iᵀ with b_i ⊥ 1, so with identity views the centred
// singular values are σ up to float rounding of I.
MatrixXf withSpectrum(int rows, int views, const std::vector<double>& sigma, double mean, std::mt19937& rng) {
  const int r = int(sigma.size());
  const MatrixXd a = orthonormalZeroMean(rows, r, rng, false);
  const MatrixXd b = orthonormalZeroMean(views, r, rng, true);
  MatrixXd i = a * VectorXd::Map(sigma.data(), r).asDiagonal() * b.transpose();
  std::uniform_real_distribution<double> profile(0.5, 1.5);
  for (int row = 0; row < rows; ++row) i.row(row).array() += mean * profile(rng);
  return i.cast<float>();
}

PcaOptions options(int terms, MapPrecision precision = MapPrecision::Float32) {
  PcaOptions o;
  o.max_terms = terms;
  o.precision = precision;
  return o;
}

void expectOptimal(const MatrixXf& samples, const ViewInterpolation& w, int terms, const char* what) {
  const ChannelFactors f = factorPca(samples, w, options(terms));
  const MatrixXd field = exactField(samples, w);
  const double scale = field.squaredNorm();
  ASSERT_EQ(f.error_energy.size(), f.u.size() + 1) << what;
  for (size_t k = 0; k < f.error_energy.size(); ++k) {
    const double optimal = optimalError(field, int(k));
    EXPECT_NEAR(f.error_energy[k], optimal, kOptimalTolerance * optimal + kNoiseFloor * scale) << what << ", k = " << k;
  }
}

TEST(FactorPca, ErrorIsOptimalOnRandomMatrix) {
  std::mt19937 rng(11);
  expectOptimal(randomMatrix(60, 64, rng), identityViews(8), 3, "identity views");
  const ViewInterpolation w = randomViews(40, 16, rng);
  expectOptimal(randomMatrix(70, 40, rng), w, 3, "random sparse views");
}

TEST(FactorPca, ErrorIsOptimalOnLowRankPlusNoise) {
  std::mt19937 rng(12);
  const int rows = 120, views = 50;
  MatrixXf samples = withSpectrum(rows, views, {8.0, 4.0, 2.0, 1.0, 0.5}, 3.0, rng);
  samples += 0.01f * randomMatrix(rows, views, rng, -1.0f, 1.0f);
  expectOptimal(samples, randomViews(views, 16, rng), 3, "low rank + noise, sparse views");
  expectOptimal(samples.leftCols(49), identityViews(7), 3, "low rank + noise, identity views");
}

TEST(FactorPca, MeanDominatedResidualKeepsFullAccuracy) {
  // A residual ~1e5 times smaller than the mean in amplitude (1e10 in energy): products of the
  // uncentred I would keep only ~1e-6 of the residual's digits, so the reported errors would be
  // off by ~1e-4 relative; the centred form keeps them to ~1e-12.
  std::mt19937 rng(13);
  const MatrixXf samples = withSpectrum(80, 36, {3.0, 2.0, 1.0, 0.5, 0.25}, 1e4, rng);
  expectOptimal(samples, identityViews(6), 3, "identity views");
  const ViewInterpolation w = randomViews(36, 12, rng);
  expectOptimal(samples, w, 3, "random sparse views");
  const ChannelFactors f = factorPca(samples, w, options(3));
  const MatrixXd field = exactField(samples, w);
  for (size_t k = 0; k < f.error_energy.size(); ++k) {
    // The dense recomputation subtracts in double from exact products: ~1e-16 · 1e4 per entry
    // against residual entries of ~1e-2, i.e. ~1e-10 relative; 1e-7 leaves room for the
    // incremental updates.
    const double dense = denseError(field, f, int(k));
    EXPECT_NEAR(f.error_energy[k], dense, 1e-7 * dense) << "k = " << k;
  }
}

TEST(FactorPca, Float16ErrorNeverGrowsAndMatchesDenseRecomputation) {
  std::mt19937 rng(14);
  const int views = 30;
  MatrixXf samples = withSpectrum(90, views, {5.0, 2.0, 1.0, 0.5, 0.2}, 2.0, rng);
  samples += 0.02f * randomMatrix(90, views, rng, -1.0f, 1.0f);
  const ViewInterpolation w = randomViews(views, 16, rng);
  const ChannelFactors f = factorPca(samples, w, options(5, MapPrecision::Float16));
  const MatrixXd field = exactField(samples, w);
  ASSERT_EQ(f.u.size(), 5u);
  ASSERT_EQ(f.error_energy.size(), 6u);
  for (size_t k = 0; k < f.error_energy.size(); ++k) {
    if (k > 0) {
      EXPECT_LT(f.error_energy[k], f.error_energy[k - 1]) << "k = " << k;
    }
    // Both sides are double: the structured update loses ~1e-16 · E₀/E_k to cancellation, and
    // Float16 keeps E_k ≥ ~1e-7 E₀, so 1e-7 relative is tight yet safe.
    const double dense = denseError(field, f, int(k));
    EXPECT_NEAR(f.error_energy[k], dense, 1e-7 * dense) << "k = " << k;
  }
  // Float16 rounding costs ~2⁻²² of each stored term's energy; the terms stay within 2 % of the
  // optimum (the residual here is mostly noise, so the excess is a sizeable share of it).
  for (size_t k = 1; k < f.error_energy.size(); ++k) {
    const double optimal = optimalError(field, int(k));
    EXPECT_LT(f.error_energy[k], optimal * 1.02 + 1e-6 * field.squaredNorm()) << "k = " << k;
  }
}

TEST(FactorPca, AllZeroMatrixGivesNoTerms) {
  std::mt19937 rng(15);
  const ChannelFactors f = factorPca(MatrixXf::Zero(30, 12), randomViews(12, 8, rng), options(3));
  EXPECT_EQ(f.base.size(), 30);
  EXPECT_TRUE(f.base.isZero(0.0f));
  EXPECT_TRUE(f.u.empty());
  EXPECT_TRUE(f.v.empty());
  ASSERT_EQ(f.error_energy.size(), 1u);
  EXPECT_EQ(f.error_energy[0], 0.0);
}

TEST(FactorPca, ConstantMatrixIsCapturedByTheMean) {
  std::mt19937 rng(16);
  const MatrixXf samples = MatrixXf::Constant(25, 16, 0.75f);  // exact in Float16 as well
  for (MapPrecision precision : {MapPrecision::Float32, MapPrecision::Float16}) {
    const ChannelFactors exact = factorPca(samples, identityViews(4), options(3, precision));
    EXPECT_TRUE(exact.u.empty());
    EXPECT_TRUE((exact.base.array() == 0.75f).all());
    ASSERT_EQ(exact.error_energy.size(), 1u);
    EXPECT_EQ(exact.error_energy[0], 0.0);
    // Float weight sums differ from 1 by a few ulp, so F is constant only to ~1e-7: still no term.
    const ChannelFactors mixed = factorPca(samples, randomViews(16, 8, rng), options(3, precision));
    EXPECT_TRUE(mixed.u.empty());
    EXPECT_TRUE(mixed.base.isApproxToConstant(0.75f, 1e-6f));
    EXPECT_LT(mixed.error_energy[0], 1e-12 * 0.75 * 0.75 * 25 * 64);
  }
}

TEST(FactorPca, RankBelowTermCountStopsEarlyAndReconstructs) {
  std::mt19937 rng(17);
  const MatrixXf samples = withSpectrum(40, 20, {3.0, 1.0}, 1.0, rng);
  const ViewInterpolation w = randomViews(20, 8, rng);
  const ChannelFactors f = factorPca(samples, w, options(4));
  const MatrixXd field = exactField(samples, w);
  EXPECT_EQ(f.u.size(), 2u);
  ASSERT_EQ(f.error_energy.size(), f.u.size() + 1);
  // Exact up to Float32 rounding of the stored factors (~1e-14 of ‖F‖²).
  EXPECT_LT(f.error_energy.back(), kNoiseFloor * field.squaredNorm());
  EXPECT_LT(denseError(field, f, int(f.u.size())), kNoiseFloor * field.squaredNorm());
}

TEST(FactorPca, RepeatedSingularValuesStillGiveOptimalError) {
  std::mt19937 rng(18);
  // The second singular value is threefold: any vector of that eigenspace is an optimal term.
  const MatrixXf samples = withSpectrum(50, 36, {2.0, 1.0, 1.0, 1.0, 0.5, 0.25}, 1.0, rng);
  expectOptimal(samples, identityViews(6), 3, "threefold 1.0");
  expectOptimal(samples, randomViews(36, 10, rng), 4, "threefold 1.0, sparse views");
}

TEST(FactorPca, NearlyRepeatedSingularValuesStillGiveOptimalError) {
  std::mt19937 rng(19);
  // Power iteration cannot separate 1 and 1 − 1e-6, but it need not: the error is what counts.
  const MatrixXf samples = withSpectrum(50, 36, {1.0, 1.0 - 1e-6, 0.5, 0.3, 0.1}, 1.0, rng);
  expectOptimal(samples, identityViews(6), 1, "one term");
  expectOptimal(samples, identityViews(6), 3, "three terms");
}

TEST(FactorPca, SingularValuesSpanningTwelveDecades) {
  std::mt19937 rng(20);
  std::vector<double> sigma;
  for (int i = 0; i <= 12; ++i) sigma.push_back(std::pow(10.0, -i));
  const MatrixXf samples = withSpectrum(40, 25, sigma, 0.5, rng);
  for (int terms : {3, 8}) {
    const ChannelFactors f = factorPca(samples, identityViews(5), options(terms));
    for (const Eigen::VectorXf& u : f.u) EXPECT_TRUE(u.allFinite());
    for (const Eigen::VectorXf& v : f.v) EXPECT_TRUE(v.allFinite());
    // Below σ ≈ 3e-7 (σ² < 1e-13 ‖F‖²) the float matrix itself holds nothing but rounding, so
    // terms stop there: optimal within 0.5 % or the noise floor, whichever is larger.
    expectOptimal(samples, identityViews(5), terms, "twelve decades");
  }
}

TEST(FactorPca, HdrValuesUpTo1e4) {
  std::mt19937 rng(21);
  MatrixXf samples = randomMatrix(60, 30, rng, 0.0f, 10.0f);
  samples.row(7).array() += 1e4f;  // a highlight row
  samples(3, 5) = 1e4f;            // and a single bright sample
  const ViewInterpolation w = randomViews(30, 12, rng);
  expectOptimal(samples, w, 3, "Float32");
  const ChannelFactors f = factorPca(samples, w, options(3, MapPrecision::Float16));
  const MatrixXd field = exactField(samples, w);
  ASSERT_FALSE(f.u.empty());
  for (size_t k = 0; k < f.u.size(); ++k) {
    EXPECT_TRUE(f.u[k].allFinite() && f.v[k].allFinite());
    EXPECT_LE(f.u[k].cwiseAbs().maxCoeff(), 65504.0f);  // representable, not saturated
    EXPECT_LT(f.error_energy[k + 1], f.error_energy[k]);
    const double dense = denseError(field, f, int(k + 1));
    EXPECT_NEAR(f.error_energy[k + 1], dense, 1e-7 * dense);
  }
}

TEST(FactorPca, SingleViewLeavesNothingBeyondTheMean) {
  std::mt19937 rng(22);
  const MatrixXf samples = randomMatrix(30, 1, rng);
  // Every grid column is the one view (weights split over repeated slots of view 0).
  ViewInterpolation w = randomViews(1, 8, rng);
  const ChannelFactors f = factorPca(samples, w, options(3));
  const MatrixXd field = exactField(samples, w);
  EXPECT_TRUE(f.u.empty());
  EXPECT_LT(f.error_energy[0], kNoiseFloor * field.squaredNorm());
  EXPECT_TRUE(f.base.isApprox(samples.col(0), 1e-6f));
  const ChannelFactors one = factorPca(samples, identityViews(1), options(3));
  EXPECT_TRUE(one.u.empty());
  EXPECT_EQ(one.error_energy[0], 0.0);
}

TEST(FactorPca, TwoViewsNeedOneTerm) {
  std::mt19937 rng(23);
  // Every column is a convex mix of two views, so F − mean·1ᵀ has rank 1.
  const MatrixXf samples = randomMatrix(30, 2, rng);
  const ViewInterpolation w = randomViews(2, 8, rng);
  const ChannelFactors f = factorPca(samples, w, options(3));
  const MatrixXd field = exactField(samples, w);
  EXPECT_EQ(f.u.size(), 1u);
  EXPECT_LT(f.error_energy.back(), kNoiseFloor * field.squaredNorm());
  EXPECT_LT(denseError(field, f, int(f.u.size())), kNoiseFloor * field.squaredNorm());
}

TEST(FactorPca, SingleRowNeedsOneTerm) {
  std::mt19937 rng(24);
  const MatrixXf samples = randomMatrix(1, 20, rng);
  const ViewInterpolation w = randomViews(20, 8, rng);
  const ChannelFactors f = factorPca(samples, w, options(3));
  const MatrixXd field = exactField(samples, w);
  ASSERT_EQ(f.u.size(), 1u);
  EXPECT_EQ(f.u[0].size(), 1);
  EXPECT_GT(f.u[0][0], 0.0f);  // sign rule on a one-entry u
  EXPECT_LT(f.error_energy.back(), kNoiseFloor * field.squaredNorm());
  EXPECT_NEAR(f.error_energy[0], optimalError(field, 0), 1e-9 * field.squaredNorm());
}

TEST(FactorPca, EmptyInputsGiveValidFactors) {
  std::mt19937 rng(25);
  const ChannelFactors no_rows = factorPca(MatrixXf(0, 10), randomViews(10, 8, rng), options(3));
  EXPECT_EQ(no_rows.base.size(), 0);
  EXPECT_TRUE(no_rows.u.empty());
  EXPECT_EQ(no_rows.error_energy, std::vector<double>{0.0});
  ViewInterpolation unseen;  // V = 0: every grid column has no view and zero weights
  unseen.grid_resolution = 8;
  unseen.columns.resize(64);
  const ChannelFactors no_views = factorPca(MatrixXf(12, 0), unseen, options(3));
  EXPECT_EQ(no_views.base.size(), 12);
  EXPECT_TRUE(no_views.base.isZero(0.0f));
  EXPECT_TRUE(no_views.u.empty());
  EXPECT_EQ(no_views.error_energy, std::vector<double>{0.0});
}

bool bitIdentical(const Eigen::VectorXf& a, const Eigen::VectorXf& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), sizeof(float) * size_t(a.size())) == 0;
}

TEST(FactorPca, SameSeedGivesBitIdenticalFactors) {
  std::mt19937 rng(26);
  const MatrixXf samples = randomMatrix(50, 30, rng);
  const ViewInterpolation w = randomViews(30, 12, rng);
  PcaOptions o = options(3, MapPrecision::Float16);
  o.seed = 1234;
  const ChannelFactors a = factorPca(samples, w, o);
  const ChannelFactors b = factorPca(samples, w, o);
  ASSERT_EQ(a.u.size(), b.u.size());
  EXPECT_TRUE(bitIdentical(a.base, b.base));
  for (size_t k = 0; k < a.u.size(); ++k) {
    EXPECT_TRUE(bitIdentical(a.u[k], b.u[k])) << k;
    EXPECT_TRUE(bitIdentical(a.v[k], b.v[k])) << k;
  }
  EXPECT_EQ(a.error_energy, b.error_energy);
  // Another seed is another start vector: different bits maybe, the same error to tolerance.
  o.seed = 99;
  const ChannelFactors c = factorPca(samples, w, o);
  ASSERT_EQ(c.error_energy.size(), a.error_energy.size());
  for (size_t k = 0; k < a.error_energy.size(); ++k) {
    EXPECT_NEAR(c.error_energy[k], a.error_energy[k], kOptimalTolerance * a.error_energy[k]);
  }
}

TEST(FactorPca, SignRuleAndAlphaSplitHold) {
  std::mt19937 rng(27);
  for (int trial = 0; trial < 4; ++trial) {
    const MatrixXf samples = randomMatrix(40, 25, rng, -1.0f, 1.0f);
    const ViewInterpolation w = randomViews(25, 10, rng);
    for (MapPrecision precision : {MapPrecision::Float32, MapPrecision::Float16}) {
      const ChannelFactors f = factorPca(samples, w, options(3, precision));
      ASSERT_EQ(f.u.size(), 3u);
      for (size_t k = 0; k < f.u.size(); ++k) {
        const Eigen::VectorXf& u = f.u[k];
        Eigen::Index first = 0;
        for (Eigen::Index i = 1; i < u.size(); ++i) {
          if (std::abs(u[i]) > std::abs(u[first])) first = i;
        }
        EXPECT_GT(u[first], 0.0f) << "term " << k;
        // Equal largest magnitudes, up to the rounding of each (2⁻¹¹ relative in Float16).
        EXPECT_NEAR(u.cwiseAbs().maxCoeff(), f.v[k].cwiseAbs().maxCoeff(), 2e-3f * u.cwiseAbs().maxCoeff());
      }
    }
  }
}

TEST(FactorPca, SignRuleBreaksTiesTowardsTheLowestIndex) {
  // Column-symmetric rank-1 residual whose u has two entries of equal magnitude and opposite
  // sign: rows 0 and 1 are mirror images, so the rule must make row 0 positive.
  std::mt19937 rng(28);
  const Eigen::VectorXf profile = randomMatrix(1, 16, rng, -1.0f, 1.0f).row(0).transpose();
  MatrixXf samples(3, 16);
  samples.row(0) = profile.transpose();
  samples.row(1) = -profile.transpose();
  samples.row(2).setZero();
  const ChannelFactors f = factorPca(samples, identityViews(4), options(1, MapPrecision::Float16));
  ASSERT_EQ(f.u.size(), 1u);
  EXPECT_EQ(std::abs(f.u[0][0]), std::abs(f.u[0][1]));
  EXPECT_GT(f.u[0][0], 0.0f);
  EXPECT_LT(f.u[0][1], 0.0f);
}

}  // namespace
}  // namespace lfm
