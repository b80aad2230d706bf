#pragma once
// Vector quantisation of light-field maps (dissertation §6.1): a codebook of code vectors and,
// for every input vector, the index of the code vector that replaces it.
//
// Initialisation: the split (LBG) algorithm on a deterministic training subset; then the
// generalised Lloyd algorithm over all vectors with squared Euclidean distance, growing the
// codebook over all vectors in rounds while the goal is unmet. The nearest-code-vector search
// prunes with lower bounds from a few principal directions and Hamerly's bound
// (vq_projection.h); every decision is by exact distance, so pruning changes no result.

#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <utility>
#include <vector>

#include "lfmformat/status.h"

namespace lfm {

struct VqOptions {
  // The codebook never has more code vectors than this (1 … 2³¹ − 1), nor more than the input
  // has distinct vectors. Without a target it has min(max_codewords, distinct vectors) (fewer
  // only when max_iterations is 0, or runs out with a cell still empty).
  uint32_t max_codewords = 256;
  // Distortion-driven mode when ≥ 0: the codebook grows (by splitting the cells whose split
  // lowers the error most) only while the mean squared error per vector component is above
  // this, so it ends near the smallest codebook that meets it. Met on all vectors, not only the
  // training subset, unless max_codewords stops the growth (or max_iterations is 0).
  // < 0: grow to max_codewords.
  double target_distortion = -1;
  // Vectors the split initialisation runs on (a seeded random subset; all when fewer). ≥ 1.
  size_t training_vectors = 16384;
  // Growth also stops when no split would lower the summed squared error (Σ over all vectors and
  // components, unweighted) by at least this: every code vector added earns at least that much.
  // A split's gain is judged as the split makes it (the cell cut through its mean across its
  // principal direction, each half at its mean), before Lloyd improves it further. Applied on
  // all vectors in every round over all vectors, the last one after it converged; during the
  // training-subset initialisation scaled by the subset's share of the vectors. Whichever of
  // target_distortion, max_codewords and this stops growth first wins. 0: no such rule; ≥ 0.
  double min_split_gain = 0;
  // Generalised Lloyd iterations over all vectors (≥ 0) in the last round. When the codebook
  // is short of the goal — above the target, short of min_split_gain's stopping point, or below
  // max_codewords because the training subset lacked distinct vectors — it grows over all
  // vectors in rounds of a couple of Lloyd iterations each, and the last round runs up to this
  // many. 0: the initial assignment only, no growth over all vectors.
  int max_iterations = 30;
  // Stop when an iteration lowers distortion by at most this fraction (≥ 0).
  double relative_tolerance = 1e-4;
  uint64_t seed = 1;
  unsigned threads = 0;  // 0 = all cores; the result does not depend on it
  // Called on the calling thread after each growth round and Lloyd iteration with done ≤ total,
  // done rising by 1 each call; total is an estimate that may rise, and equals done at the last
  // call. Does not affect the result. Empty: none.
  std::function<void(size_t done, size_t total)> progress;
};

// A range of min_split_gain values, (low, high]: the result a quantizeVectors run reports holds
// for every gain in it, so a caller searching over the gain can reuse the run instead of
// repeating it (map_quantization's price search does).
struct GainRange {
  double low = -std::numeric_limits<double>::infinity();  // exclusive
  double high = std::numeric_limits<double>::infinity();  // inclusive
  bool contains(double gain) const { return gain > low && gain <= high; }
};

struct VqResult {
  size_t dimension = 0;
  std::vector<float> codebook;      // codewords × dimension, row-major; no two equal, none unused
  std::vector<int32_t> assignment;  // per input vector: its code vector, < codewords()
  double distortion = 0;            // mean squared error per component over all vectors
  // Distortion after initialisation and after each Lloyd iteration over all vectors (never
  // increasing); lloyd_iterations + 1 entries, the last equal to distortion.
  std::vector<double> distortion_history;
  int lloyd_iterations = 0;
  double lloyd_seconds = 0;  // wall time of the Lloyd iterations (and growth) over all vectors
  int reseeded_cells = 0;    // empty cells given a new code vector, training included (diagnostic)
  // True when max_codewords stopped growth while the goal still asked for more: the target is
  // unmet (and, with min_split_gain, a split would still earn it), or without a target a split
  // would still earn min_split_gain. False in plain fixed-size mode (no target, no gain rule).
  bool capped = false;
  // (codewords, distortion over all vectors) at the end of each round over all vectors, in
  // order: before each growth over all vectors and after the last round (whose distortion is
  // `distortion`). Not at every size: rounds add many code vectors at once.
  std::vector<std::pair<uint32_t, double>> size_curve;
  // The min_split_gain values for which quantizeVectors, with the same input and every other
  // option the same, returns this result exactly: every decision the gain took part in (a split
  // chosen or refused for it, `capped`) comes out the same for all of them. Refinement: all.
  GainRange same_result_gains;

  uint32_t codewords() const { return dimension ? uint32_t(codebook.size() / dimension) : 0; }
};

// vectors: count × dimension floats, row-major, all finite. Each vector is assigned its nearest
// code vector by squared distance evaluated in double (ties: lowest index), so the final
// assignment is a nearest-neighbour partition of the final codebook. Deterministic for a given seed, whatever the
// thread count. Errors (InvalidArgument): count or dimension 0, a non-finite value,
// max_codewords 0, options out of range or non-finite.
Result<VqResult> quantizeVectors(const float* vectors, size_t count, size_t dimension, const VqOptions& options);

// The Lloyd stage alone, from a given codebook (codewords × dimension, finite): uses
// max_iterations, relative_tolerance and threads; never grows the codebook. Empty cells are
// re-seeded; code vectors that still end unused (more code vectors than distinct vectors) are
// dropped and the rest keep their order. Errors as quantizeVectors, plus codewords 0.
Result<VqResult> refineCodebook(const float* vectors, size_t count, size_t dimension, const float* codebook,
                                uint32_t codewords, const VqOptions& options);

}  // namespace lfm
