#pragma once
// --quality auto (lfmconvert's default): which point of the capture's own rate–distortion curve
// to write. Every point is one allocation at one price λ (weighted sRGB error energy per byte):
// the terms, codebooks and texel formats that each remove at least λ per byte they cost. The
// search here only chooses λ; convert.cpp builds the allocations (maps, VQ, BC1, measurement).

#include <cstdint>
#include <functional>
#include <vector>

#include "lfmformat/status.h"
#include "offline/compress/compress_maps.h"

namespace lfm {

// The target: the point where one more dB would cost this fraction more bytes. Below it the
// measure against the resampled light field still gains cheaply; past it a capture's bytes go
// to the photographs' noise (incompressible, so dear) or to detail between the views that
// held-out views do not see. Measured on held-out views of the built-in scenes
// (docs/lfmconvert.md "Quality"): 0.25 stops textured surfaces short, 0.5 lets mirror-like ones
// run away, 0.35 keeps every scene but the 10-view photo-like capture within 1.5 dB of its
// uncompressed file at 1/160 of its bytes or fewer (the photo-like one: −2.3 dB, its terms
// fitting noise between few views).
inline constexpr double kAutoCostPerDb = 0.35;

// Allocations the search builds (each VQ, BC1 and a measurement) unless max_bytes makes it go on.
// Enough for a start 10⁶ off the target in cost on a power-law curve of slope −0.3 … −3
// (tests/offline/quality_auto_test.cpp); the captures measured stopped after 3–5.
inline constexpr int kAutoEvaluations = 7;

// One allocation: RatePoint's price, file_bytes, psnr_db and cost_per_db; the search sets
// within_bytes, and meets_quality where cost_per_db is near the target.
using AutoStep = RatePoint;

using AutoEvaluator = std::function<Result<AutoStep>(double price)>;

struct AutoSearch {
  std::vector<AutoStep> steps;  // in the order built
  size_t chosen = 0;
};

// The price whose cost_per_db is kAutoCostPerDb (within a factor 1.25). cost_per_db falls as the
// price rises, about as a power of it (log–log slope −1 where the allocation barely moves,
// shallower where it moves), so the price steps in log space: from the latest point along the
// secant through the latest two (slope −1 before there are two; clamped to −4 … −0.25, steps
// to ×1.25 … ×10⁶); once one point is too dear and one cheap enough, false position in
// log–log between them (Illinois: an end kept twice has its miss halved), which is exact on a
// power law. A point over max_bytes (0: none) counts as too dear and gives no slope: the step
// from it is ×8 and the bracket it closes is bisected. When none is within the bytes after the
// usual evaluations the price keeps rising ×8 (12 more at most). Deterministic: the prices
// tried depend only on the points evaluated. start_price ≤ 0 or not finite starts at 1.
Result<AutoSearch> searchCostPerDb(const AutoEvaluator& evaluate, double start_price, uint64_t max_bytes);

}  // namespace lfm
