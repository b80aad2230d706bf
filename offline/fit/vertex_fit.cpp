#include "offline/fit/vertex_fit.h"

#include <time.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <mutex>

#include "lfmformat/check.h"
#include "offline/capture/parallel_for.h"
#include "offline/capture/splitmix64.h"
#include "offline/fit/factor_nmf.h"
#include "offline/fit/factor_pca.h"
#include "offline/fit/randomized_svd.h"
#include "offline/fit/resample.h"

namespace lfm {
namespace {

struct ChannelSet {
  std::array<ChannelFactors, 3> channel;
};

double threadCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}

// Summed from every worker thread, hence atomic nanoseconds.
struct CpuAccumulator {
  std::atomic<int64_t> nanoseconds{0};
  void add(double seconds) { nanoseconds += int64_t(seconds * 1e9); }
  double seconds() const { return 1e-9 * double(nanoseconds.load()); }
};

struct CpuClocks {
  CpuAccumulator resample, factor, svd;
};

// One SplitMix64 step from x: a well-mixed function of x, so nearby vertices get unrelated seeds.
uint64_t mix(uint64_t x) { return splitMix64(x); }

ChannelSet factorVertex(const VertexLightField& field, int terms, uint32_t vertex, TermMethod method,
                        const VertexFitOptions& options) {
  ChannelSet out;
  for (int c = 0; c < 3; ++c) {
    const uint64_t seed = mix(options.seed ^ mix(uint64_t(vertex) * 3 + c));
    if (method == TermMethod::Pca) {
      PcaOptions pca;
      pca.max_terms = terms;
      pca.precision = options.precision;
      pca.seed = seed;
      out.channel[c] = factorPca(field.samples[c], field.interpolation, pca);
    } else {
      NmfOptions nmf;
      nmf.terms = terms;
      nmf.precision = options.precision;
      nmf.seed = seed;
      out.channel[c] = factorNmf(field.samples[c], field.interpolation, nmf);
    }
  }
  return out;
}

// Total error energy of the three channels with k terms.
double channelEnergy(const ChannelSet& set, int k) {
  double total = 0;
  for (const ChannelFactors& f : set.channel) {
    if (f.error_energy.empty()) continue;
    total += f.error_energy[std::min<size_t>(k, f.error_energy.size() - 1)];
  }
  return total;
}

void storeFactors(const ChannelSet& set, int terms, int grid, VertexFit* out) {
  const int rows = out->rows;
  out->terms = terms;
  out->base.assign(size_t(rows) * 3, 0.0f);
  out->u.assign(size_t(terms) * rows * 3, 0.0f);
  out->v.assign(size_t(terms) * grid * 3, 0.0f);
  for (int c = 0; c < 3; ++c) {
    const ChannelFactors& f = set.channel[c];
    for (int r = 0; r < rows && r < f.base.size(); ++r) out->base[size_t(r) * 3 + c] = f.base[r];
    for (int k = 0; k < terms && k < int(f.u.size()); ++k) {
      for (int r = 0; r < rows; ++r) out->u[(size_t(k) * rows + r) * 3 + c] = f.u[k][r];
      for (int n = 0; n < grid; ++n) out->v[(size_t(k) * grid + n) * 3 + c] = f.v[k][n];
    }
  }
}

// Error energies with 0 … K terms; for NMF each k is its own factorisation.
std::vector<double> energyCurve(const VertexLightField& field, uint32_t vertex, TermMethod method,
                                const VertexFitOptions& options, std::vector<ChannelSet>* sets) {
  const int max_terms = options.max_terms;
  std::vector<double> energy;
  if (method == TermMethod::Pca) {
    sets->push_back(factorVertex(field, max_terms, vertex, method, options));
    for (int k = 0; k <= max_terms; ++k) energy.push_back(channelEnergy(sets->back(), k));
  } else {
    // The base layer (row minimum) is the same for every K.
    for (int k = 1; k <= std::max(1, max_terms); ++k) sets->push_back(factorVertex(field, k, vertex, method, options));
    energy.push_back(channelEnergy((*sets)[0], 0));
    for (int k = 1; k <= max_terms; ++k) energy.push_back(channelEnergy((*sets)[k - 1], k));
  }
  return energy;
}

// Factorises the resampled field and keeps the chosen term count's factors.
void factorAndSelect(const VertexLightField& field, uint32_t vertex, const VertexFitOptions& options,
                     VertexFit* result) {
  const int grid = options.view_resolution * options.view_resolution;
  result->seen = true;
  result->entries = 3.0 * result->rows * grid;
  std::vector<ChannelSet> sets;
  result->energy = energyCurve(field, vertex, options.method, options, &sets);
  const int chosen = chooseTermCount(result->energy, result->entries, options.max_error, options.min_term_gain);
  // PCA is progressive: its one K-term set serves every k. NMF has one set per k ≥ 1.
  const ChannelSet& kept = options.method == TermMethod::Pca ? sets[0] : sets[std::max(0, chosen - 1)];
  storeFactors(kept, chosen, grid, result);
  if (options.method == TermMethod::Nmf && options.keep_alternatives) {
    for (int k = 1; k < chosen; ++k) {
      VertexFit fewer;
      fewer.rows = result->rows;
      storeFactors(sets[size_t(k - 1)], k, grid, &fewer);
      result->alternatives.push_back({std::move(fewer.base), std::move(fewer.u), std::move(fewer.v)});
    }
    // 0 terms: the base layer, the same for every k (the row minimum).
    result->alternatives.insert(result->alternatives.begin(), {result->base, {}, {}});
  }
  double slope = 0;
  for (const float x : result->base) slope += srgbSlopeSquared(x);
  result->srgb_weight = result->base.empty() ? 1.0 : slope / double(result->base.size());
}

// The baseline's cost only: a randomised truncated SVD of each channel's dense, centred matrix.
void baselineSvd(const VertexLightField& field, uint32_t vertex, const VertexFitOptions& options) {
  for (int c = 0; c < 3; ++c) {
    Eigen::MatrixXf dense = denseMatrix(field.samples[c], field.interpolation);
    dense.colwise() -= dense.rowwise().mean();
    TruncatedSvd svd = randomizedSvd(dense, std::max(1, options.max_terms), 5, 2, options.seed + vertex);
    (void)svd;
  }
}

// Resamples and factorises one vertex.
VertexFit fitVertex(const ConversionMesh& mesh, const std::vector<CaptureView>& views,
                    const TriangleVisibility& visibility, uint32_t vertex, const VertexFitOptions& options,
                    CpuClocks* cpu) {
  const int s = options.surface_resolution;
  VertexFit result;
  result.rows = int(mesh.ring_offsets[vertex + 1] - mesh.ring_offsets[vertex]) * surfaceNodeCount(s);
  std::vector<uint32_t> usable = usableViews(mesh, visibility, vertex);
  result.view_count = usable.size();
  if (usable.empty()) {
    result.base.assign(size_t(result.rows) * 3, 0.0f);
    return result;
  }
  double start = threadCpuSeconds();
  ResampleOptions resample;
  resample.surface_resolution = s;
  resample.view_resolution = options.view_resolution;
  ResampledVertex resampled = resampleVertex(mesh, vertex, views, std::move(usable), resample);
  result.view_set = resampled.kind;
  double now = threadCpuSeconds();
  cpu->resample.add(now - start);
  start = now;

  factorAndSelect(resampled.field, vertex, options, &result);
  cpu->factor.add(threadCpuSeconds() - start);
  if (options.compare_methods) {
    std::vector<ChannelSet> other_sets;
    const TermMethod other = options.method == TermMethod::Pca ? TermMethod::Nmf : TermMethod::Pca;
    result.other_energy = energyCurve(resampled.field, vertex, other, options, &other_sets);
  }
  if (options.baseline_svd) {
    start = threadCpuSeconds();
    baselineSvd(resampled.field, vertex, options);
    cpu->svd.add(threadCpuSeconds() - start);
  }
  return result;
}

}  // namespace

double srgbSlopeSquared(double x) {
  x = std::clamp(x, 0.0, 1.0);
  // The curve's linear segment ends at 0.0031308; above, 1.055 · x^(1/2.4) − 0.055.
  const double slope = x <= 0.0031308 ? 12.92 : 1.055 / 2.4 * std::pow(x, 1.0 / 2.4 - 1.0);
  return slope * slope;
}

void truncateFit(VertexFit* fit, int terms, int view_resolution) {
  terms = std::clamp(terms, 0, fit->terms);
  if (terms == fit->terms) return;
  if (!fit->alternatives.empty()) {
    VertexFit::Factors& alternative = fit->alternatives[size_t(terms)];
    fit->base = std::move(alternative.base);
    fit->u = std::move(alternative.u);
    fit->v = std::move(alternative.v);
    fit->alternatives.clear();
  } else {
    fit->u.resize(size_t(terms) * fit->rows * 3);
    fit->v.resize(size_t(terms) * view_resolution * view_resolution * 3);
  }
  fit->terms = terms;
}

int chooseTermCount(const std::vector<double>& energy, double entries, double max_error, double min_term_gain) {
  const double target_energy = max_error * max_error * entries;
  int k = 0;
  while (k + 1 < int(energy.size())) {
    if (energy[k] <= target_energy) break;
    const double gain = energy[k] - energy[k + 1];
    if (!(gain > min_term_gain * energy[k])) break;
    ++k;
  }
  return k;
}

std::vector<VertexFit> fitVertices(const ConversionMesh& mesh, const std::vector<CaptureView>& views,
                                   const TriangleVisibility& visibility, const VertexFitOptions& options,
                                   const std::function<void(size_t, size_t)>& progress, VertexFitCpu* cpu) {
  LFM_CHECK(options.shares > 0 && options.share < options.shares);
  const uint32_t vertex_count = mesh.vertexCount();
  std::vector<VertexFit> results(vertex_count);
  const size_t count = vertex_count > options.share ? (vertex_count - options.share - 1) / options.shares + 1 : 0;
  CpuClocks clocks;
  std::atomic<size_t> done{0};
  std::mutex progress_mutex;
  parallelFor(count, options.threads, [&](size_t i) {
    const uint32_t v = options.share + uint32_t(i) * options.shares;
    results[v] = fitVertex(mesh, views, visibility, v, options, &clocks);
    const size_t finished = ++done;
    if (progress && (finished % 64 == 0 || finished == count)) {
      std::lock_guard lock(progress_mutex);
      progress(finished, count);
    }
  });
  if (cpu) *cpu = {clocks.resample.seconds(), clocks.factor.seconds(), clocks.svd.seconds()};
  return results;
}

}  // namespace lfm
