#include "offline/fit/factor_pca.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <vector>

#include "lfmformat/check.h"
#include "offline/capture/splitmix64.h"
#include "offline/fit/map_precision.h"

namespace lfm {
namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

// A term (or a whole residual) below this fraction of ‖F‖² is numerical noise, not signal: F's
// float entries alone carry rounding energy of up to 2⁻⁴⁸ ≈ 3.6e-15 ‖F‖², and so does rounding
// the mean to Float32. The margin keeps exactly rank-deficient inputs from growing noise terms.
constexpr double kNegligibleEnergy = 1e-13;
// Lanczos basis size before an explicit restart from the current Ritz vector: long enough for
// Chebyshev-like convergence on small gaps, short enough that reorthogonalisation stays cheap.
constexpr int kMaxKrylovBasis = 24;
// β below this fraction of the Ritz value means the Krylov space is invariant (exact low rank).
constexpr double kBreakdown = 1e-13;

// Uniform in [-1, 1): any direction works for a Krylov start as long as it is seeded, because
// the chance of being orthogonal to the top eigenvector is zero.
VectorXd seededStart(int size, uint64_t seed, int term) {
  uint64_t state = seed ^ (0xD1B54A32D192ED03ull * uint64_t(term + 1));
  VectorXd x(size);
  for (int i = 0; i < size; ++i) x[i] = double(splitMix64(state) >> 11) * 0x1.0p-52 - 1.0;
  const double norm = x.norm();
  if (norm > 0)
    x /= norm;
  else
    x.setConstant(1.0 / std::sqrt(double(size)));
  return x;
}

// The upper triangle (a ≤ b) of W Wᵀ, V × V: only views that share a grid column interact, so it
// has a few entries per view.
struct ViewGram {
  std::vector<int> a, b;
  std::vector<double> value;
};

ViewGram viewGram(const ViewInterpolation& interpolation, int view_count) {
  MatrixXd dense = MatrixXd::Zero(view_count, view_count);
  for (const ViewWeights& column : interpolation.columns) {
    for (int k = 0; k < 3; ++k) {
      if (column.weight[k] == 0.0f) continue;
      for (int l = 0; l < 3; ++l) {
        if (column.weight[l] == 0.0f) continue;
        const int va = column.view[k], vb = column.view[l];
        if (va <= vb) dense(va, vb) += double(column.weight[k]) * double(column.weight[l]);
      }
    }
  }
  ViewGram gram;
  for (int b = 0; b < view_count; ++b) {
    for (int a = 0; a <= b; ++a) {
      if (dense(a, b) == 0.0) continue;
      gram.a.push_back(a);
      gram.b.push_back(b);
      gram.value.push_back(dense(a, b));
    }
  }
  return gram;
}

// The residual R = F − base·1ᵀ − Σ u_k v_kᵀ kept in factored form R = A·B, in double:
//   A = [Î | m | d | u_1 … u_p]          (M × r),  Î = I − m·1ᵀ, m = exact mean, d = m − base
//   B = [W ; (s − 1)ᵀ ; 1ᵀ ; −v_1ᵀ … ]    (r × N²), s = W's column sums (1 up to float rounding)
// so A·B = I·W − base·1ᵀ − Σ u vᵀ exactly. Centring I removes the mean before any product: with
// the mean 1e3–1e4 times the residual, I·Wᵀ·W·Iᵀ would lose 6–8 digits to cancellation.
// W is never expanded; the rows after it ("border rows", p + 2 of them) are dense N²-vectors.
struct FactoredResidual {
  int view_count = 0;
  const ViewInterpolation* interpolation = nullptr;
  ViewGram view_gram;    // W Wᵀ
  MatrixXd left;         // A
  MatrixXd border;       // N² × (p + 2): the border rows of B, one per column
  MatrixXd gram_border;  // r × (p + 2): B · border, i.e. the columns of B Bᵀ for the border rows
  double energy = 0;     // ‖R‖²_F
};

int rankOf(const FactoredResidual& r) { return int(r.left.cols()); }

// B·y for y in R^{N²}.
VectorXd rightTimes(const FactoredResidual& r, const VectorXd& y) {
  VectorXd out = VectorXd::Zero(rankOf(r));
  const std::vector<ViewWeights>& columns = r.interpolation->columns;
  for (size_t n = 0; n < columns.size(); ++n) {
    for (int k = 0; k < 3; ++k) out[columns[n].view[k]] += double(columns[n].weight[k]) * y[n];
  }
  out.tail(r.border.cols()) = r.border.transpose() * y;
  return out;
}

// Bᵀ·z for z in R^r.
VectorXd rightTransposeTimes(const FactoredResidual& r, const VectorXd& z) {
  VectorXd out = r.border * z.tail(r.border.cols());
  const std::vector<ViewWeights>& columns = r.interpolation->columns;
  for (size_t n = 0; n < columns.size(); ++n) {
    const ViewWeights& c = columns[n];
    out[n] +=
        double(c.weight[0]) * z[c.view[0]] + double(c.weight[1]) * z[c.view[1]] + double(c.weight[2]) * z[c.view[2]];
  }
  return out;
}

// (B Bᵀ)·z without forming B Bᵀ: the sparse W Wᵀ block plus the dense border columns.
VectorXd gramTimes(const FactoredResidual& r, const VectorXd& z) {
  const int v = r.view_count;
  const Eigen::Index nb = r.border.cols();
  VectorXd out = VectorXd::Zero(rankOf(r));
  const ViewGram& g = r.view_gram;
  for (size_t i = 0; i < g.value.size(); ++i) {
    out[g.a[i]] += g.value[i] * z[g.b[i]];
    if (g.a[i] != g.b[i]) out[g.b[i]] += g.value[i] * z[g.a[i]];
  }
  out.head(v) += r.gram_border.topRows(v) * z.tail(nb);
  out.tail(nb) = r.gram_border.transpose() * z;
  return out;
}

// R Rᵀ x = A (B Bᵀ) Aᵀ x: 2·M·r + O(r) operations, the M × M Gram never exists.
VectorXd residualGramTimes(const FactoredResidual& r, const VectorXd& x) {
  return r.left * gramTimes(r, r.left.transpose() * x);
}

// ‖A B‖² = Σ_ij (B Bᵀ)_ij (A_i · A_j), visiting only the non-zero blocks of B Bᵀ.
double factoredEnergy(const FactoredResidual& r) {
  const int v = r.view_count;
  const Eigen::Index nb = r.border.cols();
  double sum = 0;
  const ViewGram& g = r.view_gram;
  for (size_t i = 0; i < g.value.size(); ++i) {
    const double dot = r.left.col(g.a[i]).dot(r.left.col(g.b[i]));
    sum += (g.a[i] == g.b[i] ? 1.0 : 2.0) * g.value[i] * dot;
  }
  const MatrixXd left_dots = r.left.transpose() * r.left.rightCols(nb);  // r × nb
  sum += 2.0 * left_dots.topRows(v).cwiseProduct(r.gram_border.topRows(v)).sum();
  sum += left_dots.bottomRows(nb).cwiseProduct(r.gram_border.bottomRows(nb)).sum();
  return std::max(sum, 0.0);
}

// Appends a border row p to B (and a column a to A): keeps gram_border = B · border.
void appendTerm(FactoredResidual& r, const VectorXd& a, const VectorXd& p) {
  const VectorXd bp = rightTimes(r, p);  // B·p over the current rows
  const Eigen::Index rank = rankOf(r), nb = r.border.cols();
  r.left.conservativeResize(Eigen::NoChange, rank + 1);
  r.left.col(rank) = a;
  r.border.conservativeResize(Eigen::NoChange, nb + 1);
  r.border.col(nb) = p;
  r.gram_border.conservativeResize(rank + 1, nb + 1);
  r.gram_border.col(nb).head(rank) = bp;
  r.gram_border(rank, nb) = p.squaredNorm();
  r.gram_border.row(rank).head(nb) = bp.tail(nb).transpose();
}

FactoredResidual meanResidual(const Eigen::MatrixXf& samples, const ViewInterpolation& interpolation,
                              const VectorXd& mean, const Eigen::VectorXf& base) {
  FactoredResidual r;
  r.view_count = int(samples.cols());
  r.interpolation = &interpolation;
  r.view_gram = viewGram(interpolation, r.view_count);
  const int grid = int(interpolation.columns.size());
  r.left = samples.cast<double>();
  r.left.colwise() -= mean;
  r.border.resize(grid, 0);
  r.gram_border.resize(r.view_count, 0);
  VectorXd sum_error(grid);
  for (int n = 0; n < grid; ++n) {
    const ViewWeights& c = interpolation.columns[n];
    sum_error[n] = (double(c.weight[0]) + double(c.weight[1]) + double(c.weight[2])) - 1.0;
  }
  appendTerm(r, mean, sum_error);
  appendTerm(r, mean - base.cast<double>(), VectorXd::Ones(grid));
  r.energy = factoredEnergy(r);
  return r;
}

struct EigenPair {
  double value = 0;
  VectorXd vector;
};

// Largest eigenpair of the PSD operator R Rᵀ: power iteration whose iterates span a Krylov space,
// with the Rayleigh–Ritz step over that space (Lanczos, full reorthogonalisation, explicit
// restarts). Plain power iteration converges like (λ₂/λ₁)^k and stalls for hundreds of
// iterations on the close gaps light fields have; this needs tens, and it is exact after
// rank + 1 steps, which is what lets exactly rank-deficient inputs stop early.
// Ends when the Ritz value's relative change is ≤ tolerance or after max_iterations products.
EigenPair topEigenpair(const FactoredResidual& r, VectorXd start, int max_iterations, double tolerance) {
  const int dim = int(start.size());
  const int basis_cap = std::min(kMaxKrylovBasis, dim);
  MatrixXd basis(dim, basis_cap);
  VectorXd alpha(basis_cap), beta(basis_cap);
  int products = 0;
  while (true) {
    basis.col(0) = start;
    // The first Ritz value of a cycle is the last one of the cycle before; comparing the two
    // would declare convergence at every restart.
    double previous = -1;
    int steps = 0;
    bool done = false;
    Eigen::SelfAdjointEigenSolver<MatrixXd> ritz;
    for (int j = 0; j < basis_cap; ++j) {
      VectorXd w = residualGramTimes(r, basis.col(j));
      ++products;
      alpha[j] = basis.col(j).dot(w);
      // Classical Gram–Schmidt against the whole basis, repeated when it cancelled much
      // ("twice is enough"): the three-term recurrence alone loses orthogonality.
      const double before = w.norm();
      w -= basis.leftCols(j + 1) * (basis.leftCols(j + 1).transpose() * w);
      if (w.norm() < 0.7 * before) w -= basis.leftCols(j + 1) * (basis.leftCols(j + 1).transpose() * w);
      beta[j] = w.norm();
      steps = j + 1;
      ritz.computeFromTridiagonal(alpha.head(steps), beta.head(steps - 1), Eigen::ComputeEigenvectors);
      const double theta = ritz.eigenvalues()[steps - 1];
      const bool converged = std::abs(theta - previous) <= tolerance * std::abs(theta);
      const bool invariant = beta[j] <= kBreakdown * std::abs(theta) || beta[j] == 0.0;
      previous = theta;
      if (converged || invariant || steps == dim || products >= max_iterations) {
        done = true;
        break;
      }
      if (j + 1 < basis_cap) basis.col(j + 1) = w / beta[j];
    }
    VectorXd x = basis.leftCols(steps) * ritz.eigenvectors().col(steps - 1);
    x.normalize();
    if (done) return {ritz.eigenvalues()[steps - 1], x};
    start = x;  // restart from the Ritz vector
  }
}

// Index of the largest |value|, the lowest on ties.
Eigen::Index largestMagnitude(const Eigen::VectorXf& values) {
  Eigen::Index best = 0;
  for (Eigen::Index i = 1; i < values.size(); ++i) {
    if (std::abs(values[i]) > std::abs(values[best])) best = i;
  }
  return best;
}

struct Term {
  Eigen::VectorXf u, v;
};

// u σ vᵀ as one stored term: Algorithm 4.1 line 13 splits σ so that max|u| = max|v|, which
// minimises the larger of the two quantisation steps; then both are rounded, and the sign rule
// is applied to the stored values so that ties created by rounding resolve to the lowest index
// (negation is exact, so it commutes with rounding).
Term storedTerm(const VectorXd& u_unit, const VectorXd& v_unit, double sigma, MapPrecision precision) {
  const double max_u = u_unit.cwiseAbs().maxCoeff();
  const double max_v = v_unit.cwiseAbs().maxCoeff();
  const double alpha = std::sqrt(max_u * sigma / max_v);
  Term term{(u_unit * (sigma / alpha)).cast<float>(), (v_unit * alpha).cast<float>()};
  roundToPrecision(term.u, precision);
  roundToPrecision(term.v, precision);
  if (term.u[largestMagnitude(term.u)] < 0) {
    term.u = -term.u;
    term.v = -term.v;
  }
  return term;
}

}  // namespace

ChannelFactors factorPca(const Eigen::MatrixXf& samples, const ViewInterpolation& interpolation,
                         const PcaOptions& options) {
  const int rows = int(samples.rows());
  const int views = int(samples.cols());
  const int grid = int(interpolation.columns.size());
  LFM_CHECK_MSG(samples.allFinite(), "factorPca needs finite samples");  // one pass; the fit makes many
  ChannelFactors result;
  result.base = Eigen::VectorXf::Zero(rows);
  if (rows == 0 || views == 0 || grid == 0) {
    result.error_energy = {0.0};
    return result;
  }
  for (const ViewWeights& c : interpolation.columns) {  // grid² columns: nothing next to the fit
    for (int k = 0; k < 3; ++k) LFM_CHECK(c.weight[k] == 0.0f || (c.view[k] >= 0 && c.view[k] < views));
  }

  // Mean column m = I·(W·1)/N², exact in double.
  VectorXd mean_weights = VectorXd::Zero(views);
  for (const ViewWeights& c : interpolation.columns) {
    for (int k = 0; k < 3; ++k) mean_weights[c.view[k]] += double(c.weight[k]);
  }
  mean_weights /= double(grid);
  const VectorXd mean = samples.cast<double>() * mean_weights;
  result.base = mean.cast<float>();
  roundToPrecision(result.base, options.precision);

  FactoredResidual residual = meanResidual(samples, interpolation, mean, result.base);
  result.error_energy.push_back(residual.energy);
  // ‖F‖² = N²‖m‖² + ‖F − m·1ᵀ‖² because (F − m·1ᵀ)·1 = 0; the residual stands in for the latter
  // (they differ by the rounding of the mean, far below the threshold's precision).
  const double negligible = kNegligibleEnergy * (double(grid) * mean.squaredNorm() + residual.energy);

  for (int term = 0; term < options.max_terms; ++term) {
    const double energy = result.error_energy.back();
    if (energy <= negligible) break;
    const EigenPair top = topEigenpair(residual, seededStart(rows, options.seed, term),
                                       std::max(options.max_iterations, 1), options.tolerance);
    // σ from Rᵀu itself rather than the Ritz value, so u, σ, v are consistent to rounding.
    const VectorXd& u_unit = top.vector;
    VectorXd v_unit = rightTransposeTimes(residual, residual.left.transpose() * u_unit);
    const double sigma = v_unit.norm();
    if (!(sigma * sigma > negligible)) break;
    v_unit /= sigma;
    Term stored = storedTerm(u_unit, v_unit, sigma, options.precision);
    // ‖R − u vᵀ‖² = ‖R‖² − 2 uᵀ R v + ‖u‖²‖v‖², with the rounded u and v.
    const VectorXd ud = stored.u.cast<double>(), vd = stored.v.cast<double>();
    const double cross = ud.dot(residual.left * rightTimes(residual, vd));
    const double next = std::max(energy - 2.0 * cross + ud.squaredNorm() * vd.squaredNorm(), 0.0);
    // A term that rounding made useless (values lost in Float16 subnormals) would grow the error.
    if (!(next < energy)) break;
    appendTerm(residual, ud, -vd);
    residual.energy = next;
    result.u.push_back(std::move(stored.u));
    result.v.push_back(std::move(stored.v));
    result.error_energy.push_back(next);
  }
  return result;
}

}  // namespace lfm
