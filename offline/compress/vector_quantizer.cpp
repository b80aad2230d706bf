#include "offline/compress/vector_quantizer.h"

#include <Eigen/Core>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numeric>
#include <string>

#include "offline/capture/parallel_for.h"
#include "offline/capture/splitmix64.h"

namespace lfm {
namespace {

constexpr size_t kBlockVectors = 256;   // vectors per distance GEMM; fixed, so results ignore the thread count
constexpr int kTrainingIterations = 6;  // Lloyd iterations on the training set after each growth round
constexpr int kPowerIterations = 6;     // for a cell's principal direction; a split needs no more precision
constexpr int kMaxGrowthRounds = 64;    // over all vectors, a bound only: a distortion-driven round meets its target
constexpr double kInf = std::numeric_limits<double>::infinity();

struct VectorSet {  // count × dim row-major floats, not owned
  const float* data = nullptr;
  size_t count = 0, dim = 0;
  const float* row(size_t i) const { return data + i * dim; }
};

struct Context {
  VectorSet vs;
  std::vector<float> mean;  // the distance GEMM works on vectors centred here, where float loses fewest digits
  unsigned threads = 0;
  int reseeded = 0;
};

// A codebook and a partition of the context's vectors; error[i] is vector i's exact squared
// distance to its code vector.
struct Quantization {
  std::vector<float> codebook;
  std::vector<int32_t> assignment;
  std::vector<double> error;
};

struct Cells {  // members of every cell, each list ascending
  std::vector<size_t> offset, members;
  size_t size(size_t k) const { return offset[k + 1] - offset[k]; }
  const size_t* begin(size_t k) const { return members.data() + offset[k]; }
};

// In double, with four partial sums in a fixed order: exact enough to judge what the GEMM cannot.
double squaredDistance(const float* a, const float* b, size_t dim) {
  double s[4] = {0, 0, 0, 0};
  size_t i = 0;
  for (; i + 4 <= dim; i += 4)
    for (size_t j = 0; j < 4; ++j) s[j] += (double(a[i + j]) - b[i + j]) * (double(a[i + j]) - b[i + j]);
  for (; i < dim; ++i) s[0] += (double(a[i]) - b[i]) * (double(a[i]) - b[i]);
  return (s[0] + s[1]) + (s[2] + s[3]);
}

double totalError(const std::vector<double>& error) {  // serial: a fixed order keeps it deterministic
  double sum = 0;
  for (const double e : error) sum += e;
  return sum;
}

size_t codewordCount(const Quantization& q, size_t dim) { return q.codebook.size() / dim; }

std::vector<float> meanVector(const VectorSet& vs, const size_t* members, size_t n) {
  std::vector<double> sum(vs.dim, 0.0);
  for (size_t m = 0; m < n; ++m) {
    const float* x = vs.row(members ? members[m] : m);
    for (size_t i = 0; i < vs.dim; ++i) sum[i] += x[i];
  }
  std::vector<float> mean(vs.dim);
  for (size_t i = 0; i < vs.dim; ++i) mean[i] = float(sum[i] / double(n));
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

// Moves every vector to its nearest code vector (ties: lowest index); assignment −1 = none yet.
void assignNearest(const Context& ctx, Quantization& q) {
  const size_t dim = ctx.vs.dim, k_count = codewordCount(q, dim);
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
  updateCentroids(ctx, q);
  ctx.reseeded += reseedEmptyCells(ctx, q);
  assignNearest(ctx, q);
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
// max_codewords, and in distortion-driven mode only until the summed error would meet
// target_sum (< 0: none). Returns how many cells it split.
size_t growCodebook(const Context& ctx, Quantization& q, size_t max_codewords, double target_sum) {
  const size_t dim = ctx.vs.dim, k_count = codewordCount(q, dim);
  const Cells cells = cellMembers(q.assignment, k_count);
  std::vector<CellSplit> splits(k_count);
  parallelFor(k_count, ctx.threads, [&](size_t k) {
    double cell_error = 0;
    for (size_t m = 0; m < cells.size(k); ++m) cell_error += q.error[cells.begin(k)[m]];
    if (cell_error > 0) splits[k] = splitCell(ctx.vs, cells.begin(k), cells.size(k), cell_error);
  });
  std::vector<size_t> order(k_count);
  std::iota(order.begin(), order.end(), size_t(0));
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return splits[a].gain > splits[b].gain; });
  double total = totalError(q.error);
  const size_t min_splits = (k_count + 3) / 4;
  size_t done = 0;
  for (const size_t k : order) {
    const CellSplit& s = splits[k];
    if (!(s.gain > 0) || k_count + done >= max_codewords || (target_sum >= 0 && total <= target_sum)) break;
    if (done >= min_splits && s.gain < 0.5 * splits[order[0]].gain) break;
    const int32_t high = int32_t(k_count + done);
    std::copy(s.low.begin(), s.low.end(), q.codebook.begin() + std::ptrdiff_t(k * dim));
    q.codebook.insert(q.codebook.end(), s.high.begin(), s.high.end());
    for (size_t m = 0; m < cells.size(k); ++m) {
      const size_t v = cells.begin(k)[m];
      if (s.in_high[m]) q.assignment[v] = high;
      q.error[v] = s.error[m];
    }
    total -= s.gain;
    ++done;
  }
  return done;
}

Context makeContext(VectorSet vs, unsigned threads) {
  Context ctx;
  ctx.vs = vs;
  ctx.mean = meanVector(vs, nullptr, vs.count);
  ctx.threads = threads;
  return ctx;
}

// Split (LBG) initialisation: from the centroid, growth rounds each followed by a few Lloyd
// iterations on the training set.
std::vector<float> initialCodebook(Context& training, const VqOptions& options) {
  Quantization q;
  q.codebook = training.mean;
  q.assignment.assign(training.vs.count, 0);
  q.error.resize(training.vs.count);
  refreshErrors(training, q);
  const double target_sum = options.target_distortion * double(training.vs.count * training.vs.dim);
  while (growCodebook(training, q, options.max_codewords, target_sum) > 0) {
    double sum = totalError(q.error);
    for (int it = 0; it < kTrainingIterations; ++it) {
      const double next = lloydIteration(training, q);
      const bool converged = sum - next <= options.relative_tolerance * sum;
      sum = next;
      if (converged) break;
    }
  }
  return std::move(q.codebook);
}

// Generalised Lloyd over all vectors. When it converges short of its goal and may grow, it
// splits cells over all vectors and iterates again.
void lloydOverAll(Context& ctx, Quantization& q, const VqOptions& options, bool may_grow, VqResult& result) {
  const double scale = 1.0 / double(ctx.vs.count * ctx.vs.dim);
  const double target_sum = options.target_distortion / scale;
  q.assignment.assign(ctx.vs.count, -1);
  q.error.assign(ctx.vs.count, kInf);
  assignNearest(ctx, q);
  double sum = totalError(q.error);
  result.distortion_history.push_back(sum * scale);
  const auto start = std::chrono::steady_clock::now();
  for (int round = 0;; ++round) {
    for (int it = 0; it < options.max_iterations && sum > 0; ++it) {
      Quantization previous = q;
      const double next = lloydIteration(ctx, q);
      if (next > sum) {  // only rounding can do this, at convergence: keep the better state
        q = std::move(previous);
        break;
      }
      const std::vector<size_t> sizes = cellSizes(q, codewordCount(q, ctx.vs.dim));
      const bool converged = sum - next <= options.relative_tolerance * sum && firstEmptyCell(sizes) == sizes.size();
      sum = next;
      result.distortion_history.push_back(sum * scale);
      ++result.lloyd_iterations;
      if (converged) break;
    }
    const size_t k_count = codewordCount(q, ctx.vs.dim);
    const bool short_of_goal = k_count < options.max_codewords && (options.target_distortion < 0 || sum > target_sum);
    if (!may_grow || options.max_iterations == 0 || round >= kMaxGrowthRounds || !short_of_goal) break;
    if (growCodebook(ctx, q, options.max_codewords, options.target_distortion < 0 ? -1 : target_sum) == 0) break;
  }
  result.lloyd_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  result.distortion = sum * scale;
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

}  // namespace

Result<VqResult> quantizeVectors(const float* vectors, size_t count, size_t dimension, const VqOptions& options) {
  LFM_RETURN_IF_ERROR(validate("quantizeVectors", vectors, count, dimension, "vector"));
  LFM_RETURN_IF_ERROR(validateOptions("quantizeVectors", options));
  Context ctx = makeContext({vectors, count, dimension}, options.threads);
  Quantization q;
  if (options.training_vectors >= count) {
    q.codebook = initialCodebook(ctx, options);
  } else {
    const std::vector<float> subset = trainingSubset(ctx.vs, options.training_vectors, options.seed);
    Context training = makeContext({subset.data(), options.training_vectors, dimension}, options.threads);
    q.codebook = initialCodebook(training, options);
    ctx.reseeded = training.reseeded;
  }
  VqResult result;
  lloydOverAll(ctx, q, options, true, result);
  return finish(q, dimension, std::move(result), ctx.reseeded);
}

Result<VqResult> refineCodebook(const float* vectors, size_t count, size_t dimension, const float* codebook,
                                uint32_t codewords, const VqOptions& options) {
  LFM_RETURN_IF_ERROR(validate("refineCodebook", vectors, count, dimension, "vector"));
  LFM_RETURN_IF_ERROR(validate("refineCodebook", codebook, codewords, dimension, "code vector"));
  VqOptions fixed = options;
  fixed.max_codewords = codewords;  // only validated: refinement never grows
  LFM_RETURN_IF_ERROR(validateOptions("refineCodebook", fixed));
  Context ctx = makeContext({vectors, count, dimension}, options.threads);
  Quantization q;
  q.codebook.assign(codebook, codebook + size_t(codewords) * dimension);
  VqResult result;
  lloydOverAll(ctx, q, options, false, result);
  return finish(q, dimension, std::move(result), ctx.reseeded);
}

}  // namespace lfm
