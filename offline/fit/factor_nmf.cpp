#include "offline/fit/factor_nmf.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <vector>

#include "lfmformat/check.h"
#include "offline/capture/splitmix64.h"
#include "offline/fit/map_precision.h"

namespace lfm {
namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

// F' below this fraction of ‖F‖² is rounding, not signal (F's float entries alone carry up to
// 2⁻⁴⁸ ≈ 3.6e-15 ‖F‖², and float weight sums differ from 1 by a few ulp): no terms for it.
constexpr double kNegligibleEnergy = 1e-13;
// Gillis and Glineur's accelerated HALS: a half step repeats its cheap pass while the F' product
// it reuses is worth more than the passes (at most 1 + α·ρ passes, ρ = product cost / pass cost)
// and stops once a pass moves the factor by less than kSweepDecay of what the first one did.
constexpr double kSweepAlpha = 0.5;
constexpr double kSweepDecay = 0.1;
constexpr int kMaxSweeps = 20;

thread_local std::vector<double> objective_history;

// Uniform in [0.5, 1.5) · scale: strictly positive, so no entry starts at the fixed point 0.
MatrixXd seededPositive(int rows, int cols, double scale, uint64_t& state) {
  MatrixXd m(rows, cols);
  for (int j = 0; j < cols; ++j) {
    for (int i = 0; i < rows; ++i) m(i, j) = scale * (0.5 + double(splitMix64(state) >> 11) * 0x1.0p-53);
  }
  return m;
}

// The next binary16 value below r (r itself a binary16 value): one step of the bit pattern, as
// the format orders magnitudes like integers. -65504 has none (below it is -inf).
float nextHalfDown(float r) {
  const uint16_t bits = Eigen::numext::bit_cast<uint16_t>(Eigen::half(r));
  uint16_t lower;
  if (bits == 0x0000 || bits == 0x8000)
    lower = 0x8001;  // ±0 → −(smallest subnormal)
  else if (bits & 0x8000)
    lower = bits == 0xFBFF ? bits : uint16_t(bits + 1);
  else
    lower = uint16_t(bits - 1);
  return float(Eigen::numext::bit_cast<Eigen::half>(lower));
}

// Largest value of `precision` that is ≤ value, so F − base ≥ 0 survives storing the base.
float roundDown(double value, MapPrecision precision) {
  float r = roundToPrecision(float(value), precision);
  while (double(r) > value) {
    const float lower = precision == MapPrecision::Float16 ? nextHalfDown(r)
                                                           : std::nextafter(r, -std::numeric_limits<float>::infinity());
    if (!(lower < r)) break;  // saturated at the format's lowest value: nothing lower exists
    r = lower;
  }
  return r;
}

// F' = F − base·1ᵀ = I'·W + base·(s − 1)ᵀ with I' = I − base·1ᵀ and s W's column sums (1 up to
// float rounding): exact, and never expanded to M × N².
struct ShiftedField {
  MatrixXd samples;    // I', M × V
  VectorXd base;       // M
  VectorXd sum_error;  // s − 1, N²
  const ViewInterpolation* interpolation = nullptr;
};

// F'·V for V stored transposed (K × N², so each grid column's K values are contiguous):
// I'·(W·V) + base·((s − 1)ᵀV), M × K. K matrix–vector products: for K ≈ 3 they run twice as
// fast as Eigen's blocked matrix product, whose packing dominates at that width.
void fieldTimes(const ShiftedField& f, const MatrixXd& v_t, MatrixXd& wv_t, MatrixXd& out) {
  const Eigen::Index terms = v_t.rows();
  wv_t.setZero(terms, f.samples.cols());  // (W·V)ᵀ, K × V
  const std::vector<ViewWeights>& columns = f.interpolation->columns;
  for (size_t n = 0; n < columns.size(); ++n) {
    const double* source = v_t.data() + n * terms;
    for (int k = 0; k < 3; ++k) {
      const double weight = columns[n].weight[k];
      if (weight == 0.0) continue;
      double* target = wv_t.data() + columns[n].view[k] * terms;
      for (Eigen::Index j = 0; j < terms; ++j) target[j] += weight * source[j];
    }
  }
  out.resize(f.samples.rows(), terms);
  for (Eigen::Index j = 0; j < terms; ++j) out.col(j).noalias() = f.samples * wv_t.row(j).transpose();
  out.noalias() += f.base * (v_t * f.sum_error).transpose();
}

// (F'ᵀ·U)ᵀ for U (M × K): (Wᵀ·(I'ᵀU) + (s − 1)·(baseᵀU))ᵀ, K × N².
void fieldTransposeTimes(const ShiftedField& f, const MatrixXd& u, MatrixXd& iu_t, MatrixXd& out_t) {
  const Eigen::Index terms = u.cols();
  iu_t.resize(terms, f.samples.cols());  // (I'ᵀU)ᵀ, K × V
  for (Eigen::Index j = 0; j < terms; ++j) iu_t.row(j).noalias() = u.col(j).transpose() * f.samples;
  const VectorXd base_u = u.transpose() * f.base;
  const std::vector<ViewWeights>& columns = f.interpolation->columns;
  out_t.resize(terms, Eigen::Index(columns.size()));
  for (size_t n = 0; n < columns.size(); ++n) {
    double* target = out_t.data() + n * terms;
    for (Eigen::Index j = 0; j < terms; ++j) target[j] = base_u[j] * f.sum_error[Eigen::Index(n)];
    for (int k = 0; k < 3; ++k) {
      const double weight = columns[n].weight[k];
      if (weight == 0.0) continue;
      const double* source = iu_t.data() + columns[n].view[k] * terms;
      for (Eigen::Index j = 0; j < terms; ++j) target[j] += weight * source[j];
    }
  }
}

// XᵀX for a tall X (K small), entry by entry: Eigen's blocked product costs more in packing.
MatrixXd smallGram(const MatrixXd& x) {
  MatrixXd g(x.cols(), x.cols());
  for (Eigen::Index a = 0; a < x.cols(); ++a) {
    for (Eigen::Index b = 0; b <= a; ++b) g(a, b) = g(b, a) = x.col(a).dot(x.col(b));
  }
  return g;
}

// X Xᵀ for a wide X stored K × N² (columns contiguous).
MatrixXd smallGramOfRows(const MatrixXd& x_t) {
  const Eigen::Index terms = x_t.rows();
  MatrixXd g = MatrixXd::Zero(terms, terms);
  for (Eigen::Index n = 0; n < x_t.cols(); ++n) {
    const double* column = x_t.data() + n * terms;
    for (Eigen::Index a = 0; a < terms; ++a) {
      for (Eigen::Index b = 0; b <= a; ++b) g(a, b) += column[a] * column[b];
    }
  }
  return g.selfadjointView<Eigen::Lower>();
}

// ‖F'‖² through W Wᵀ, whose entries only pair views that share a grid column.
double fieldEnergy(const ShiftedField& f) {
  const Eigen::Index views = f.samples.cols();
  MatrixXd view_gram = MatrixXd::Zero(views, views);
  VectorXd view_error = VectorXd::Zero(views);  // W·(s − 1)
  const std::vector<ViewWeights>& columns = f.interpolation->columns;
  for (size_t n = 0; n < columns.size(); ++n) {
    const ViewWeights& c = columns[n];
    for (int k = 0; k < 3; ++k) {
      if (c.weight[k] == 0.0f) continue;
      view_error[c.view[k]] += double(c.weight[k]) * f.sum_error[n];
      for (int l = 0; l < 3; ++l) view_gram(c.view[k], c.view[l]) += double(c.weight[k]) * double(c.weight[l]);
    }
  }
  double sum = 0;
  for (Eigen::Index b = 0; b < views; ++b) {
    for (Eigen::Index a = 0; a < views; ++a) {
      if (view_gram(a, b) != 0.0) sum += view_gram(a, b) * f.samples.col(a).dot(f.samples.col(b));
    }
  }
  sum += 2.0 * view_error.dot(f.samples.transpose() * f.base);
  sum += f.base.squaredNorm() * f.sum_error.squaredNorm();
  return std::max(sum, 0.0);
}

// ‖F' − U Vᵀ‖² = ‖F'‖² − 2 tr(Vᵀ F'ᵀU) + tr((UᵀU)(VᵀV)), given (F'ᵀU)ᵀ; V stored as Vᵀ.
double objective(double field_energy, const MatrixXd& ftu_t, const MatrixXd& u, const MatrixXd& v_t) {
  const double cross = ftu_t.cwiseProduct(v_t).sum();
  const double model = smallGram(u).cwiseProduct(smallGramOfRows(v_t)).sum();
  return std::max(field_energy - 2.0 * cross + model, 0.0);
}

// A Gram diagonal ‖x_k‖² at or below this is a zero column (or one whose square underflows):
// HALS cannot divide by it, and its term carries nothing.
bool deadColumn(double squared_norm) { return !(squared_norm > std::numeric_limits<double>::min()); }

// One HALS pass over U's columns in turn, each the exact minimiser of the objective in u_k ≥ 0
// with the others fixed: u_k ← max(0, (P_k − Σ_{l≠k} u_l Q_lk) / Q_kk), P = F'V, Q = VᵀV (the
// same as u_k + (P_k − U Q_k)/Q_kk, without its cancellation). Row i of the new u_k needs only
// row i of the other columns, so running rows outside and columns inside gives the same result
// with contiguous access. Floor 0, not ε: an additive step can lift an entry off 0 again, and
// deadColumn terms are re-seeded between half steps. Returns ‖ΔU‖².
double sweepSurface(MatrixXd& u, const MatrixXd& fv, const MatrixXd& vtv) {
  const Eigen::Index terms = u.cols();
  double change = 0;
  for (Eigen::Index i = 0; i < u.rows(); ++i) {
    for (Eigen::Index k = 0; k < terms; ++k) {
      if (deadColumn(vtv(k, k))) continue;  // v_k = 0: u_k does not enter the objective
      double sum = fv(i, k);
      for (Eigen::Index l = 0; l < terms; ++l) {
        if (l != k) sum -= u(i, l) * vtv(l, k);
      }
      const double updated = std::max(sum / vtv(k, k), 0.0);
      change += (updated - u(i, k)) * (updated - u(i, k));
      u(i, k) = updated;
    }
  }
  return change;
}

// The same pass over V's columns, on Vᵀ (K × N²) with R = (F'ᵀU)ᵀ and S = UᵀU.
double sweepView(MatrixXd& v_t, const MatrixXd& ftu_t, const MatrixXd& utu) {
  const Eigen::Index terms = v_t.rows();
  double change = 0;
  for (Eigen::Index n = 0; n < v_t.cols(); ++n) {
    double* v = v_t.data() + n * terms;
    const double* r = ftu_t.data() + n * terms;
    for (Eigen::Index k = 0; k < terms; ++k) {
      if (deadColumn(utu(k, k))) continue;
      double sum = r[k];
      for (Eigen::Index l = 0; l < terms; ++l) {
        if (l != k) sum -= utu(k, l) * v[l];
      }
      const double updated = std::max(sum / utu(k, k), 0.0);
      change += (updated - v[k]) * (updated - v[k]);
      v[k] = updated;
    }
  }
  return change;
}

// Passes of one half step: each lowers the objective or keeps it, so stopping early is only a
// matter of cost (see kSweepAlpha).
template <typename Sweep>
void repeatSweeps(int limit, const Sweep& sweep) {
  const double first = sweep();
  for (int pass = 1; pass < limit; ++pass) {
    if (!(sweep() > kSweepDecay * kSweepDecay * first)) break;
  }
}

// 1 + α·ρ passes, ρ = product cost / pass cost (multiply–adds), capped at kMaxSweeps.
int sweepLimit(double product_cost, double sweep_cost) {
  return std::clamp(1 + int(kSweepAlpha * product_cost / sweep_cost), 1, kMaxSweeps);
}

// A term whose u_k is 0 is zero whatever v_k is, and HALS cannot update v_k from it (it divides
// by ‖u_k‖²), so the pair could stay stuck at 0. Re-seed u_k and zero v_k: the term stays 0, so
// the objective is unchanged, and the next half step gives v_k its optimum for the new u_k (0
// again only if no non-negative term along it helps; then another direction is tried).
void reviveSurfaceTerms(MatrixXd& u, MatrixXd& v_t, double scale, uint64_t& state) {
  for (Eigen::Index k = 0; k < u.cols(); ++k) {
    if (!deadColumn(u.col(k).squaredNorm())) continue;
    u.col(k) = seededPositive(int(u.rows()), 1, scale, state);
    v_t.row(k).setZero();
  }
}

// The same for a term whose v_k is 0.
void reviveViewTerms(MatrixXd& u, MatrixXd& v_t, double scale, uint64_t& state) {
  for (Eigen::Index k = 0; k < v_t.rows(); ++k) {
    if (!deadColumn(v_t.row(k).squaredNorm())) continue;
    v_t.row(k) = seededPositive(1, int(v_t.cols()), scale, state);
    u.col(k).setZero();
  }
}

// The scale ambiguity u vᵀ = (c u)(vᵀ/c): equal largest entries keep both factors in range, and
// it is what Algorithm 4.1's α split does for PCA (HALS itself is scale-invariant). √ of each
// maximum rather than of their ratio, which could overflow for a near-zero column.
void balance(MatrixXd& u, MatrixXd& v_t) {
  const VectorXd max_v = v_t.rowwise().maxCoeff();
  for (Eigen::Index k = 0; k < u.cols(); ++k) {
    const double max_u = u.col(k).maxCoeff();
    if (!(max_u > 0 && max_v[k] > 0)) continue;
    const double c = std::sqrt(max_v[k]) / std::sqrt(max_u);
    u.col(k) *= c;
    v_t.row(k) /= c;
  }
}

// The base (F's row minimum, rounded down) and F' = F − base·1ᵀ in factored form. The minimum
// takes one pass over F's columns, each formed from ≤ 3 views and discarded.
ShiftedField shiftedField(const Eigen::MatrixXf& samples, const ViewInterpolation& interpolation,
                          MapPrecision precision, Eigen::VectorXf& base) {
  const Eigen::Index rows = samples.rows();
  const int grid = int(interpolation.columns.size());
  const MatrixXd samples_d = samples.cast<double>();
  VectorXd minimum = VectorXd::Constant(rows, std::numeric_limits<double>::infinity());
  VectorXd column(rows);
  ShiftedField field;
  field.sum_error.resize(grid);
  for (int n = 0; n < grid; ++n) {
    const ViewWeights& c = interpolation.columns[n];
    column = double(c.weight[0]) * samples_d.col(c.view[0]) + double(c.weight[1]) * samples_d.col(c.view[1]) +
             double(c.weight[2]) * samples_d.col(c.view[2]);
    minimum = minimum.cwiseMin(column);
    field.sum_error[n] = (double(c.weight[0]) + double(c.weight[1]) + double(c.weight[2])) - 1.0;
  }
  base.resize(rows);
  for (Eigen::Index i = 0; i < rows; ++i) base[i] = roundDown(minimum[i], precision);
  field.base = base.cast<double>();
  field.samples = samples_d.colwise() - field.base;
  field.interpolation = &interpolation;
  return field;
}

struct NmfFactors {
  MatrixXd u;    // M × K
  MatrixXd v_t;  // Vᵀ, K × N²
};

// HALS (Cichocki and Phan; Gillis and Glineur's accelerated form), alternating U, then V from
// the new U. Each outer iteration forms P = F'V, Q = VᵀV, then F'ᵀU, UᵀU once (M·V·K each, the
// same products as multiplicative updates) and runs a few exact column-wise minimisations from
// them, so the objective never increases and it converges in tens of iterations instead of
// hundreds. Appends to objective_history.
NmfFactors hierarchicalAls(const ShiftedField& field, double field_energy, int terms, const NmfOptions& options) {
  const Eigen::Index rows = field.samples.rows();
  const Eigen::Index views = field.samples.cols();
  const Eigen::Index grid = field.sum_error.size();
  // Start with U Vᵀ ≈ the RMS of F' everywhere: the right scale, so the first passes are steps
  // rather than rescalings. Dead terms are re-seeded at the same scale.
  const double rms = std::sqrt(field_energy / (double(rows) * double(grid)));
  const double scale = std::sqrt(rms / terms);
  uint64_t state = options.seed;
  NmfFactors f;
  f.u = seededPositive(int(rows), terms, scale, state);
  f.v_t = seededPositive(terms, int(grid), scale, state);
  // fieldTimes / fieldTransposeTimes: 3 N² K through W, M·V·K through I', M·K + N²·K for the base.
  const double product_cost = double(terms) * (3.0 * double(grid) + double(rows) * double(views) + double(rows + grid));
  const int surface_sweeps = sweepLimit(product_cost, double(rows) * terms * terms);
  const int view_sweeps = sweepLimit(product_cost, double(grid) * terms * terms);
  double previous = std::numeric_limits<double>::infinity();
  MatrixXd views_buffer, fv, ftu_t;
  for (int iteration = 0; iteration < options.max_iterations; ++iteration) {
    fieldTimes(field, f.v_t, views_buffer, fv);
    const MatrixXd vtv = smallGramOfRows(f.v_t);
    repeatSweeps(surface_sweeps, [&] { return sweepSurface(f.u, fv, vtv); });
    reviveSurfaceTerms(f.u, f.v_t, scale, state);
    fieldTransposeTimes(field, f.u, views_buffer, ftu_t);
    const MatrixXd utu = smallGram(f.u);
    repeatSweeps(view_sweeps, [&] { return sweepView(f.v_t, ftu_t, utu); });
    const double current = objective(field_energy, ftu_t, f.u, f.v_t);
    objective_history.push_back(current);
    reviveViewTerms(f.u, f.v_t, scale, state);
    balance(f.u, f.v_t);
    if (current == 0.0) break;
    if (options.tolerance > 0 && previous - current < options.tolerance * previous) break;
    previous = current;
  }
  return f;
}

// Terms by energy ‖u‖‖v‖, largest first, rounded; terms that carry nothing are dropped.
void storeTerms(const NmfFactors& f, MapPrecision precision, ChannelFactors& result) {
  const Eigen::Index terms = f.u.cols();
  std::vector<int> order(static_cast<size_t>(terms));
  std::iota(order.begin(), order.end(), 0);
  VectorXd energy(terms);
  for (Eigen::Index k = 0; k < terms; ++k) energy[k] = f.u.col(k).norm() * f.v_t.row(k).norm();
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return energy[a] > energy[b]; });
  for (int k : order) {
    if (!(energy[k] > 0)) continue;
    Eigen::VectorXf u = f.u.col(k).cast<float>(), v = f.v_t.row(k).transpose().cast<float>();
    roundToPrecision(u, precision);
    roundToPrecision(v, precision);
    if (u.maxCoeff() == 0.0f || v.maxCoeff() == 0.0f) continue;
    result.u.push_back(std::move(u));
    result.v.push_back(std::move(v));
  }
}

// ‖F' − Σ u_k v_kᵀ‖² of the stored (rounded) terms, through the same identity as the objective.
double storedError(const ShiftedField& field, double field_energy, const ChannelFactors& result) {
  const Eigen::Index kept = Eigen::Index(result.u.size());
  MatrixXd u(field.samples.rows(), kept), v_t(kept, field.sum_error.size());
  for (Eigen::Index k = 0; k < kept; ++k) {
    u.col(k) = result.u[size_t(k)].cast<double>();
    v_t.row(k) = result.v[size_t(k)].cast<double>().transpose();
  }
  MatrixXd views_buffer, ftu_t;
  fieldTransposeTimes(field, u, views_buffer, ftu_t);
  return objective(field_energy, ftu_t, u, v_t);
}

}  // namespace

const std::vector<double>& lastNmfObjectiveHistory() { return objective_history; }

ChannelFactors factorNmf(const Eigen::MatrixXf& samples, const ViewInterpolation& interpolation,
                         const NmfOptions& options) {
  objective_history.clear();
  const int rows = int(samples.rows());
  const int grid = int(interpolation.columns.size());
  LFM_CHECK_MSG(samples.allFinite(), "factorNmf needs finite samples");  // one pass; the fit makes many
  ChannelFactors result;
  result.base = Eigen::VectorXf::Zero(rows);
  result.error_energy = {0.0, 0.0};
  if (rows == 0 || samples.cols() == 0 || grid == 0) return result;

  const ShiftedField field = shiftedField(samples, interpolation, options.precision, result.base);
  const double field_energy = fieldEnergy(field);
  result.error_energy = {field_energy, field_energy};
  // ‖F‖² = ‖F' + base·1ᵀ‖² = ‖F'‖² + 2 baseᵀ(F'·1) + N²‖base‖².
  MatrixXd views_buffer, row_sums;
  fieldTimes(field, MatrixXd::Ones(1, grid), views_buffer, row_sums);
  const double total_energy =
      field_energy + 2.0 * field.base.dot(row_sums.col(0)) + double(grid) * field.base.squaredNorm();
  const int terms = std::max(options.terms, 0);
  if (field_energy <= kNegligibleEnergy * total_energy || terms == 0) return result;

  NmfFactors factors = hierarchicalAls(field, field_energy, terms, options);
  balance(factors.u, factors.v_t);
  storeTerms(factors, options.precision, result);
  result.error_energy[1] = storedError(field, field_energy, result);
  return result;
}

}  // namespace lfm
