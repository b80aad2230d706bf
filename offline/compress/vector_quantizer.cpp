#include "offline/compress/vector_quantizer.h"

#include <Eigen/Core>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <limits>
#include <numeric>
#include <string>

#include "offline/capture/parallel_for.h"
#include "offline/capture/splitmix64.h"
#include "offline/compress/vq_projection.h"

namespace lfm {
namespace {

constexpr size_t kBlockVectors = 256;   // vectors per distance GEMM; fixed, so results ignore the thread count
// Lloyd iterations after each growth round that is not the last: on the training set, then over
// all vectors. Two go most of the way (measured: tests/bench/vq_bench.cpp; six cost 2–3× the
// time for ~1 % in distortion); the last round over all vectors runs Lloyd to convergence.
constexpr int kTrainingIterations = 2;
constexpr int kRoundIterations = 2;
constexpr int kPowerIterations = 3;     // for a cell's principal direction; a split needs no more precision
constexpr int kMaxGrowthRounds = 64;    // over all vectors, a bound only: a distortion-driven round meets its target
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kMinCapturedEnergy = 0.5;  // of the centred data's, by the principal directions

struct VectorSet {  // count × dim row-major floats, not owned
  const float* data = nullptr;
  size_t count = 0, dim = 0;
  const float* row(size_t i) const { return data + i * dim; }
};

constexpr double kUnit = 0x1p-24;      // float unit roundoff
constexpr double kCentring = 0x1p-23;  // ‖fl(x − mean) − (x − mean)‖ ≤ 2⁻²⁴‖x − mean‖, doubled for room

// The projected bound's terms in float, margins folded in: lb = offset_x + offset_k − 2 z_x·z_k + R²
// (R from the residual bounds) under-estimates ‖z_x − z_k‖² + R² by more than the GEMM's
// worst-case error γ_d(‖z_x‖² + ‖z_k‖²) plus the float arithmetic of lb itself; shift is the
// vector's rounding terms (‖z − P̃y‖ bound plus the centring's).
struct BoundSide {
  Eigen::ArrayXf offset, residual_low, residual_high, shift;
};

BoundSide boundSide(const ProjectedSet& s, size_t rank) {
  const double g = double(2 * rank + 32) * kUnit;
  const size_t n = s.norm.size();
  BoundSide b;
  b.offset.resize(Eigen::Index(n)), b.residual_low.resize(Eigen::Index(n)), b.residual_high.resize(Eigen::Index(n));
  b.shift.resize(Eigen::Index(n));
  for (size_t i = 0; i < n; ++i) {
    const Eigen::Index e = Eigen::Index(i);
    const double rh = s.residual_high[i];
    // Rounded to float downwards in effect: the margins are many ulps wide.
    b.offset[e] = s.finite[i] ? float((1 - g) * s.z_norm2[i] - 8 * kUnit * rh * rh) : -std::numeric_limits<float>::infinity();
    b.residual_low[e] = float(s.residual_low[i] * (1 - 2 * kUnit));
    b.residual_high[e] = float(rh * (1 + 2 * kUnit));
    b.shift[e] = float((s.error[i] + kCentring * s.norm[i]) * (1 + 4 * kUnit));
  }
  return b;
}

struct Context {
  VectorSet vs;
  std::vector<float> mean;  // the distance GEMM works on vectors centred here, where float loses fewest digits
  VqProjection projection;  // rank 0: search with the full-dimension distance GEMM
  ProjectedSet projected;   // the vectors' projections, when it has a rank
  BoundSide bound;          // and their bound terms
  unsigned threads = 0;
  int reseeded = 0;
};

// A codebook and a partition of the context's vectors; error[i] is vector i's exact squared
// distance to its code vector.
struct Quantization {
  std::vector<float> codebook;
  std::vector<int32_t> assignment;
  std::vector<double> error;
  // Per vector, a lower bound on its distance (not squared) to every code vector but its own, as
  // the last search left it (Hamerly's bound): a vector whose own code vector, after the code
  // vectors moved by at most `drift`, is still closer than lower − drift cannot change cell, and
  // skips the search. 0 = unknown; cleared whenever code vectors are added.
  std::vector<double> lower;
};

struct Cells {  // members of every cell, each list ascending
  std::vector<size_t> offset, members;
  size_t size(size_t k) const { return offset[k + 1] - offset[k]; }
  const size_t* begin(size_t k) const { return members.data() + offset[k]; }
};

// In double (Eigen's fixed-order vectorised sum): exact enough to judge what the GEMM cannot.
double squaredDistance(const float* a, const float* b, size_t dim) {
  using Map = Eigen::Map<const Eigen::VectorXf>;
  const Eigen::Index n = Eigen::Index(dim);
  return (Map(a, n).cast<double>() - Map(b, n).cast<double>()).squaredNorm();
}

double totalError(const std::vector<double>& error) {  // serial: a fixed order keeps it deterministic
  double sum = 0;
  for (const double e : error) sum += e;
  return sum;
}

size_t codewordCount(const Quantization& q, size_t dim) { return q.codebook.size() / dim; }

std::vector<float> meanVector(const VectorSet& vs, const size_t* members, size_t n) {
  const Eigen::Index dim = Eigen::Index(vs.dim);
  Eigen::VectorXd sum = Eigen::VectorXd::Zero(dim);
  for (size_t m = 0; m < n; ++m) sum += Eigen::Map<const Eigen::VectorXf>(vs.row(members ? members[m] : m), dim).cast<double>();
  std::vector<float> mean(vs.dim);
  Eigen::Map<Eigen::VectorXf>(mean.data(), dim) = (sum / double(n)).cast<float>();
  return mean;
}

Cells cellMembers(const std::vector<int32_t>& assignment, size_t codewords) {
  Cells cells;
  cells.offset.assign(codewords + 1, 0);
  for (const int32_t a : assignment) ++cells.offset[size_t(a) + 1];
  std::partial_sum(cells.offset.begin(), cells.offset.end(), cells.offset.begin());
  cells.members.resize(assignment.size());
  std::vector<size_t> next(cells.offset.begin(), cells.offset.end() - 1);
  for (size_t i = 0; i < assignment.size(); ++i) cells.members[next[size_t(assignment[i])]++] = i;
  return cells;
}

template <typename Fn>
void forEachBlock(const Context& ctx, Fn&& fn) {
  const size_t blocks = (ctx.vs.count + kBlockVectors - 1) / kBlockVectors;
  parallelFor(blocks, ctx.threads,
              [&](size_t b) { fn(b * kBlockVectors, std::min(ctx.vs.count, (b + 1) * kBlockVectors)); });
}

void refreshErrors(const Context& ctx, Quantization& q) {
  forEachBlock(ctx, [&](size_t first, size_t last) {
    for (size_t v = first; v < last; ++v)
      q.error[v] = squaredDistance(ctx.vs.row(v), &q.codebook[size_t(q.assignment[v]) * ctx.vs.dim], ctx.vs.dim);
  });
}

// One block of assignNearest. codes: the centred codebook as dim × K; a distance computed as
// ‖x‖² − 2x·c + ‖c‖² in float is within gamma·(‖x‖² + ‖c‖²) of the truth (Higham's worst-case
// bound for the products and norms, plus the centring), so only code vectors within that of the
// best can be nearest, and those are judged by exact distance.
void assignBlock(const Context& ctx, const Eigen::Map<const Eigen::MatrixXf>& codes, const Eigen::VectorXf& code_norms,
                 double gamma, size_t first, size_t last, Quantization& q) {
  const size_t dim = ctx.vs.dim, n = last - first, k_count = size_t(codes.cols());
  Eigen::MatrixXf x(static_cast<Eigen::Index>(dim), static_cast<Eigen::Index>(n));
  for (size_t j = 0; j < n; ++j)
    for (size_t i = 0; i < dim; ++i) x.data()[j * dim + i] = ctx.vs.row(first + j)[i] - ctx.mean[i];
  const Eigen::MatrixXf dots = codes.transpose() * x;  // K × n, column-major
  const Eigen::VectorXf norms = x.colwise().squaredNorm().transpose();
  std::vector<double> approx(k_count), slack(k_count);
  for (size_t j = 0; j < n; ++j) {
    const size_t v = first + j;
    const double norm = norms.data()[j];
    double upper = kInf;
    for (size_t k = 0; k < k_count; ++k) {
      approx[k] = norm - 2.0 * dots.data()[j * k_count + k] + code_norms.data()[k];
      slack[k] = gamma * (norm + code_norms.data()[k]);
      upper = std::min(upper, approx[k] + slack[k]);
    }
    // Leave the current cell only for a strictly smaller exact distance (or an equal one at a
    // lower index): distortion then cannot rise, whatever the GEMM's rounding.
    int32_t best = q.assignment[v];
    double best_error = best >= 0 ? squaredDistance(ctx.vs.row(v), &q.codebook[size_t(best) * dim], dim) : kInf;
    for (size_t k = 0; k < k_count; ++k) {
      if (approx[k] - slack[k] > upper || int32_t(k) == best) continue;  // NaN (float overflow) is re-checked
      const double e = squaredDistance(ctx.vs.row(v), &q.codebook[k * dim], dim);
      if (e < best_error || (e == best_error && int32_t(k) < best)) best = int32_t(k), best_error = e;
    }
    q.assignment[v] = best;
    q.error[v] = best_error;
  }
}

// The exact-distance search shared by both bounds: vector v moves only for a strictly smaller
// exact distance, or an equal one at a lower index, so distortion cannot rise whatever the
// GEMM's rounding, and the result is the lowest-index nearest code vector.
struct Nearest {
  int32_t index;
  double error;
  void consider(const Context& ctx, const Quantization& q, size_t v, size_t k) {
    const double e = squaredDistance(ctx.vs.row(v), &q.codebook[k * ctx.vs.dim], ctx.vs.dim);
    if (e < error || (e == error && int32_t(k) < index)) index = int32_t(k), error = e;
  }
};

Nearest currentCell(const Context& ctx, const Quantization& q, size_t v) {
  const int32_t a = q.assignment[v];
  return {a, a >= 0 ? squaredDistance(ctx.vs.row(v), &q.codebook[size_t(a) * ctx.vs.dim], ctx.vs.dim) : kInf};
}

// One block of assignNearest with the projected lower bound (vq_projection.h). Code vector k
// needs its exact distance only when lb_k ≤ (T + shift_k)², T = √best + the vector's shift:
// otherwise ‖x − c_k‖ > √best for certain. The candidate with the smallest lb is tried first
// (when the vector has no cell yet) so that `best` is tight early.
void assignBlockProjected(const Context& ctx, const BoundSide& xs, const ProjectedSet& cs, const BoundSide& codes,
                          float max_shift, const size_t* vectors, size_t n, Quantization& q) {
  const size_t k_count = size_t(cs.z.cols()), d = ctx.projection.rank();
  Eigen::MatrixXf zx(static_cast<Eigen::Index>(d), static_cast<Eigen::Index>(n));
  for (size_t j = 0; j < n; ++j) zx.col(Eigen::Index(j)) = ctx.projected.z.col(Eigen::Index(vectors[j]));
  const Eigen::MatrixXf dots = cs.z.transpose() * zx;  // K × n
  Eigen::ArrayXf lb(static_cast<Eigen::Index>(k_count));
  const float widen = float(1 + 8 * kUnit);
  for (size_t j = 0; j < n; ++j) {
    const size_t v = vectors[j];
    const Eigen::Index e = Eigen::Index(v);
    Nearest best = currentCell(ctx, q, v);
    if (!ctx.projected.finite[v]) {  // float overflowed: no bound, every code vector is judged exactly
      for (size_t k = 0; k < k_count; ++k) best.consider(ctx, q, v, k);
      q.assignment[v] = best.index, q.error[v] = best.error, q.lower[v] = 0;
      continue;
    }
    const Eigen::Map<const Eigen::ArrayXf> dot(dots.data() + j * k_count, Eigen::Index(k_count));
    const Eigen::ArrayXf r = (xs.residual_low[e] - codes.residual_high).max(codes.residual_low - xs.residual_high[e]).max(0.0f);
    lb = (xs.offset[e] + codes.offset) - 2.0f * dot + r * r;
    if (best.index < 0) {
      Eigen::Index arg = 0;
      lb.minCoeff(&arg);
      best.consider(ctx, q, v, size_t(arg));
    }
    const double own = double(xs.shift[e]);
    float t = float((std::sqrt(best.error) * (1 + 1e-12) + own) * (1 + 2 * kUnit));
    for (size_t k = 0; k < k_count; ++k) {
      const float bound = t + codes.shift[Eigen::Index(k)];
      if (lb[Eigen::Index(k)] > bound * bound * widen || int32_t(k) == best.index) continue;  // NaN is judged exactly
      const int32_t before = best.index;
      best.consider(ctx, q, v, k);
      if (best.index != before) t = float((std::sqrt(best.error) * (1 + 1e-12) + own) * (1 + 2 * kUnit));
    }
    q.assignment[v] = best.index, q.error[v] = best.error;
    // ‖x − c_k‖ ≥ √lb_k − own − shift_k for every k (the bound above, solved for the distance).
    lb[Eigen::Index(best.index)] = std::numeric_limits<float>::infinity();
    const double second = k_count > 1 ? double(lb.minCoeff()) : kInf;  // NaN-free: NaN compares false in min
    const double lower = (std::sqrt(std::max(0.0, second) / double(widen)) - own - double(max_shift)) * (1 - 1e-6);
    q.lower[v] = std::isfinite(lower) && lower > 0 ? lower : 0;
  }
}

// Moves every vector to its nearest code vector (ties: lowest index); assignment −1 = none yet.
void assignNearest(const Context& ctx, Quantization& q, double drift = kInf) {
  const size_t dim = ctx.vs.dim, k_count = codewordCount(q, dim);
  q.lower.resize(ctx.vs.count, 0.0);
  if (ctx.projection.rank() > 0) {
    // Hamerly's test first: a vector whose code vector is still nearer than the bound on all
    // others keeps its cell (strictly nearer, so no tie to break) and only refreshes its error.
    std::vector<uint8_t> search(ctx.vs.count, 1);
    if (std::isfinite(drift))
      forEachBlock(ctx, [&](size_t first, size_t last) {
        for (size_t v = first; v < last; ++v) {
          if (q.assignment[v] < 0 || !(q.lower[v] > 0)) continue;
          const double e = squaredDistance(ctx.vs.row(v), &q.codebook[size_t(q.assignment[v]) * dim], dim);
          const double lower = q.lower[v] - drift;
          if (std::sqrt(e) * (1 + 1e-9) < lower) {
            search[v] = 0, q.error[v] = e, q.lower[v] = lower;
          }
        }
      });
    std::vector<size_t> todo;
    for (size_t v = 0; v < ctx.vs.count; ++v)
      if (search[v]) todo.push_back(v);
    const ProjectedSet cs = ctx.projection.project(q.codebook.data(), k_count, ctx.mean.data());
    const BoundSide codes = boundSide(cs, ctx.projection.rank());
    const float max_shift = codes.shift.size() ? codes.shift.maxCoeff() : 0.0f;
    const size_t blocks = (todo.size() + kBlockVectors - 1) / kBlockVectors;
    parallelFor(blocks, ctx.threads, [&](size_t b) {
      const size_t first = b * kBlockVectors, n = std::min(todo.size(), first + kBlockVectors) - first;
      assignBlockProjected(ctx, ctx.bound, cs, codes, max_shift, todo.data() + first, n, q);
    });
    return;
  }
  std::vector<float> centred(q.codebook.size());
  for (size_t k = 0; k < k_count; ++k)
    for (size_t i = 0; i < dim; ++i) centred[k * dim + i] = q.codebook[k * dim + i] - ctx.mean[i];
  const Eigen::Map<const Eigen::MatrixXf> codes(centred.data(), Eigen::Index(dim), Eigen::Index(k_count));
  const Eigen::VectorXf code_norms = codes.colwise().squaredNorm().transpose();
  const double gamma = double(2 * dim + 16) * 0x1p-24;
  forEachBlock(ctx, [&](size_t first, size_t last) { assignBlock(ctx, codes, code_norms, gamma, first, last, q); });
}

// Each non-empty cell's code vector becomes the mean of its members (summed in double, in index order).
void updateCentroids(const Context& ctx, Quantization& q) {
  const size_t dim = ctx.vs.dim;
  const Cells cells = cellMembers(q.assignment, codewordCount(q, dim));
  parallelFor(codewordCount(q, dim), ctx.threads, [&](size_t k) {
    if (cells.size(k) == 0) return;
    const std::vector<float> mean = meanVector(ctx.vs, cells.begin(k), cells.size(k));
    std::copy(mean.begin(), mean.end(), q.codebook.begin() + std::ptrdiff_t(k * dim));
  });
}

std::vector<size_t> cellSizes(const Quantization& q, size_t codewords) {
  std::vector<size_t> sizes(codewords, 0);
  for (const int32_t a : q.assignment) ++sizes[size_t(a)];
  return sizes;
}

size_t firstEmptyCell(const std::vector<size_t>& sizes) {  // sizes.size() when none
  return size_t(std::find(sizes.begin(), sizes.end(), 0) - sizes.begin());
}

// Gives each empty cell the vector now worst represented (largest exact error, lowest index on
// ties) and every vector closer to it than to its own code vector. Left dead, a cell would waste
// a code vector for good; the worst vector is where one lowers distortion most. A cell stays
// empty only when every vector already sits on its code vector (fewer distinct vectors than cells).
int reseedEmptyCells(const Context& ctx, Quantization& q) {
  const size_t dim = ctx.vs.dim, k_count = codewordCount(q, dim);
  std::vector<size_t> sizes = cellSizes(q, k_count);
  if (firstEmptyCell(sizes) == k_count) return 0;
  refreshErrors(ctx, q);
  q.lower.assign(q.assignment.size(), 0.0);  // vectors change cells here, past their bounds' reach
  int reseeded = 0;
  // Taking vectors over can empty another cell; distortion falls strictly each time, so this ends.
  for (size_t attempt = 0; attempt < 2 * k_count; ++attempt) {
    const size_t empty = firstEmptyCell(sizes);
    if (empty == k_count) break;
    const size_t worst = size_t(std::max_element(q.error.begin(), q.error.end()) - q.error.begin());
    if (q.error[worst] == 0) break;
    std::copy(ctx.vs.row(worst), ctx.vs.row(worst) + dim, q.codebook.begin() + std::ptrdiff_t(empty * dim));
    forEachBlock(ctx, [&](size_t first, size_t last) {
      for (size_t v = first; v < last; ++v) {
        const double e = squaredDistance(ctx.vs.row(v), &q.codebook[empty * dim], dim);
        if (e < q.error[v]) q.assignment[v] = int32_t(empty), q.error[v] = e;
      }
    });
    sizes = cellSizes(q, k_count);
    ++reseeded;
  }
  return reseeded;
}

double lloydIteration(Context& ctx, Quantization& q) {
  const std::vector<float> before = q.codebook;
  updateCentroids(ctx, q);
  ctx.reseeded += reseedEmptyCells(ctx, q);
  double drift = 0;
  for (size_t k = 0; k < before.size() / ctx.vs.dim; ++k)
    drift = std::max(drift, squaredDistance(&before[k * ctx.vs.dim], &q.codebook[k * ctx.vs.dim], ctx.vs.dim));
  assignNearest(ctx, q, std::sqrt(drift) * (1 + 1e-9));
  return totalError(q.error);
}

struct CellSplit {
  double gain = 0;               // drop in summed squared error; 0 = the cell cannot be split
  std::vector<float> low, high;  // code vectors of the two halves
  std::vector<uint8_t> in_high;  // per member
  std::vector<double> error;     // per member, to its half's code vector
};

// Cuts a cell through its mean across its principal direction (power iteration, in float:
// only a direction, started at the member farthest from the mean). That is where 2-means would
// cut an elongated or two-cluster cell; a ± perturbation of the code vector cuts along an
// arbitrary direction and leaves Lloyd to repair it.
CellSplit splitCell(const VectorSet& vs, const size_t* members, size_t n, double cell_error) {
  using Vec = Eigen::VectorXf;
  const Eigen::Index dim = Eigen::Index(vs.dim);
  const std::vector<float> mean_vector = meanVector(vs, members, n);
  const Eigen::Map<const Vec> mean(mean_vector.data(), dim);
  auto member = [&](size_t m) { return Eigen::Map<const Vec>(vs.row(members[m]), dim); };
  CellSplit split;
  size_t far = 0;
  float far_distance = 0;
  for (size_t m = 0; m < n; ++m) {
    const float d = (member(m) - mean).squaredNorm();
    if (d > far_distance) far = m, far_distance = d;
  }
  if (far_distance == 0) return split;  // all members equal
  Vec dir = (member(far) - mean).normalized(), next(dim);
  for (int it = 0; it < kPowerIterations; ++it) {
    next.setZero();
    for (size_t m = 0; m < n; ++m) next.noalias() += ((member(m) - mean).dot(dir)) * (member(m) - mean);
    const float norm = next.norm();
    if (!(norm > 0) || !std::isfinite(norm)) break;
    dir = next / norm;
  }
  std::vector<float> proj(n);
  for (size_t m = 0; m < n; ++m) proj[m] = (member(m) - mean).dot(dir);
  const auto [lo, hi] = std::minmax_element(proj.begin(), proj.end());
  const float cut = (*lo < 0 && *hi > 0) ? 0.0f : 0.5f * (*lo + *hi);  // the mean, unless rounding put it outside
  std::vector<size_t> halves[2];
  split.in_high.resize(n);
  for (size_t m = 0; m < n; ++m) halves[split.in_high[m] = proj[m] > cut].push_back(members[m]);
  if (halves[0].empty() || halves[1].empty()) return split;
  split.low = meanVector(vs, halves[0].data(), halves[0].size());
  split.high = meanVector(vs, halves[1].data(), halves[1].size());
  split.error.resize(n);
  double total = 0;
  for (size_t m = 0; m < n; ++m)
    total += split.error[m] =
        squaredDistance(vs.row(members[m]), (split.in_high[m] ? split.high : split.low).data(), vs.dim);
  split.gain = std::max(0.0, cell_error - total);
  return split;
}

// One growth round. Splits cells in order of gain: every cell whose gain is at least half the
// best (a cell holding two clusters before one that holds one), but no fewer than a quarter of
// the codebook (so rounds, each followed by Lloyd iterations, stay few); never past
// max_codewords, never a cell whose gain is below min_gain (summed squared error), and in
// distortion-driven mode only until the summed error would meet target_sum (< 0: none).
struct Growth {
  size_t splits = 0;     // cells split
  double best_gain = 0;  // the largest gain any cell offered (split or not)
};
// The cells growCodebook splits, in order, from the splits evaluated so far (cells by_error[0 …
// evaluated), the rest having gain ≤ bound). Empty optional: undecidable without evaluating
// more, because a cell not yet evaluated could rank before the one the decision hinges on.
struct Selection {
  bool decided = false;
  std::vector<size_t> cells;
  double best_gain = 0;
  GainRange gains;  // the min_gain values that make the same selection
};
Selection selectSplits(const std::vector<CellSplit>& splits, const std::vector<size_t>& by_error, size_t evaluated,
                       double bound, size_t k_count, size_t max_codewords, double total, double target_sum,
                       double min_gain) {
  Selection sel;
  const bool all = evaluated == by_error.size();
  std::vector<size_t> order(by_error.begin(), by_error.begin() + std::ptrdiff_t(evaluated));
  // Gain descending, ties by index: the order a stable sort of all cells by gain gives.
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) {
    return splits[a].gain > splits[b].gain || (splits[a].gain == splits[b].gain && a < b);
  });
  if (order.empty() || (!all && !(splits[order[0]].gain > bound))) return sel;
  sel.best_gain = splits[order[0]].gain;
  const size_t min_splits = (k_count + 3) / 4;
  for (const size_t k : order) {
    const CellSplit& s = splits[k];
    if (k_count + sel.cells.size() >= max_codewords || (target_sum >= 0 && total <= target_sum)) break;
    if (!all && !(s.gain > bound)) return sel;  // an unevaluated cell may come first
    if (!(s.gain > 0)) break;
    if (s.gain < min_gain) {
      sel.gains.low = std::max(sel.gains.low, s.gain);  // any min_gain above this gain stops here too
      break;
    }
    sel.gains.high = std::min(sel.gains.high, s.gain);  // a min_gain above it would stop here
    if (sel.cells.size() >= min_splits && s.gain < 0.5 * sel.best_gain) break;
    sel.cells.push_back(k);
    total -= s.gain;
  }
  if (!all && sel.cells.size() == order.size()) return sel;  // ran out of evaluated cells
  sel.decided = true;
  return sel;
}

// Narrows *range to the min_gain values that choose the same cells.
void narrow(GainRange* range, const GainRange& by) {
  range->low = std::max(range->low, by.low);
  range->high = std::min(range->high, by.high);
}

Growth growCodebook(const Context& ctx, Quantization& q, size_t max_codewords, double target_sum, double min_gain,
                    GainRange* gains) {
  const size_t dim = ctx.vs.dim, k_count = codewordCount(q, dim);
  const Cells cells = cellMembers(q.assignment, k_count);
  std::vector<double> cell_error(k_count, 0.0);
  parallelFor(k_count, ctx.threads, [&](size_t k) {
    for (size_t m = 0; m < cells.size(k); ++m) cell_error[k] += q.error[cells.begin(k)[m]];
  });
  // A split's gain is at most its cell's error, so splits are evaluated lazily, in batches of
  // the cells with the largest errors, until the selection cannot change; the outcome is that
  // of evaluating every cell.
  std::vector<size_t> by_error(k_count);
  std::iota(by_error.begin(), by_error.end(), size_t(0));
  std::stable_sort(by_error.begin(), by_error.end(), [&](size_t a, size_t b) { return cell_error[a] > cell_error[b]; });
  std::vector<CellSplit> splits(k_count);
  const double total = totalError(q.error);
  Selection sel;
  for (size_t evaluated = 0; !sel.decided;) {
    const size_t next = std::min(k_count, std::max(2 * evaluated, (k_count + 3) / 2 + 16));
    parallelFor(next - evaluated, ctx.threads, [&](size_t i) {
      const size_t k = by_error[evaluated + i];
      if (cell_error[k] > 0) splits[k] = splitCell(ctx.vs, cells.begin(k), cells.size(k), cell_error[k]);
    });
    evaluated = next;
    const double bound = evaluated < k_count ? cell_error[by_error[evaluated]] : -kInf;
    sel = selectSplits(splits, by_error, evaluated, bound, k_count, max_codewords, total, target_sum, min_gain);
  }
  // Only the decided selection counts: it makes the comparisons evaluating every cell would.
  narrow(gains, sel.gains);
  q.lower.assign(q.assignment.size(), 0.0);  // the new code vectors are not under the bounds
  Growth growth;
  growth.best_gain = sel.best_gain;
  growth.splits = sel.cells.size();
  for (size_t i = 0; i < sel.cells.size(); ++i) {
    const size_t k = sel.cells[i];
    const CellSplit& s = splits[k];
    const int32_t high = int32_t(k_count + i);
    std::copy(s.low.begin(), s.low.end(), q.codebook.begin() + std::ptrdiff_t(k * dim));
    q.codebook.insert(q.codebook.end(), s.high.begin(), s.high.end());
    for (size_t m = 0; m < cells.size(k); ++m) {
      const size_t v = cells.begin(k)[m];
      if (s.in_high[m]) q.assignment[v] = high;
      q.error[v] = s.error[m];
    }
  }
  return growth;
}

Context makeContext(VectorSet vs, unsigned threads, uint64_t seed) {
  Context ctx;
  ctx.vs = vs;
  ctx.mean = meanVector(vs, nullptr, vs.count);
  ctx.threads = threads;
  ctx.projection = principalProjection(vs.data, vs.count, vs.dim, ctx.mean.data(), seed);
  if (ctx.projection.rank() > 0) {
    ctx.projected = ctx.projection.project(vs.data, vs.count, ctx.mean.data());
    // The bound prunes only where the directions hold most of the energy (smooth maps: > 90 %);
    // on data without such structure (noise-like) the full-dimension GEMM prunes better.
    double captured = 0, energy = 0;
    for (size_t v = 0; v < vs.count; ++v) captured += ctx.projected.z_norm2[v], energy += ctx.projected.norm[v] * ctx.projected.norm[v];
    if (!(captured >= kMinCapturedEnergy * energy)) {
      ctx.projection = VqProjection{};
      ctx.projected = ProjectedSet{};
    } else {
      ctx.bound = boundSide(ctx.projected, ctx.projection.rank());
    }
  }
  return ctx;
}

// Reports progress in steps (growth rounds and Lloyd iterations); `total` is an estimate that
// grows when the work outlasts it, so done ≤ total always and they meet at the end.
struct Progress {
  const std::function<void(size_t, size_t)>* callback = nullptr;
  size_t done = 0, total = 0;
  void step() {
    ++done;
    if (done >= total) total = done + std::max<size_t>(8, total / 4);
    if (callback && *callback) (*callback)(done, total);
  }
  void finish() {
    total = done;
    if (callback && *callback) (*callback)(done, total);
  }
};

// Split (LBG) initialisation: from the centroid, growth rounds each followed by a few Lloyd
// iterations on the training set. min_gain is min_split_gain scaled to the training set's share
// of the vectors (its gains are a sample of the full data's).
// *gains: narrowed to the min_gain values (as passed here) that grow the same codebook.
std::vector<float> initialCodebook(Context& training, const VqOptions& options, double min_gain, Progress& progress,
                                   GainRange* gains) {
  Quantization q;
  q.codebook = training.mean;
  q.assignment.assign(training.vs.count, 0);
  q.error.resize(training.vs.count);
  refreshErrors(training, q);
  const double target_sum = options.target_distortion * double(training.vs.count * training.vs.dim);
  while (growCodebook(training, q, options.max_codewords, target_sum, min_gain, gains).splits > 0) {
    progress.step();
    double sum = totalError(q.error);
    for (int it = 0; it < kTrainingIterations; ++it) {
      const double next = lloydIteration(training, q);
      progress.step();
      const bool converged = sum - next <= options.relative_tolerance * sum;
      sum = next;
      if (converged) break;
    }
  }
  return std::move(q.codebook);
}

// Generalised Lloyd over all vectors, in rounds. A round that may not be the last runs
// kRoundIterations; when the goal is then still unmet (above the target, below max_codewords
// without a target, or a split still earning min_split_gain) the codebook grows over all
// vectors and the next round starts. The last round runs to convergence (max_iterations), and
// the min_split_gain rule is checked once more on its converged codebook.
struct Rounds {
  Context& ctx;
  Quantization& q;
  const VqOptions& options;
  VqResult& result;
  Progress& progress;
  double scale, sum;

  bool targetAsksForMore() const { return options.target_distortion < 0 || sum > options.target_distortion / scale; }
  size_t codewords() const { return codewordCount(q, ctx.vs.dim); }

  // Up to `limit` Lloyd iterations; true when converged (or nothing left to lower).
  bool iterate(int limit) {
    for (int it = 0; it < limit; ++it) {
      if (!(sum > 0)) return true;
      Quantization previous = q;
      const double next = lloydIteration(ctx, q);
      progress.step();
      if (next > sum) {  // only rounding can do this, at convergence: keep the better state
        q = std::move(previous);
        return true;
      }
      const std::vector<size_t> sizes = cellSizes(q, codewords());
      const bool converged = sum - next <= options.relative_tolerance * sum && firstEmptyCell(sizes) == sizes.size();
      sum = next;
      result.distortion_history.push_back(sum * scale);
      ++result.lloyd_iterations;
      if (converged) return true;
    }
    return !(sum > 0);
  }

  // Grows when the goal asks for more and max_codewords allows; notes `capped` when only the
  // cap stops it. True when it grew.
  bool grow(int round) {
    if (round >= kMaxGrowthRounds || !targetAsksForMore()) return false;
    const bool gain_rule = options.min_split_gain > 0;
    narrow(&result.same_result_gains, gain_rule ? GainRange{0, kInf} : GainRange{-kInf, 0});
    if (codewords() >= options.max_codewords) {
      // Target (if any) unmet, or: does some split still earn min_split_gain?
      const bool has_target = options.target_distortion >= 0;
      if (has_target || gain_rule) {
        GainRange unused;  // this growth is only asked for its best gain, with no min_gain
        const double best_gain = gain_rule ? growCodebook(ctx, q, codewords(), -1, 0, &unused).best_gain : 0;
        result.capped = !gain_rule || best_gain >= options.min_split_gain;
        if (gain_rule)
          narrow(&result.same_result_gains, result.capped ? GainRange{-kInf, best_gain} : GainRange{best_gain, kInf});
      }
      return false;
    }
    const double target_sum = options.target_distortion < 0 ? -1 : options.target_distortion / scale;
    const Growth g =
        growCodebook(ctx, q, options.max_codewords, target_sum, options.min_split_gain, &result.same_result_gains);
    progress.step();
    return g.splits > 0;
  }

  void run(bool may_grow) {
    q.assignment.assign(ctx.vs.count, -1);
    q.error.assign(ctx.vs.count, kInf);
    assignNearest(ctx, q);
    sum = totalError(q.error);
    result.distortion_history.push_back(sum * scale);
    may_grow = may_grow && options.max_iterations > 0;
    for (int round = 0;; ++round) {
      bool converged = iterate(may_grow ? std::min(kRoundIterations, options.max_iterations) : options.max_iterations);
      if (may_grow && codewords() < options.max_codewords && targetAsksForMore()) {
        result.size_curve.emplace_back(uint32_t(codewords()), sum * scale);
        if (grow(round)) continue;
      }
      // The last round: to convergence, then the gain rule once more on the converged codebook.
      if (!converged) converged = iterate(options.max_iterations - std::min(kRoundIterations, options.max_iterations));
      if (result.size_curve.empty() || result.size_curve.back().first != codewords() ||
          result.size_curve.back().second != sum * scale)
        result.size_curve.emplace_back(uint32_t(codewords()), sum * scale);
      if (may_grow && grow(round)) continue;
      break;
    }
    result.distortion = sum * scale;
  }
};

void lloydOverAll(Context& ctx, Quantization& q, const VqOptions& options, bool may_grow, VqResult& result,
                  Progress& progress) {
  const auto start = std::chrono::steady_clock::now();
  Rounds rounds{ctx, q, options, result, progress, 1.0 / double(ctx.vs.count * ctx.vs.dim), 0};
  rounds.run(may_grow);
  result.lloyd_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

Status validate(const char* who, const float* data, size_t count, size_t dimension, const char* what) {
  auto fail = [&](const std::string& message) { return invalidArgument(std::string(who) + ": " + message); };
  if (count == 0) return fail(std::string(what) + " count is 0, expected at least 1");
  if (dimension == 0) return fail("dimension is 0, expected at least 1");
  if (count > std::numeric_limits<size_t>::max() / dimension / sizeof(float))
    return fail("count × dimension overflows");
  if (!data) return fail(std::string(what) + "s are null, expected count × dimension floats");
  for (size_t i = 0; i < count * dimension; ++i)
    if (!std::isfinite(data[i]))
      return fail(std::string(what) + " " + std::to_string(i / dimension) + " component " +
                  std::to_string(i % dimension) + " is " + std::to_string(data[i]) + ", expected finite");
  return Status::ok();
}

Status validateOptions(const char* who, const VqOptions& o) {
  auto fail = [&](const char* field, const std::string& value, const char* expected) {
    return invalidArgument(std::string(who) + ": " + field + " is " + value + ", expected " + expected);
  };
  if (o.max_codewords == 0 || o.max_codewords > uint32_t(std::numeric_limits<int32_t>::max()))
    return fail("max_codewords", std::to_string(o.max_codewords), "1 … 2147483647");
  if (!std::isfinite(o.target_distortion))
    return fail("target_distortion", std::to_string(o.target_distortion), "a finite value (< 0 for none)");
  if (o.training_vectors == 0) return fail("training_vectors", "0", "at least 1");
  if (o.max_iterations < 0) return fail("max_iterations", std::to_string(o.max_iterations), "≥ 0");
  if (!(o.relative_tolerance >= 0) || !std::isfinite(o.relative_tolerance))
    return fail("relative_tolerance", std::to_string(o.relative_tolerance), "a finite value ≥ 0");
  if (!(o.min_split_gain >= 0) || !std::isfinite(o.min_split_gain))
    return fail("min_split_gain", std::to_string(o.min_split_gain), "a finite value ≥ 0");
  return Status::ok();
}

// A seeded random subset of `wanted` < count vectors in index order (partial Fisher–Yates on
// splitmix64: the same subset on every standard library).
std::vector<float> trainingSubset(const VectorSet& vs, size_t wanted, uint64_t seed) {
  std::vector<size_t> index(vs.count);
  std::iota(index.begin(), index.end(), size_t(0));
  uint64_t state = seed;
  for (size_t i = 0; i < wanted; ++i) std::swap(index[i], index[i + splitMix64(state) % (vs.count - i)]);
  std::sort(index.begin(), index.begin() + std::ptrdiff_t(wanted));
  std::vector<float> rows(wanted * vs.dim);
  for (size_t i = 0; i < wanted; ++i) std::copy(vs.row(index[i]), vs.row(index[i]) + vs.dim, &rows[i * vs.dim]);
  return rows;
}

// Drops code vectors no vector uses (left only when re-seeding had nothing to offer them or the
// iterations ran out), keeping the rest in order, and fills in the result.
VqResult finish(Quantization& q, size_t dim, VqResult result, int reseeded) {
  const std::vector<size_t> sizes = cellSizes(q, codewordCount(q, dim));
  std::vector<int32_t> renumber(sizes.size(), -1);
  for (size_t k = 0; k < sizes.size(); ++k) {
    if (sizes[k] == 0) continue;
    renumber[k] = int32_t(result.codebook.size() / dim);
    result.codebook.insert(result.codebook.end(), &q.codebook[k * dim], &q.codebook[k * dim] + dim);
  }
  for (int32_t& a : q.assignment) a = renumber[size_t(a)];
  result.dimension = dim;
  result.assignment = std::move(q.assignment);
  result.reseeded_cells = reseeded;
  return result;
}

// The min_split_gain values whose training-set share (min_split_gain × share, as rounded) lies
// in `scaled`: narrowed by a margin far wider than that rounding, so that every gain kept
// certainly makes the same training-set decisions (a gain near an edge is merely not reused).
GainRange unscaledGains(const GainRange& scaled, double share) {
  constexpr double kMargin = 1e-9;
  GainRange r;
  if (std::isfinite(scaled.low)) r.low = scaled.low / share + kMargin * std::abs(scaled.low / share);
  if (std::isfinite(scaled.high)) r.high = scaled.high / share - kMargin * std::abs(scaled.high / share);
  return r;
}

// Steps a run is expected to take: growth rounds (a codebook grows by ¼ to 2× a round) each
// with its Lloyd iterations, then the last round's iterations over all vectors.
size_t progressEstimate(const VqOptions& options, size_t count) {
  const double codewords = double(std::max<size_t>(2, std::min<size_t>(options.max_codewords, count)));
  const size_t rounds = size_t(std::ceil(std::log(codewords) / std::log(1.5)));
  return rounds * size_t(kTrainingIterations + 1) + size_t(options.max_iterations) + size_t(kRoundIterations) + 2;
}

}  // namespace

Result<VqResult> quantizeVectors(const float* vectors, size_t count, size_t dimension, const VqOptions& options) {
  LFM_RETURN_IF_ERROR(validate("quantizeVectors", vectors, count, dimension, "vector"));
  LFM_RETURN_IF_ERROR(validateOptions("quantizeVectors", options));
  Context ctx = makeContext({vectors, count, dimension}, options.threads, options.seed);
  Quantization q;
  Progress progress{&options.progress, 0, progressEstimate(options, count)};
  VqResult result;
  if (options.training_vectors >= count) {
    q.codebook = initialCodebook(ctx, options, options.min_split_gain, progress, &result.same_result_gains);
  } else {
    const std::vector<float> subset = trainingSubset(ctx.vs, options.training_vectors, options.seed);
    Context training = makeContext({subset.data(), options.training_vectors, dimension}, options.threads, options.seed);
    const double share = double(options.training_vectors) / double(count);
    GainRange scaled;  // of the scaled gain the training set grows with
    q.codebook =
        initialCodebook(training, options, options.min_split_gain * double(options.training_vectors) / double(count),
                        progress, &scaled);
    narrow(&result.same_result_gains, unscaledGains(scaled, share));
    ctx.reseeded = training.reseeded;
  }
  lloydOverAll(ctx, q, options, true, result, progress);
  progress.finish();
  return finish(q, dimension, std::move(result), ctx.reseeded);
}

Result<VqResult> refineCodebook(const float* vectors, size_t count, size_t dimension, const float* codebook,
                                uint32_t codewords, const VqOptions& options) {
  LFM_RETURN_IF_ERROR(validate("refineCodebook", vectors, count, dimension, "vector"));
  LFM_RETURN_IF_ERROR(validate("refineCodebook", codebook, codewords, dimension, "code vector"));
  VqOptions fixed = options;
  fixed.max_codewords = codewords;  // only validated: refinement never grows
  LFM_RETURN_IF_ERROR(validateOptions("refineCodebook", fixed));
  Context ctx = makeContext({vectors, count, dimension}, options.threads, options.seed);
  Quantization q;
  q.codebook.assign(codebook, codebook + size_t(codewords) * dimension);
  VqResult result;
  Progress progress{&options.progress, 0, size_t(options.max_iterations) + 1};
  lloydOverAll(ctx, q, options, false, result, progress);
  progress.finish();
  return finish(q, dimension, std::move(result), ctx.reseeded);
}

}  // namespace lfm
