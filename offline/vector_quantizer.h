#pragma once
// Vector quantisation of light-field maps (dissertation §6.1): a codebook of code vectors and,
// for every input vector, the index of the code vector that replaces it.
//
// Initialisation: the split (LBG) algorithm on a deterministic training subset; then the
// generalised Lloyd algorithm over all vectors with squared Euclidean distance.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "lfmformat/status.h"

namespace lfm {

struct VqOptions {
  // The codebook never has more code vectors than this (≥ 1), nor more than the input has
  // distinct vectors.
  uint32_t max_codewords = 256;
  // Distortion-driven mode when ≥ 0: the codebook grows (by splitting) only while the mean
  // squared error per vector component is above this; < 0: grow to max_codewords.
  double target_distortion = -1;
  // Vectors the split initialisation runs on (a seeded random subset; all when fewer).
  size_t training_vectors = 16384;
  int max_iterations = 30;            // generalised Lloyd iterations over all vectors
  double relative_tolerance = 1e-4;   // stop when an iteration lowers distortion by less than this fraction
  uint64_t seed = 1;
  unsigned threads = 0;  // 0 = all cores
};

struct VqResult {
  size_t dimension = 0;
  std::vector<float> codebook;      // codewords × dimension, row-major
  std::vector<int32_t> assignment;  // per input vector: its code vector, < codewords()
  double distortion = 0;            // mean squared error per component over all vectors
  // Distortion after initialisation and after each Lloyd iteration over all vectors (never
  // increasing).
  std::vector<double> distortion_history;
  int lloyd_iterations = 0;
  double lloyd_seconds = 0;  // wall time of the Lloyd iterations over all vectors

  uint32_t codewords() const { return dimension ? uint32_t(codebook.size() / dimension) : 0; }
};

// vectors: count × dimension floats, row-major, all finite. Errors (InvalidArgument): count or
// dimension 0, a non-finite value, max_codewords 0, non-finite options.
Result<VqResult> quantizeVectors(const float* vectors, size_t count, size_t dimension, const VqOptions& options);

}  // namespace lfm
