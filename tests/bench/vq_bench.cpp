// Hand-run benchmark of quantizeVectors (not built by CMake) on data shaped like the light-field
// maps of a ~15k-triangle conversion (surface resolution 16, view resolution 32):
//   diffuse  14 700 × 408   (one surface map per triangle)
//   surface  44 000 × 408   (one per triangle corner, term 1)
//   view      7 400 × 3072  (one per vertex)
// Each workload runs distortion-driven (max 4096 code vectors, target a fixed fraction of the
// data's variance) and at a fixed codebook size, so quality compares both ways: distortion at
// equal size and size at equal target. Build from the repository root, e.g.
//   g++ -O2 -g -std=c++20 -I. -isystem /usr/include/eigen3 tests/bench/vq_bench.cpp
//       offline/compress/vector_quantizer.cpp lfmformat/status.cpp -lpthread -o /tmp/vq_bench
// (add -DLFM_VQ_BENCH_OLD to build against a vector_quantizer.cpp without the rate hooks, to
// time an older version in the same session). Usage:
//   vq_bench [diffuse|surface|view|all] [threads (0 = all)] [repetitions] [scale (0…1]]
// scale shrinks the vector counts for a quick look. Prints one line per run, then medians.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <string>
#include <vector>

#include "offline/capture/splitmix64.h"
#include "offline/compress/vector_quantizer.h"

namespace {

using lfm::splitMix64;

struct Rng {
  uint64_t state;
  double uniform() { return double(splitMix64(state) >> 11) * 0x1p-53; }
  double normal() {
    const double u1 = 1.0 - uniform(), u2 = uniform();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(6.283185307179586 * u2);
  }
};

// Smooth fields over `nodes` sample positions (u, v) ∈ [0, 1]², 3 channels: each vector is a
// "material" prototype (one of `materials`, coefficients of low-frequency cosines, decaying with
// frequency) plus a per-vector perturbation of the same basis, scaled by a log-normal magnitude
// (maps of dark and bright surfaces differ by ~2 decades), plus white noise of 2 % of that
// magnitude (photographic noise the fit keeps). Signed, like PCA terms.
std::vector<float> smoothFields(size_t count, const std::vector<std::pair<double, double>>& nodes, size_t materials,
                                uint64_t seed) {
  constexpr int kFreq = 5;  // cos(πau)cos(πbv), a + b < kFreq: 15 basis functions
  std::vector<std::vector<double>> basis;
  std::vector<double> decay;
  for (int a = 0; a < kFreq; ++a)
    for (int b = 0; a + b < kFreq; ++b) {
      std::vector<double> f;
      for (const auto& [u, v] : nodes) f.push_back(std::cos(M_PI * a * u) * std::cos(M_PI * b * v));
      basis.push_back(f);
      decay.push_back(1.0 / (1.0 + a * a + b * b));
    }
  const size_t nb = basis.size(), dim = nodes.size() * 3;
  Rng rng{seed};
  std::vector<double> proto(materials * nb * 3);
  for (size_t m = 0; m < materials; ++m)
    for (size_t j = 0; j < nb; ++j)
      for (size_t c = 0; c < 3; ++c) proto[(m * nb + j) * 3 + c] = rng.normal() * decay[j];
  std::vector<float> data(count * dim);
  std::vector<double> coef(nb * 3);
  for (size_t v = 0; v < count; ++v) {
    const size_t m = size_t(rng.uniform() * double(materials));
    const double magnitude = std::exp(1.0 * rng.normal());
    for (size_t j = 0; j < nb * 3; ++j) coef[j] = proto[m * nb * 3 + j] + 0.3 * rng.normal() * decay[j / 3];
    for (size_t n = 0; n < nodes.size(); ++n)
      for (size_t c = 0; c < 3; ++c) {
        double x = 0;
        for (size_t j = 0; j < nb; ++j) x += coef[j * 3 + c] * basis[j][n];
        data[v * dim + n * 3 + c] = float(magnitude * (x + 0.02 * rng.normal()));
      }
  }
  return data;
}

std::vector<std::pair<double, double>> triangleNodes(int s) {  // s(s+1)/2 nodes inside a triangle
  std::vector<std::pair<double, double>> nodes;
  for (int i = 0; i < s; ++i)
    for (int j = 0; i + j < s; ++j) nodes.emplace_back((i + 0.5) / s, (j + 0.5) / s);
  return nodes;
}

std::vector<std::pair<double, double>> gridNodes(int n) {
  std::vector<std::pair<double, double>> nodes;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) nodes.emplace_back((i + 0.5) / n, (j + 0.5) / n);
  return nodes;
}

double variance(const std::vector<float>& data, size_t dim) {
  const size_t count = data.size() / dim;
  double total = 0;
  for (size_t i = 0; i < dim; ++i) {
    double s = 0, s2 = 0;
    for (size_t v = 0; v < count; ++v) s += data[v * dim + i], s2 += double(data[v * dim + i]) * data[v * dim + i];
    total += s2 / double(count) - (s / double(count)) * (s / double(count));
  }
  return total / double(dim);
}

struct Sample {
  double seconds, distortion;
  uint32_t codewords;
};

Sample runOnce(const std::vector<float>& data, size_t dim, uint32_t codewords, double target, unsigned threads,
               const char* label) {
  lfm::VqOptions options;
  options.max_codewords = codewords;
  options.target_distortion = target;
  options.threads = threads;
  // Overrides for trying defaults: VQ_TRAINING (training_vectors), VQ_TOL (relative_tolerance).
  if (const char* t = std::getenv("VQ_TRAINING")) options.training_vectors = size_t(std::atol(t));
  if (const char* t = std::getenv("VQ_TOL")) options.relative_tolerance = std::atof(t);
  const std::clock_t cpu_start = std::clock();
  const auto start = std::chrono::steady_clock::now();
  const lfm::Result<lfm::VqResult> r = lfm::quantizeVectors(data.data(), data.size() / dim, dim, options);
  const double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const double cpu = double(std::clock() - cpu_start) / CLOCKS_PER_SEC;  // all threads: steadier on a shared machine
  if (!r.isOk()) {
    std::printf("error: %s\n", r.status().toString().c_str());
    std::exit(1);
  }
  const lfm::VqResult& v = r.value();
  std::printf("  %-8s %6zu × %4zu  K %4u (max %4u, target %.4g): %.2f s (CPU %.2f s), Lloyd %d it in %.2f s, distortion %.5g",
              label, data.size() / dim, dim, v.codewords(), codewords, target, total, cpu, v.lloyd_iterations,
              v.lloyd_seconds, v.distortion);
#ifndef LFM_VQ_BENCH_OLD
  std::printf(", capped %d, %zu rounds", int(v.capped), v.size_curve.size());
#endif
  std::printf("\n");
  std::fflush(stdout);
  return {total, v.distortion, v.codewords()};
}

double median(std::vector<double> x) {
  std::sort(x.begin(), x.end());
  return x.size() % 2 ? x[x.size() / 2] : 0.5 * (x[x.size() / 2 - 1] + x[x.size() / 2]);
}

void workload(const std::string& name, unsigned threads, int reps, double scale) {
  size_t count;
  std::vector<std::pair<double, double>> nodes;
  if (name == "diffuse") count = 14700, nodes = triangleNodes(16);
  else if (name == "surface") count = 44000, nodes = triangleNodes(16);
  else count = 7400, nodes = gridNodes(32);
  count = std::max<size_t>(1, size_t(double(count) * scale));
  const size_t dim = nodes.size() * 3;
  const std::vector<float> data = smoothFields(count, nodes, 64, name == "surface" ? 23 : name == "view" ? 29 : 17);
  const double var = variance(data, dim);
  // Target 1 % of the variance: of the order of the real groups' (a few thousand code vectors).
  const double target = 0.01 * var;
  std::printf("%s: %zu × %zu, variance %.5g, threads %u\n", name.c_str(), count, dim, var, threads);
  std::vector<double> t_target, t_fixed;
  Sample s_target{}, s_fixed{};
  for (int r = 0; r < reps; ++r) {
    s_target = runOnce(data, dim, 4096, target, threads, "target");
    t_target.push_back(s_target.seconds);
    s_fixed = runOnce(data, dim, 1024, -1, threads, "fixed");
    t_fixed.push_back(s_fixed.seconds);
  }
  std::printf("RESULT %s target: median %.2f s, K %u, distortion %.5g | fixed 1024: median %.2f s, distortion %.5g\n",
              name.c_str(), median(t_target), s_target.codewords, s_target.distortion, median(t_fixed),
              s_fixed.distortion);
}

}  // namespace

int main(int argc, char** argv) {
  const std::string which = argc > 1 ? argv[1] : "all";
  const unsigned threads = argc > 2 ? unsigned(std::atoi(argv[2])) : 0;
  const int reps = argc > 3 ? std::max(1, std::atoi(argv[3])) : 3;
  const double scale = argc > 4 ? std::clamp(std::atof(argv[4]), 1e-3, 1.0) : 1.0;
  for (const char* name : {"diffuse", "surface", "view"})
    if (which == "all" || which == name) workload(name, threads, reps, scale);
}
