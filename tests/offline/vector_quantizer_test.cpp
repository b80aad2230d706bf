#include "offline/compress/vector_quantizer.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <set>
#include <thread>
#include <vector>

namespace lfm {
namespace {

// Test data from a fixed generator, so every standard library sees the same vectors.
struct Rng {
  uint64_t state;
  uint64_t next() {
    uint64_t z = (state += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  double uniform() { return double(next() >> 11) * 0x1.0p-53; }  // [0, 1)
  double normal() {
    const double u1 = 1.0 - uniform(), u2 = uniform();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(6.283185307179586 * u2);
  }
};

struct Clusters {
  size_t dim = 0;
  std::vector<float> data;     // count × dim
  std::vector<int> label;      // generating cluster per vector
  std::vector<double> centre;  // clusters × dim
};

// Vectors interleaved over the clusters (label i % clusters); centres drawn in [−extent, extent]^dim
// and redrawn until all pairs are at least min_separation apart.
Clusters gaussianClusters(int clusters, int per_cluster, size_t dim, double extent, double min_separation, double sigma,
                          uint64_t seed) {
  Rng rng{seed};
  Clusters c;
  c.dim = dim;
  c.centre.resize(size_t(clusters) * dim);
  for (int k = 0; k < clusters; ++k) {
    for (bool separated = false; !separated;) {
      for (size_t i = 0; i < dim; ++i) c.centre[size_t(k) * dim + i] = extent * (2 * rng.uniform() - 1);
      separated = true;
      for (int j = 0; j < k; ++j) {
        double d = 0;
        for (size_t i = 0; i < dim; ++i)
          d += std::pow(c.centre[size_t(k) * dim + i] - c.centre[size_t(j) * dim + i], 2);
        separated = separated && std::sqrt(d) >= min_separation;
      }
    }
  }
  for (int v = 0; v < clusters * per_cluster; ++v) {
    const int k = v % clusters;
    c.label.push_back(k);
    for (size_t i = 0; i < dim; ++i) c.data.push_back(float(c.centre[size_t(k) * dim + i] + sigma * rng.normal()));
  }
  return c;
}

std::vector<float> uniformData(size_t count, size_t dim, uint64_t seed) {
  Rng rng{seed};
  std::vector<float> data(count * dim);
  for (float& x : data) x = float(rng.uniform());
  return data;
}

double distance2(const float* a, const float* b, size_t dim) {
  double s = 0;
  for (size_t i = 0; i < dim; ++i) s += (double(a[i]) - b[i]) * (double(a[i]) - b[i]);
  return s;
}

VqResult quantize(const std::vector<float>& data, size_t dim, const VqOptions& options) {
  Result<VqResult> result = quantizeVectors(data.data(), data.size() / dim, dim, options);
  EXPECT_TRUE(result.isOk()) << result.status().toString();
  return result.isOk() ? std::move(result).value() : VqResult{};
}

// The contract every result must keep: sizes, every code vector used and distinct, history
// non-increasing and ending at distortion, distortion equal to the recomputed mean squared error,
// and (brute force, when check_nearest) each vector's code vector a nearest one.
void expectValidResult(const VqResult& r, const std::vector<float>& data, size_t dim, bool check_nearest = true) {
  const size_t count = data.size() / dim, k_count = r.codewords();
  ASSERT_EQ(r.dimension, dim);
  ASSERT_GE(k_count, 1u);
  ASSERT_EQ(r.codebook.size(), k_count * dim);
  ASSERT_EQ(r.assignment.size(), count);
  std::vector<size_t> used(k_count, 0);
  double sum = 0;
  for (size_t v = 0; v < count; ++v) {
    ASSERT_GE(r.assignment[v], 0);
    ASSERT_LT(size_t(r.assignment[v]), k_count);
    ++used[size_t(r.assignment[v])];
    const double assigned = distance2(&data[v * dim], &r.codebook[size_t(r.assignment[v]) * dim], dim);
    sum += assigned;
    if (!check_nearest) continue;
    double nearest = std::numeric_limits<double>::infinity();
    for (size_t k = 0; k < k_count; ++k)
      nearest = std::min(nearest, distance2(&data[v * dim], &r.codebook[k * dim], dim));
    ASSERT_LE(assigned, nearest * (1 + 1e-9)) << "vector " << v << " is not at a nearest code vector";
  }
  for (size_t k = 0; k < k_count; ++k) EXPECT_GT(used[k], 0u) << "code vector " << k << " unused";
  std::set<std::vector<float>> distinct;
  for (size_t k = 0; k < k_count; ++k)
    distinct.emplace(r.codebook.begin() + long(k * dim), r.codebook.begin() + long((k + 1) * dim));
  EXPECT_EQ(distinct.size(), k_count) << "two code vectors are equal";
  ASSERT_EQ(r.distortion_history.size(), size_t(r.lloyd_iterations) + 1);
  for (size_t i = 1; i < r.distortion_history.size(); ++i)
    EXPECT_LE(r.distortion_history[i], r.distortion_history[i - 1]) << "distortion rose at iteration " << i;
  EXPECT_EQ(r.distortion_history.back(), r.distortion);
  EXPECT_NEAR(r.distortion, sum / double(count * dim), 1e-9 * r.distortion + 1e-300);
}

void expectBitwiseEqual(const VqResult& a, const VqResult& b) {
  ASSERT_EQ(a.codebook.size(), b.codebook.size());
  EXPECT_EQ(std::memcmp(a.codebook.data(), b.codebook.data(), a.codebook.size() * sizeof(float)), 0);
  EXPECT_EQ(a.assignment, b.assignment);
  EXPECT_EQ(a.distortion_history, b.distortion_history);
}

TEST(VectorQuantizer, RecoversWellSeparatedClusters) {
  // Several seeds and both initialisation paths: a split that lands two code vectors on one
  // cluster and one on two clusters is a local minimum Lloyd cannot leave.
  for (uint64_t seed = 1; seed <= 6; ++seed) {
    for (size_t training : {size_t(1) << 20, size_t(120)}) {
      SCOPED_TRACE("seed " + std::to_string(seed) + ", training vectors " + std::to_string(training));
      const Clusters c = gaussianClusters(5, 200, 8, 10.0, 8.0, 0.5, seed);
      VqOptions options;
      options.max_codewords = 5;
      options.training_vectors = training;
      options.seed = seed;
      const VqResult r = quantize(c.data, c.dim, options);
      expectValidResult(r, c.data, c.dim);
      ASSERT_EQ(r.codewords(), 5u);
      // The partition is the generating one: one code vector per cluster, a bijection.
      std::vector<int> code_of_label(5, -1);
      std::set<int> codes;
      for (size_t v = 0; v < c.label.size(); ++v) {
        int& code = code_of_label[size_t(c.label[v])];
        if (code < 0) code = r.assignment[v], codes.insert(code);
        ASSERT_EQ(r.assignment[v], code) << "vector " << v << " left its cluster";
      }
      EXPECT_EQ(codes.size(), 5u);
      // Each code vector is near its cluster's centre: the mean of 200 draws is within
      // ~σ·√(8/200) = 0.1 of it.
      for (int k = 0; k < 5; ++k) {
        const double d =
            std::sqrt(distance2(&r.codebook[size_t(code_of_label[size_t(k)]) * 8],
                                std::vector<float>(c.centre.begin() + k * 8, c.centre.begin() + k * 8 + 8).data(), 8));
        EXPECT_LT(d, 0.3) << "cluster " << k;
      }
    }
  }
}

TEST(VectorQuantizer, DistortionNeverIncreasesOnRandomData) {
  const std::vector<float> data = uniformData(4000, 12, 7);
  VqOptions options;
  options.max_codewords = 40;
  options.training_vectors = 500;
  options.relative_tolerance = 0;  // iterate as far as it goes
  options.max_iterations = 60;
  const VqResult r = quantize(data, 12, options);
  expectValidResult(r, data, 12);
  EXPECT_EQ(r.codewords(), 40u);
  EXPECT_GE(r.lloyd_iterations, 5);
  EXPECT_LT(r.distortion, r.distortion_history.front());
}

// Three groups far apart and unbalanced, each with fine structure: 1500 vectors near +1e4 and
// 750 near −1e4 (clusters of scale 1, noise 1e-2), 750 near 0 (clusters of scale 1e-3, noise
// 1e-6). Centred on the mean, every vector has ‖x‖² ≈ 1e8 × dim, so float's
// ‖x‖² − 2x·c + ‖c‖² cannot tell a group's code vectors apart; only exact re-checks can.
struct DynamicRangeData {
  std::vector<float> data, centres;  // centres: 16 per group, 48 × dim
};
DynamicRangeData hugeDynamicRange(size_t dim) {
  Rng rng{11};
  DynamicRangeData d;
  const double offset[3] = {1e4, -1e4, 0}, scale[3] = {1, 1, 1e-3}, noise[3] = {1e-2, 1e-2, 1e-6};
  for (int g = 0; g < 3; ++g)
    for (int k = 0; k < 16; ++k)
      for (size_t i = 0; i < dim; ++i)
        d.centres.push_back(float(offset[g] * (1 + 0.01 * double(i)) + scale[g] * (2 * rng.uniform() - 1)));
  for (int v = 0; v < 3000; ++v) {
    const int g = v % 4 < 2 ? 0 : v % 4 == 2 ? 1 : 2, k = int(rng.next() % 16);
    for (size_t i = 0; i < dim; ++i)
      d.data.push_back(float(d.centres[(size_t(g) * 16 + size_t(k)) * dim + i] + noise[g] * rng.normal()));
  }
  return d;
}

TEST(VectorQuantizer, DistortionNeverIncreasesOnHugeDynamicRange) {
  const size_t dim = 16;
  const DynamicRangeData d = hugeDynamicRange(dim);
  VqOptions options;
  options.max_codewords = 64;
  options.relative_tolerance = 0;
  options.max_iterations = 40;
  const VqResult r = quantize(d.data, dim, options);
  expectValidResult(r, d.data, dim);
  EXPECT_EQ(r.codewords(), 64u);
  // From the generating centres every group keeps its code vectors, the small one included.
  const Result<VqResult> refined = refineCodebook(d.data.data(), 3000, dim, d.centres.data(), 48, options);
  ASSERT_TRUE(refined.isOk()) << refined.status().toString();
  expectValidResult(refined.value(), d.data, dim);
  EXPECT_EQ(refined.value().codewords(), 48u);
}

TEST(VectorQuantizer, DistortionNeverIncreasesWithManyNearTies) {
  // Corners of the unit cube, each copied many times with perturbations at float's last
  // digits: many vectors are (nearly) equidistant from several code vectors.
  Rng rng{5};
  const size_t dim = 6, count = 3000;
  std::vector<float> data(count * dim);
  for (size_t v = 0; v < count; ++v)
    for (size_t i = 0; i < dim; ++i)
      data[v * dim + i] = float(rng.next() & 1) + (rng.next() % 4 == 0 ? float(1e-7 * rng.normal()) : 0.0f);
  VqOptions options;
  options.max_codewords = 10;
  options.relative_tolerance = 0;
  options.max_iterations = 50;
  const VqResult r = quantize(data, dim, options);
  expectValidResult(r, data, dim);
  EXPECT_EQ(r.codewords(), 10u);
}

TEST(VectorQuantizer, TiesGoToTheLowestIndex) {
  // Exact ties (small integers, so every distance is exact). (0,0) is at distance 1 from code
  // vectors 1 and 2 and farther from 0: it goes to 1. Then (0,0) at distance 1 from all three.
  const std::vector<float> data = {0, 0, 5, 5, 1, 0, -1, 0};
  const std::vector<float> codebook = {5, 5, 1, 0, -1, 0};
  VqOptions options;
  options.max_iterations = 0;  // the assignment alone
  Result<VqResult> r = refineCodebook(data.data(), 4, 2, codebook.data(), 3, options);
  ASSERT_TRUE(r.isOk()) << r.status().toString();
  EXPECT_EQ(r.value().assignment, (std::vector<int32_t>{1, 0, 1, 2}));

  const std::vector<float> square = {0, 0, 0, 1, 1, 0, 0, -1};
  const std::vector<float> equidistant = {0, 1, 1, 0, 0, -1};
  Result<VqResult> s = refineCodebook(square.data(), 4, 2, equidistant.data(), 3, options);
  ASSERT_TRUE(s.isOk()) << s.status().toString();
  EXPECT_EQ(s.value().assignment, (std::vector<int32_t>{0, 0, 1, 2}));
}

TEST(VectorQuantizer, SameSeedGivesBitwiseSameResultWhateverTheThreads) {
  const Clusters c = gaussianClusters(30, 200, 20, 5.0, 0.0, 1.0, 3);  // overlapping: many reassignments
  VqOptions options;
  options.max_codewords = 48;
  options.training_vectors = 1000;
  options.seed = 42;
  options.threads = 1;
  const VqResult one = quantize(c.data, c.dim, options);
  expectValidResult(one, c.data, c.dim);
  expectBitwiseEqual(one, quantize(c.data, c.dim, options));
  for (unsigned threads : {2u, 3u, 0u}) {
    SCOPED_TRACE("threads " + std::to_string(threads));
    options.threads = threads;
    expectBitwiseEqual(one, quantize(c.data, c.dim, options));
  }
  options.target_distortion = 0.5;  // the distortion-driven path too
  options.threads = 1;
  const VqResult driven = quantize(c.data, c.dim, options);
  options.threads = 2;
  expectBitwiseEqual(driven, quantize(c.data, c.dim, options));
  // And where rounding is at its worst: many exact re-checks, sums over a huge range.
  const DynamicRangeData d = hugeDynamicRange(16);
  VqOptions wide;
  wide.max_codewords = 64;
  wide.threads = 1;
  const VqResult wide_one = quantize(d.data, 16, wide);
  wide.threads = 2;
  expectBitwiseEqual(wide_one, quantize(d.data, 16, wide));
}

TEST(VectorQuantizer, DuplicateHeavyDataReducesTheCodebook) {
  const size_t dim = 5;
  const float distinct[3][dim] = {{1, 2, 3, 4, 5}, {-1, 0.5f, 0, 0, 1e-3f}, {100, -100, 7, 7, 7}};
  Rng rng{9};
  std::vector<float> data;
  std::vector<int> which;
  for (int v = 0; v < 10000; ++v) {
    which.push_back(int(rng.next() % 3));
    data.insert(data.end(), distinct[which.back()], distinct[which.back()] + dim);
  }
  for (double target : {-1.0, 0.0}) {
    for (size_t training : {size_t(16384), size_t(100)}) {
      SCOPED_TRACE("target " + std::to_string(target) + ", training " + std::to_string(training));
      VqOptions options;
      options.max_codewords = 64;
      options.target_distortion = target;
      options.training_vectors = training;
      const VqResult r = quantize(data, dim, options);
      expectValidResult(r, data, dim);
      ASSERT_EQ(r.codewords(), 3u);
      EXPECT_EQ(r.distortion, 0.0);
      for (size_t v = 0; v < which.size(); ++v)
        ASSERT_EQ(std::memcmp(&r.codebook[size_t(r.assignment[v]) * dim], distinct[which[v]], sizeof(distinct[0])), 0);
    }
  }
}

TEST(VectorQuantizer, RareVectorsMissedByTheTrainingSubsetStillGetCodeVectors) {
  // 16 training vectors out of 5002 almost surely miss the two rare vectors: the codebook
  // must grow over all vectors to reach min(max_codewords, distinct vectors).
  std::vector<float> data;
  for (int v = 0; v < 5000; ++v) data.insert(data.end(), {1, 1, 1});
  data.insert(data.end(), {9, 9, 9, -4, 0, 4});
  for (double target : {-1.0, 0.0}) {
    VqOptions options;
    options.max_codewords = 8;
    options.training_vectors = 16;
    options.target_distortion = target;
    const VqResult r = quantize(data, 3, options);
    expectValidResult(r, data, 3);
    EXPECT_EQ(r.codewords(), 3u);
    EXPECT_EQ(r.distortion, 0.0);
  }
}

TEST(VectorQuantizer, AllZeroInputGivesOneCodeVector) {
  const std::vector<float> data(100 * 7, 0.0f);
  VqOptions options;
  options.max_codewords = 16;
  const VqResult r = quantize(data, 7, options);
  expectValidResult(r, data, 7);
  ASSERT_EQ(r.codewords(), 1u);
  EXPECT_EQ(r.codebook, std::vector<float>(7, 0.0f));
  EXPECT_EQ(r.distortion, 0.0);
}

TEST(VectorQuantizer, SingleVector) {
  const std::vector<float> data = {0.25f, -3, 1e-20f, 7};
  for (double target : {-1.0, 0.0, 1.0}) {
    VqOptions options;
    options.target_distortion = target;
    const VqResult r = quantize(data, 4, options);
    expectValidResult(r, data, 4);
    EXPECT_EQ(r.codebook, data);
    EXPECT_EQ(r.assignment, std::vector<int32_t>{0});
    EXPECT_EQ(r.distortion, 0.0);
  }
}

// Twenty clusters of different spreads, overlapping: no codebook size is natural.
Clusters mixedClusters() {
  Clusters c = gaussianClusters(20, 200, 8, 4.0, 0.0, 1.0, 21);
  Rng rng{22};
  std::vector<double> spread(20);
  for (double& s : spread) s = 0.1 + rng.uniform();
  for (size_t v = 0; v < c.label.size(); ++v)
    for (size_t i = 0; i < 8; ++i) {
      float& x = c.data[v * 8 + i];
      const double centre = c.centre[size_t(c.label[v]) * 8 + i];
      x = float(centre + (x - centre) * spread[size_t(c.label[v])]);
    }
  return c;
}

TEST(VectorQuantizer, MeetsTheDistortionTargetOnAllVectors) {
  const Clusters c = mixedClusters();
  VqOptions options;
  options.max_codewords = 4096;
  options.training_vectors = 500;  // a subset: the target holds on all vectors nonetheless
  VqOptions single;
  single.max_codewords = 1;
  const VqResult one = quantize(c.data, 8, single);  // its distortion is the data's variance
  uint32_t previous = 0;
  for (double fraction : {2.0, 0.25, 0.0625, 0.03}) {
    SCOPED_TRACE("target " + std::to_string(fraction) + " × variance");
    options.target_distortion = fraction * one.distortion;
    const VqResult r = quantize(c.data, 8, options);
    expectValidResult(r, c.data, 8);
    EXPECT_LE(r.distortion, options.target_distortion);
    EXPECT_GT(r.codewords(), previous) << "a smaller target must need more code vectors";
    if (fraction > 1) {
      EXPECT_EQ(r.codewords(), 1u);
    }
    previous = r.codewords();
  }
}

TEST(VectorQuantizer, StopsAtTheSmallestCodebookMeetingTheTarget) {
  // Seven tight clusters (σ² = 0.25 per component): seven code vectors meet 0.3, six cannot, and
  // eight are not needed; doubling would give eight.
  const Clusters c = gaussianClusters(7, 300, 6, 10.0, 8.0, 0.5, 4);
  VqOptions options;
  options.target_distortion = 0.3;
  for (size_t training : {size_t(16384), size_t(400)}) {
    options.training_vectors = training;
    const VqResult r = quantize(c.data, c.dim, options);
    expectValidResult(r, c.data, c.dim);
    EXPECT_EQ(r.codewords(), 7u) << "training " << training;
    EXPECT_LE(r.distortion, 0.3);
  }
}

TEST(VectorQuantizer, LessEnergyGetsASmallerCodebook) {
  // The property distortion-driven map quantisation relies on: higher PCA terms carry less
  // energy and must get smaller codebooks at the same target by themselves.
  const Clusters c = mixedClusters();
  VqOptions options;
  options.max_codewords = 4096;
  options.target_distortion = 0.2;  // about a hundred code vectors at full scale
  const VqResult full = quantize(c.data, 8, options);
  uint32_t previous = full.codewords();
  for (float scale : {0.3f, 0.1f}) {
    std::vector<float> scaled = c.data;
    for (float& x : scaled) x *= scale;
    const VqResult r = quantize(scaled, 8, options);
    expectValidResult(r, scaled, 8);
    EXPECT_LE(r.distortion, options.target_distortion);
    EXPECT_LT(r.codewords(), previous) << "scale " << scale;
    previous = r.codewords();
  }
}

TEST(VectorQuantizer, DistortionTargetStopsAtMaxCodewords) {
  const std::vector<float> data = uniformData(2000, 4, 13);
  VqOptions options;
  options.max_codewords = 16;
  options.target_distortion = 0;  // unreachable with 16 code vectors
  const VqResult r = quantize(data, 4, options);
  expectValidResult(r, data, 4);
  EXPECT_EQ(r.codewords(), 16u);
  EXPECT_GT(r.distortion, 0.0);
}

TEST(VectorQuantizer, EmptyCellsAreReseeded) {
  // A codebook with a code vector far from all data and a duplicate: both cells start empty.
  const Clusters c = gaussianClusters(3, 100, 4, 10.0, 8.0, 0.5, 8);
  std::vector<float> codebook(c.centre.begin(), c.centre.end());
  codebook.insert(codebook.end(), {1000, 1000, 1000, 1000});
  codebook.insert(codebook.end(), codebook.begin(), codebook.begin() + 4);
  VqOptions options;
  options.max_iterations = 20;
  Result<VqResult> r = refineCodebook(c.data.data(), 300, 4, codebook.data(), 5, options);
  ASSERT_TRUE(r.isOk()) << r.status().toString();
  expectValidResult(r.value(), c.data, 4);
  EXPECT_EQ(r.value().codewords(), 5u);
  EXPECT_GE(r.value().reseeded_cells, 2);
  Result<VqResult> three = refineCodebook(c.data.data(), 300, 4, codebook.data(), 3, options);
  ASSERT_TRUE(three.isOk());
  EXPECT_LT(r.value().distortion, three.value().distortion) << "re-seeded cells must lower distortion";

  // More code vectors than distinct vectors: the extra ones are dropped, the rest keep order.
  const std::vector<float> two = {1, 1, 2, 2, 1, 1, 2, 2};
  const std::vector<float> four = {0, 0, 1, 1, 5, 5, 3, 3};
  Result<VqResult> dropped = refineCodebook(two.data(), 4, 2, four.data(), 4, options);
  ASSERT_TRUE(dropped.isOk());
  expectValidResult(dropped.value(), two, 2);
  EXPECT_EQ(dropped.value().codewords(), 2u);
  EXPECT_EQ(dropped.value().distortion, 0.0);
}

TEST(VectorQuantizer, MoreCodeVectorsThanClustersWithOutliersUsesThemAll) {
  // Three tight clusters and five far outliers the training subset misses: asking for twelve
  // code vectors must give twelve, each with vectors.
  Clusters c = gaussianClusters(3, 1000, 4, 10.0, 8.0, 0.1, 10);
  for (int o = 0; o < 5; ++o) c.data.insert(c.data.end(), {float(300 + 50 * o), -200, float(7 * o), 90});
  VqOptions options;
  options.max_codewords = 12;
  options.training_vectors = 200;
  const VqResult r = quantize(c.data, 4, options);
  expectValidResult(r, c.data, 4);
  EXPECT_EQ(r.codewords(), 12u);
}

TEST(VectorQuantizer, RejectsBadInput) {
  const std::vector<float> good(8, 1.0f);
  auto expectError = [](const Result<VqResult>& r, const std::string& words) {
    ASSERT_FALSE(r.isOk()) << "expected an error naming " << words;
    EXPECT_EQ(r.status().code(), StatusCode::InvalidArgument);
    EXPECT_NE(r.status().message().find(words), std::string::npos) << r.status().message();
  };
  expectError(quantizeVectors(good.data(), 0, 2, {}), "count is 0");
  expectError(quantizeVectors(good.data(), 4, 0, {}), "dimension is 0");
  expectError(quantizeVectors(nullptr, 4, 2, {}), "null");
  std::vector<float> bad = good;
  bad[7] = std::numeric_limits<float>::quiet_NaN();
  expectError(quantizeVectors(bad.data(), 4, 2, {}), "vector 3 component 1");
  bad[7] = std::numeric_limits<float>::infinity();
  expectError(quantizeVectors(bad.data(), 4, 2, {}), "vector 3 component 1");
  VqOptions o;
  o.max_codewords = 0;
  expectError(quantizeVectors(good.data(), 4, 2, o), "max_codewords");
  o = {};
  o.target_distortion = std::numeric_limits<double>::quiet_NaN();
  expectError(quantizeVectors(good.data(), 4, 2, o), "target_distortion");
  o.target_distortion = std::numeric_limits<double>::infinity();
  expectError(quantizeVectors(good.data(), 4, 2, o), "target_distortion");
  o = {};
  o.relative_tolerance = -1;
  expectError(quantizeVectors(good.data(), 4, 2, o), "relative_tolerance");
  o = {};
  o.max_iterations = -1;
  expectError(quantizeVectors(good.data(), 4, 2, o), "max_iterations");
  o = {};
  o.training_vectors = 0;
  expectError(quantizeVectors(good.data(), 4, 2, o), "training_vectors");
  o = {};
  o.min_split_gain = -1;
  expectError(quantizeVectors(good.data(), 4, 2, o), "min_split_gain");
  o.min_split_gain = std::numeric_limits<double>::infinity();
  expectError(quantizeVectors(good.data(), 4, 2, o), "min_split_gain");
  expectError(refineCodebook(good.data(), 4, 2, good.data(), 0, {}), "code vector count is 0");
  expectError(refineCodebook(good.data(), 4, 2, bad.data(), 4, {}), "code vector 3 component 1");
}

// Smooth fields (low-frequency cosines over 64 nodes × 3 channels = 192 components, the shape
// of light-field maps) of 12 "materials" with per-vector variation, log-normal magnitudes and
// white noise: dimension ≥ 64, so the search runs on the principal-direction bound.
std::vector<float> smoothMaps(size_t count, uint64_t seed, size_t nodes = 64) {
  Rng rng{seed};
  const size_t basis = 10, dim = nodes * 3;
  std::vector<double> proto(12 * basis * 3);
  for (double& p : proto) p = rng.normal();
  std::vector<float> data(count * dim);
  for (size_t v = 0; v < count; ++v) {
    const size_t m = rng.next() % 12;
    const double magnitude = std::exp(rng.normal());
    std::vector<double> coef(basis * 3);
    for (size_t j = 0; j < coef.size(); ++j) coef[j] = proto[m * basis * 3 + j] + 0.3 * rng.normal();
    for (size_t n = 0; n < nodes; ++n)
      for (size_t c = 0; c < 3; ++c) {
        double x = 0;
        for (size_t j = 0; j < basis; ++j) x += coef[j * 3 + c] * std::cos(3.14159 * double(j) * double(n) / double(nodes)) / double(1 + j);
        data[v * dim + n * 3 + c] = float(magnitude * (x + 0.02 * rng.normal()));
      }
  }
  return data;
}

TEST(VectorQuantizer, BoundedSearchFindsTheNearestCodeVectorInHighDimension) {
  // Brute force checks every vector's code vector is a nearest one (expectValidResult): the
  // pruning must never skip a closer code vector, in both modes and from a given codebook.
  const size_t dim = 192;
  const std::vector<float> data = smoothMaps(1500, 31);
  for (double target : {-1.0, 0.02}) {
    SCOPED_TRACE("target " + std::to_string(target));
    VqOptions options;
    options.max_codewords = target < 0 ? 200 : 4096;
    options.target_distortion = target;
    options.training_vectors = 1000;
    const VqResult r = quantize(data, dim, options);
    expectValidResult(r, data, dim);
    if (target >= 0) {
      EXPECT_LE(r.distortion, target);
      EXPECT_FALSE(r.capped);
    }
  }
  const Result<VqResult> refined = refineCodebook(data.data(), 1500, dim, data.data(), 150, {});
  ASSERT_TRUE(refined.isOk()) << refined.status().toString();
  expectValidResult(refined.value(), data, dim);
}

TEST(VectorQuantizer, HighDimensionResultIsTheSameOnOneTwoAndThreeThreads) {
  const size_t dim = 192;
  const std::vector<float> data = smoothMaps(2500, 32);
  for (double target : {-1.0, 0.01}) {
    SCOPED_TRACE("target " + std::to_string(target));
    VqOptions options;
    options.max_codewords = target < 0 ? 200 : 4096;
    options.target_distortion = target;
    options.training_vectors = 800;  // growth over all vectors too
    options.threads = 1;
    const VqResult one = quantize(data, dim, options);
    expectValidResult(one, data, dim, false);
    for (unsigned threads : {2u, 3u}) {
      SCOPED_TRACE("threads " + std::to_string(threads));
      options.threads = threads;
      const VqResult other = quantize(data, dim, options);
      expectBitwiseEqual(one, other);
      EXPECT_EQ(one.size_curve, other.size_curve);
      EXPECT_EQ(one.capped, other.capped);
    }
  }
}

TEST(VectorQuantizer, HugeDynamicRangeInHighDimension) {
  const size_t dim = 96;
  const DynamicRangeData d = hugeDynamicRange(dim);
  VqOptions options;
  options.max_codewords = 64;
  options.threads = 1;
  const VqResult r = quantize(d.data, dim, options);
  expectValidResult(r, d.data, dim);
  EXPECT_EQ(r.codewords(), 64u);
  options.threads = 3;
  expectBitwiseEqual(r, quantize(d.data, dim, options));
  const Result<VqResult> refined = refineCodebook(d.data.data(), 3000, dim, d.centres.data(), 48, options);
  ASSERT_TRUE(refined.isOk()) << refined.status().toString();
  expectValidResult(refined.value(), d.data, dim);
  EXPECT_EQ(refined.value().codewords(), 48u);
}

TEST(VectorQuantizer, HardCasesInHighDimension) {
  const size_t dim = 408;
  {  // all equal
    std::vector<float> data;
    for (int v = 0; v < 500; ++v)
      for (size_t i = 0; i < dim; ++i) data.push_back(float(i) * 0.01f - 1);
    VqOptions options;
    options.max_codewords = 64;
    const VqResult r = quantize(data, dim, options);
    expectValidResult(r, data, dim);
    EXPECT_EQ(r.codewords(), 1u);
    EXPECT_EQ(r.distortion, 0.0);
    EXPECT_FALSE(r.capped);
  }
  {  // five distinct vectors, 64 code vectors allowed, with and without a target
    const std::vector<float> distinct = smoothMaps(5, 33, dim / 3);
    std::vector<float> data;
    for (int v = 0; v < 2000; ++v) {
      const size_t which = size_t(v * 7 % 5);
      data.insert(data.end(), distinct.begin() + long(which * dim), distinct.begin() + long((which + 1) * dim));
    }
    for (double target : {-1.0, 0.0}) {
      VqOptions options;
      options.max_codewords = 64;
      options.target_distortion = target;
      options.training_vectors = 100;
      const VqResult r = quantize(data, dim, options);
      expectValidResult(r, data, dim);
      EXPECT_EQ(r.codewords(), 5u);
      EXPECT_EQ(r.distortion, 0.0);
    }
  }
}

TEST(VectorQuantizer, DimensionOne) {
  Rng rng{34};
  std::vector<float> data;
  for (int v = 0; v < 3000; ++v) data.push_back(float(int(rng.next() % 10) * 10) + float(rng.normal()));
  VqOptions options;
  options.max_codewords = 10;
  const VqResult r = quantize(data, 1, options);
  expectValidResult(r, data, 1);
  EXPECT_EQ(r.codewords(), 10u);
  EXPECT_LT(r.distortion, 1.5);  // one code vector per integer cluster of variance 1
}

// Seven tight clusters (σ = 0.5 in 6 dimensions: within-cluster summed error ≈ 300 × 6 × 0.25
// = 450 each, and splitting one lowers it by ≈ 2/π of that, < 300), centres ≥ 8 apart (a merged
// pair costs ≥ 300 × 16 / 2 · … ≫ 1000): a gain floor of 1000 keeps exactly the seven.
TEST(VectorQuantizer, MinSplitGainStopsGrowthWhenSplitsEarnTooLittle) {
  const Clusters c = gaussianClusters(7, 300, 6, 10.0, 8.0, 0.5, 4);
  for (size_t training : {size_t(16384), size_t(400)}) {
    SCOPED_TRACE("training " + std::to_string(training));
    VqOptions options;
    options.max_codewords = 64;
    options.training_vectors = training;
    options.min_split_gain = 1000;
    const VqResult r = quantize(c.data, c.dim, options);
    expectValidResult(r, c.data, c.dim);
    EXPECT_EQ(r.codewords(), 7u);
    EXPECT_FALSE(r.capped);
    // With a target met earlier, the target stops it first.
    VqOptions loose = options;
    loose.target_distortion = 1e9;
    EXPECT_EQ(quantize(c.data, c.dim, loose).codewords(), 1u);
    // A cap below seven: capped, since splits still earn more than the floor.
    VqOptions capped = options;
    capped.max_codewords = 4;
    const VqResult rc = quantize(c.data, c.dim, capped);
    EXPECT_EQ(rc.codewords(), 4u);
    EXPECT_TRUE(rc.capped);
    // A floor above any split's gain: a single code vector.
    VqOptions huge = options;
    huge.min_split_gain = 1e12;
    EXPECT_EQ(quantize(c.data, c.dim, huge).codewords(), 1u);
  }
}

TEST(VectorQuantizer, ZeroMinSplitGainChangesNothing) {
  const std::vector<float> data = smoothMaps(1200, 35);
  for (double target : {-1.0, 0.02}) {
    VqOptions options;
    options.max_codewords = target < 0 ? 100 : 4096;
    options.target_distortion = target;
    options.training_vectors = 400;
    const VqResult plain = quantize(data, 192, options);
    options.min_split_gain = 0;
    expectBitwiseEqual(plain, quantize(data, 192, options));
    // The floor applies over all vectors: every split it allows must have earned it, so a floor
    // at 0+ (the smallest positive) changes nothing either on data with no exact duplicates.
    options.min_split_gain = std::numeric_limits<double>::denorm_min();
    EXPECT_EQ(quantize(data, 192, options).codewords(), plain.codewords());
  }
}

TEST(VectorQuantizer, CappedSaysWhetherTheCapStoppedGrowth) {
  const std::vector<float> data = uniformData(2000, 4, 13);
  VqOptions options;
  options.max_codewords = 16;
  EXPECT_FALSE(quantize(data, 4, options).capped) << "fixed-size mode has no goal beyond the cap";
  options.target_distortion = 0;  // unreachable
  const VqResult r = quantize(data, 4, options);
  EXPECT_TRUE(r.capped);
  EXPECT_EQ(r.codewords(), 16u);
  options.target_distortion = 1.0;  // met by one code vector (variance 1/12)
  EXPECT_FALSE(quantize(data, 4, options).capped);
  options.target_distortion = -1;
  options.min_split_gain = 1e-6;  // every split earns that: the cap stops growth
  EXPECT_TRUE(quantize(data, 4, options).capped);
}

// same_result_gains promises that every gain in it gives the same run: checked by running at a
// sweep of gains, on both initialisation paths, capped and not, and at the range's own edges.
TEST(VectorQuantizer, EveryGainInTheSameResultRangeGivesTheSameResult) {
  const std::vector<float> data = smoothMaps(600, 38);
  for (size_t training : {size_t(16384), size_t(400)}) {
    for (uint32_t cap : {16u, 4096u}) {
      SCOPED_TRACE("training " + std::to_string(training) + ", cap " + std::to_string(cap));
      VqOptions options;
      options.max_codewords = cap;
      options.target_distortion = 0;
      options.training_vectors = training;
      int inside = 0;
      for (double gain = 1e-3; gain < 1e3; gain *= 6) {
        options.min_split_gain = gain;
        const VqResult r = quantize(data, 192, options);
        const GainRange range = r.same_result_gains;
        ASSERT_TRUE(range.contains(gain)) << gain;
        const double above_low = std::nextafter(range.low, std::numeric_limits<double>::infinity());
        const std::vector<double> probes = {range.high, above_low, gain * 1.0001, gain / 1.0001};
        for (const double probe : probes) {
          if (!std::isfinite(probe) || !(probe > 0) || !range.contains(probe) || probe == gain) continue;
          SCOPED_TRACE("gain " + std::to_string(gain) + ", probe " + std::to_string(probe));
          VqOptions other = options;
          other.min_split_gain = probe;
          const VqResult again = quantize(data, 192, other);
          expectBitwiseEqual(r, again);
          EXPECT_EQ(r.capped, again.capped);
          ++inside;
        }
      }
      EXPECT_GT(inside, 10) << "the ranges should hold more than the gain they were run at";
    }
  }
}

TEST(VectorQuantizer, SizeCurveEndsAtTheResult) {
  const std::vector<float> data = smoothMaps(3000, 36);
  VqOptions options;
  options.target_distortion = 0.01;
  options.max_codewords = 4096;
  options.training_vectors = 500;  // too few: growth over all vectors, several rounds
  const VqResult r = quantize(data, 192, options);
  expectValidResult(r, data, 192, false);
  ASSERT_FALSE(r.size_curve.empty());
  EXPECT_EQ(r.size_curve.back().first, r.codewords());
  EXPECT_EQ(r.size_curve.back().second, r.distortion);
  for (size_t i = 1; i < r.size_curve.size(); ++i) {
    EXPECT_GT(r.size_curve[i].first, r.size_curve[i - 1].first);
    EXPECT_LT(r.size_curve[i].second, r.size_curve[i - 1].second);
  }
  EXPECT_GE(r.size_curve.size(), 2u) << "500 training vectors should not have met the target on all";
}

TEST(VectorQuantizer, ProgressIsMonotoneEndsAtTotalAndChangesNothing) {
  const std::vector<float> data = smoothMaps(2000, 37);
  VqOptions options;
  options.target_distortion = 0.02;
  options.max_codewords = 4096;
  options.training_vectors = 600;
  const VqResult plain = quantize(data, 192, options);
  std::vector<std::pair<size_t, size_t>> calls;
  const std::thread::id caller = std::this_thread::get_id();
  bool same_thread = true;
  options.progress = [&](size_t done, size_t total) {
    calls.emplace_back(done, total);
    same_thread = same_thread && std::this_thread::get_id() == caller;
  };
  options.threads = 2;
  expectBitwiseEqual(plain, quantize(data, 192, options));
  EXPECT_TRUE(same_thread);
  ASSERT_GE(calls.size(), 3u);
  for (size_t i = 0; i < calls.size(); ++i) {
    EXPECT_LE(calls[i].first, calls[i].second);
    if (i > 0) {
      EXPECT_GE(calls[i].first, calls[i - 1].first);
    }
  }
  EXPECT_EQ(calls.back().first, calls.back().second);
  calls.clear();
  const Result<VqResult> refined = refineCodebook(data.data(), 2000, 192, plain.codebook.data(), plain.codewords(), options);
  ASSERT_TRUE(refined.isOk());
  ASSERT_FALSE(calls.empty());
  EXPECT_EQ(calls.back().first, calls.back().second);
}

#if defined(__SANITIZE_ADDRESS__)
constexpr size_t kThroughputShrink = 10;  // sanitizers slow everything down about tenfold
#else
constexpr size_t kThroughputShrink = 1;
#endif

// Prints Lloyd iterations per second over all vectors (not a tight assertion: shared
// machines); sanitizer builds run a tenth of the vectors and only check that it works.
TEST(VectorQuantizer, ReportsLloydThroughput) {
  struct Case {
    size_t count, dim;
    uint32_t codewords;
  };
  for (const Case& c : {Case{30000 / kThroughputShrink, 63, 256}, Case{5000 / kThroughputShrink, 3072, 64}}) {
    const Clusters data =
        gaussianClusters(int(c.codewords) * 2, int(c.count / (c.codewords * 2)) + 1, c.dim, 1.0, 0.0, 1.0, 17);
    const std::vector<float> vectors(data.data.begin(), data.data.begin() + long(c.count * c.dim));
    double rate[2] = {0, 0};
    VqResult results[2];
    for (int t = 0; t < 2; ++t) {
      VqOptions options;
      options.max_codewords = c.codewords;
      options.training_vectors = 4096;
      options.max_iterations = 5;
      options.relative_tolerance = 0;
      options.threads = t == 0 ? 1 : 0;
      results[t] = quantize(vectors, c.dim, options);
      ASSERT_GE(results[t].lloyd_iterations, 1);
      rate[t] = results[t].lloyd_iterations / results[t].lloyd_seconds;
    }
    expectBitwiseEqual(results[0], results[1]);
    std::printf(
        "[ lloyd    ] %zu vectors × %zu, %u code vectors, %d iterations: %.2f it/s on 1 thread, %.2f it/s on "
        "%u threads (×%.2f)\n",
        c.count, c.dim, c.codewords, results[0].lloyd_iterations, rate[0], rate[1],
        std::max(1u, std::thread::hardware_concurrency()), rate[1] / rate[0]);
  }
}

}  // namespace
}  // namespace lfm
