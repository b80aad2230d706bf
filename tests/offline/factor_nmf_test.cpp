#include "offline/fit/factor_nmf.h"

#include <gtest/gtest.h>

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

// ‖F − base·1ᵀ − Σ u_k v_kᵀ‖² with the stored factors, densely in double.
double denseError(const MatrixXd& field, const ChannelFactors& f) {
  MatrixXd r = field.colwise() - f.base.cast<double>();
  for (size_t k = 0; k < f.u.size(); ++k) r -= f.u[k].cast<double>() * f.v[k].cast<double>().transpose();
  return r.squaredNorm();
}

NmfOptions options(int terms, MapPrecision precision = MapPrecision::Float32) {
  NmfOptions o;
  o.terms = terms;
  o.precision = precision;
  return o;
}

void expectNonNegativeAndFinite(const ChannelFactors& f, const char* what) {
  EXPECT_TRUE(f.base.allFinite()) << what;
  ASSERT_EQ(f.u.size(), f.v.size()) << what;
  for (size_t k = 0; k < f.u.size(); ++k) {
    EXPECT_TRUE(f.u[k].allFinite() && f.v[k].allFinite()) << what << ", term " << k;
    EXPECT_GE(f.u[k].minCoeff(), 0.0f) << what << ", term " << k;
    EXPECT_GE(f.v[k].minCoeff(), 0.0f) << what << ", term " << k;
  }
  ASSERT_EQ(f.error_energy.size(), 2u) << what;
  EXPECT_TRUE(std::isfinite(f.error_energy[0]) && std::isfinite(f.error_energy[1])) << what;
}

TEST(FactorNmf, ObjectiveNeverIncreases) {
  std::mt19937 rng(31);
  const int views = 30;
  const MatrixXf samples = randomMatrix(60, views, rng, 0.0f, 2.0f);
  const ViewInterpolation w = randomViews(views, 12, rng);
  NmfOptions o = options(3);
  o.max_iterations = 400;
  o.tolerance = 0;
  const ChannelFactors f = factorNmf(samples, w, o);
  const std::vector<double>& history = lastNmfObjectiveHistory();
  ASSERT_EQ(history.size(), 400u);
  // Each update is a majorise–minimise step, so in exact arithmetic the objective cannot grow.
  // It is evaluated as ‖F'‖² − 2 tr(…) + tr(…), whose rounding is ~1e-16 of ‖F'‖² per term
  // (~1e-14 of the objective here); 1e-6 relative is the float slack the issue allows and is
  // still 1000× below the per-iteration decreases early on.
  for (size_t i = 1; i < history.size(); ++i) {
    EXPECT_LE(history[i], history[i - 1] * (1 + 1e-6)) << "iteration " << i;
  }
  EXPECT_LT(history.back(), 0.9 * history.front());                       // and it did descend
  EXPECT_NEAR(f.error_energy[1], history.back(), 1e-3 * history.back());  // Float32 rounding only
}

TEST(FactorNmf, StaysFiniteAndNonNegativeOverTenThousandIterations) {
  std::mt19937 rng(32);
  const int rows = 12, views = 9;
  const ViewInterpolation w = randomViews(views, 6, rng);
  MatrixXf rank_one = randomMatrix(rows, 1, rng, 0.1f, 1.0f) * randomMatrix(1, views, rng, 0.1f, 1.0f);
  MatrixXf spiky = randomMatrix(rows, views, rng, 0.0f, 1.0f);
  spiky(4, 2) = 1e6f;
  MatrixXf holes = rank_one;  // whole rows and views at the minimum: F' has zero rows and columns
  holes.row(3).setZero();
  holes.col(5).setZero();
  const std::vector<std::pair<const char*, MatrixXf>> blocks = {{"zero", MatrixXf::Zero(rows, views)},
                                                                {"constant", MatrixXf::Constant(rows, views, 2.5f)},
                                                                {"rank one", rank_one},
                                                                {"spiky", spiky},
                                                                {"zero rows and columns", holes}};
  for (const auto& [name, samples] : blocks) {
    for (MapPrecision precision : {MapPrecision::Float32, MapPrecision::Float16}) {
      NmfOptions o = options(3, precision);
      o.max_iterations = 10000;
      o.tolerance = 0;
      const ChannelFactors f = factorNmf(samples, w, o);
      expectNonNegativeAndFinite(f, name);
      for (double value : lastNmfObjectiveHistory()) ASSERT_TRUE(std::isfinite(value)) << name;
      EXPECT_LE(f.error_energy[1], f.error_energy[0] * (1 + 1e-6) + 1e-30) << name;
    }
  }
}

TEST(FactorNmf, ZeroAndConstantMatricesGiveNoTerms) {
  std::mt19937 rng(33);
  const ViewInterpolation w = randomViews(10, 8, rng);
  for (float value : {0.0f, 0.75f}) {
    const ChannelFactors f = factorNmf(MatrixXf::Constant(20, 10, value), w, options(3));
    EXPECT_TRUE(f.u.empty()) << value;
    EXPECT_TRUE(f.v.empty()) << value;
    // Float weight sums are 1 only within a few ulp, so "constant" F varies by ~1e-7 · value.
    EXPECT_TRUE(f.base.isApproxToConstant(value, 1e-6f) || value == 0.0f) << value;
    EXPECT_LE(f.error_energy[0], 1e-12 * value * value * 20 * 64) << value;
    EXPECT_EQ(f.error_energy[0], f.error_energy[1]) << value;
  }
}

TEST(FactorNmf, RecoversRankOneMatrix) {
  std::mt19937 rng(34);
  const ViewInterpolation w = randomViews(20, 10, rng);
  const MatrixXf samples = randomMatrix(40, 1, rng, 0.2f, 1.0f) * randomMatrix(1, 20, rng, 0.2f, 1.0f);
  NmfOptions o = options(1);
  o.max_iterations = 2000;
  o.tolerance = 1e-12;
  const ChannelFactors f = factorNmf(samples, w, o);
  ASSERT_EQ(f.u.size(), 1u);
  // F − row minimum is still rank 1 (a · (bᵀW − min)) and non-negative, so one term fits it
  // up to Float32 rounding of the factors (~1e-14) and the iteration's residual convergence.
  EXPECT_LT(f.error_energy[1], 1e-8 * f.error_energy[0]);
  EXPECT_LT(denseError(exactField(samples, w), f), 1e-8 * f.error_energy[0]);
}

TEST(FactorNmf, ErrorEnergyMatchesDenseRecomputation) {
  std::mt19937 rng(35);
  const int views = 40;
  const MatrixXf samples = randomMatrix(50, views, rng, 0.0f, 3.0f);
  const ViewInterpolation w = randomViews(views, 16, rng);
  const MatrixXd field = exactField(samples, w);
  for (MapPrecision precision : {MapPrecision::Float32, MapPrecision::Float16}) {
    const ChannelFactors f = factorNmf(samples, w, options(3, precision));
    ASSERT_EQ(f.u.size(), 3u);
    // Both sides in double; the structured form cancels ~1e-16 of ‖F'‖² against an error that
    // is a sizeable fraction of it here, so 1e-10 relative is tight and safe.
    const double base_only = (field.colwise() - f.base.cast<double>()).squaredNorm();
    EXPECT_NEAR(f.error_energy[0], base_only, 1e-10 * base_only);
    const double dense = denseError(field, f);
    EXPECT_NEAR(f.error_energy[1], dense, 1e-10 * dense);
    EXPECT_LT(f.error_energy[1], f.error_energy[0]);
  }
}

TEST(FactorNmf, BaseIsBelowEveryEntryOfItsRow) {
  std::mt19937 rng(36);
  const int views = 25;
  for (MapPrecision precision : {MapPrecision::Float32, MapPrecision::Float16}) {
    for (int trial = 0; trial < 3; ++trial) {
      const MatrixXf samples = randomMatrix(80, views, rng, 0.3f, 7.0f);
      const ViewInterpolation w = randomViews(views, 10, rng);
      const MatrixXd field = exactField(samples, w);
      const ChannelFactors f = factorNmf(samples, w, options(2, precision));
      const VectorXd minimum = field.rowwise().minCoeff();
      // Largest stored value ≤ the minimum: below it, and within one step of the precision
      // (≤ 2⁻¹⁰ relative in Float16, 2⁻²³ in Float32) so the diffuse layer stays as large as it can.
      const double step = precision == MapPrecision::Float16 ? 0x1.0p-10 : 0x1.0p-23;
      for (Eigen::Index i = 0; i < minimum.size(); ++i) {
        ASSERT_LE(double(f.base[i]), minimum[i]) << "row " << i;
        ASSERT_GE(double(f.base[i]), minimum[i] * (1 - step)) << "row " << i;
      }
      expectNonNegativeAndFinite(f, "random");
    }
  }
}

TEST(FactorNmf, BaseRoundsDownToTheNextStoredValue) {
  // One view with weight exactly 1, so F = I and the minima are known exactly.
  ViewInterpolation w;
  w.view_count = 1;
  w.grid_resolution = 2;
  w.columns.assign(4, ViewWeights{{0, 0, 0}, {1.0f, 0.0f, 0.0f}});
  MatrixXf samples(4, 1);
  samples << 1.9999f, 2.0009f, 0.0f, -1e-9f;
  const ChannelFactors f = factorNmf(samples, w, options(1, MapPrecision::Float16));
  EXPECT_EQ(f.base[0], 2.0f - 0x1.0p-10f);  // nearest would be 2.0 > 1.9999: one step below, across the binade
  EXPECT_EQ(f.base[1], 2.0f);               // nearest is already ≤ the minimum
  EXPECT_EQ(f.base[2], 0.0f);
  EXPECT_EQ(f.base[3], -0x1.0p-24f);  // below −0: the smallest negative subnormal
}

TEST(FactorNmf, TermsAreOrderedByEnergyAndBalanced) {
  std::mt19937 rng(37);
  const int views = 30;
  MatrixXf samples = 0.1f * randomMatrix(60, views, rng);
  samples += 5.0f * randomMatrix(60, 1, rng) * randomMatrix(1, views, rng);
  samples += 1.0f * randomMatrix(60, 1, rng) * randomMatrix(1, views, rng);
  for (MapPrecision precision : {MapPrecision::Float32, MapPrecision::Float16}) {
    const ChannelFactors f = factorNmf(samples, randomViews(views, 12, rng), options(3, precision));
    ASSERT_EQ(f.u.size(), 3u);
    for (size_t k = 0; k < f.u.size(); ++k) {
      const double energy = double(f.u[k].norm()) * f.v[k].norm();
      if (k > 0) {
        // Ordered before rounding; rounding moves each energy by ~2⁻¹¹ at most.
        EXPECT_LE(energy, double(f.u[k - 1].norm()) * f.v[k - 1].norm() * (1 + 1e-3)) << k;
      }
      // Equal largest entries, up to the rounding of each (2⁻¹¹ relative in Float16).
      EXPECT_NEAR(f.u[k].maxCoeff(), f.v[k].maxCoeff(), 2e-3f * f.u[k].maxCoeff()) << k;
    }
  }
}

TEST(FactorNmf, SameSeedGivesBitIdenticalFactors) {
  std::mt19937 rng(38);
  const MatrixXf samples = randomMatrix(30, 20, rng);
  const ViewInterpolation w = randomViews(20, 8, rng);
  const ChannelFactors a = factorNmf(samples, w, options(3, MapPrecision::Float16));
  const std::vector<double> history = lastNmfObjectiveHistory();
  const ChannelFactors b = factorNmf(samples, w, options(3, MapPrecision::Float16));
  ASSERT_EQ(a.u.size(), b.u.size());
  for (size_t k = 0; k < a.u.size(); ++k) {
    EXPECT_EQ(std::memcmp(a.u[k].data(), b.u[k].data(), sizeof(float) * size_t(a.u[k].size())), 0);
    EXPECT_EQ(std::memcmp(a.v[k].data(), b.v[k].data(), sizeof(float) * size_t(a.v[k].size())), 0);
  }
  EXPECT_EQ(a.error_energy, b.error_energy);
  EXPECT_EQ(history, lastNmfObjectiveHistory());
}

TEST(FactorNmf, LowRankMatrixFitsInTenTimesFewerIterations) {
  // F = (A Bᵀ)·W with A, B non-negative rank 2: F − base·1ᵀ has rank ≤ 3 and is non-negative, so
  // three terms can fit it. Measured on this matrix: multiplicative updates left 4.4e-5 of ‖F'‖²
  // after 500 iterations (1.4e-4 after 50); HALS's exact column minimisations leave 4.0e-5 after
  // 50. The bound sits between, so the test fails if convergence falls back to MU's pace.
  std::mt19937 rng(40);
  const int views = 40;
  const MatrixXf samples = randomMatrix(80, 2, rng, 0.1f, 1.0f) * randomMatrix(2, views, rng, 0.1f, 1.0f);
  const ViewInterpolation w = randomViews(views, 16, rng);
  NmfOptions o = options(3);
  o.max_iterations = 50;
  o.tolerance = 0;
  const ChannelFactors f = factorNmf(samples, w, o);
  ASSERT_EQ(f.u.size(), 3u);
  EXPECT_LT(f.error_energy[1], 5e-5 * f.error_energy[0]);
}

TEST(FactorNmf, EmptyInputsGiveValidFactors) {
  std::mt19937 rng(39);
  const ChannelFactors f = factorNmf(MatrixXf(0, 10), randomViews(10, 8, rng), options(3));
  EXPECT_EQ(f.base.size(), 0);
  EXPECT_TRUE(f.u.empty());
  EXPECT_EQ(f.error_energy, (std::vector<double>{0.0, 0.0}));
  EXPECT_TRUE(lastNmfObjectiveHistory().empty());
}

}  // namespace
}  // namespace lfm
