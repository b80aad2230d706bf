#pragma once
// Terms by need (issue 19, item 3): how many of a segment's terms a frame draws, from how many
// pixels the segment can cover and how much its terms add per pixel. Pure functions, no Vulkan.
//
// The rule. Dropping terms k … n − 1 of a segment (n = its stored term count) changes each of its
// pixels by about tail_k = Σ_{j ≥ k} a_j in linear light, where a_j is term j's mean absolute
// value per pixel (SegmentTermStats::amplitude). In what the viewer shows (× exposure, then the
// sRGB curve, 8 bits) that is steps_k = 255 · |sRGB(L) − sRGB(L ∓ tail_k)| at the segment's
// diffuse level L (the larger of the two sides), so the same linear change counts more on a dark
// segment than on a bright one. The segment covers at most P pixels (projectedBoxPixels). The
// frame draws the fewest terms k whose tail passes both limits (TermLodLimits):
//  - per pixel, steps_k ≤ max_steps (default 1 level, the display's own quantum): whatever the
//    segment's size, no pixel is expected to move by more than that, which bounds the error
//    against the full render (about 20 log10(255 / max_steps) dB or better, 48 dB for 1 level);
//  - over the segment, P · steps_k ≤ pixel_steps ("pixel-steps": one pixel off by one level is
//    1): what depends on size. A small or distant segment (small P) drops its weak trailing
//    terms, a near or large one keeps even those.
// Nothing here knows a scene: amplitudes and levels are measured from the file's own maps
// (term_stats.h).

#include <cstdint>
#include <vector>

#include "lfmformat/model.h"
#include "renderer/view_camera.h"

namespace lfm::renderer {

// What the rule needs of one segment, measured at load (term_stats.h).
struct SegmentTermStats {
  float diffuse_level = 0;       // mean of its diffuse layer, linear (0 … 1 when not overexposed)
  std::vector<float> amplitude;  // [term]: mean |term| per pixel, linear; one entry per file term
};

// The limits of the rule above.
struct TermLodLimits {
  // Over a segment's projected box: a 128 × 128 patch off by one level. A segment covering
  // 300,000 pixels (an object framed in 1024 × 768) then keeps any tail above 0.05 levels per
  // pixel, one of 16,000 pixels (the same object four times as far) drops a tail below 1 level.
  double pixel_steps = 16384;
  double max_steps = 1;  // per pixel, 8-bit sRGB levels
};

// Pixels the box's projection can cover: the area of the bounding rectangle of its 8 projected
// corners, clipped to the image. Infinity when a corner is not in front of the eye (camera z ≤ 0:
// the box reaches the eye plane, so its projection is unbounded) or a coordinate is not finite.
double projectedBoxPixels(const ViewCamera& camera, const Vec3& bounds_min, const Vec3& bounds_max);

// 8-bit sRGB levels (0 … 255 scale, fractional) between linear `level` and level ± `change`,
// the larger side, each clamped to [0, 1] as the resolve does.
double srgbSteps(double level, double change);

// Terms to draw for a segment with `stored_terms` terms (SEGM) covering up to `pixels` pixels:
// the fewest k ≤ stored_terms whose tail passes both limits (see above), with L and tail_k
// scaled by `exposure`; stored_terms when pixels is not finite. Terms past amplitude's size count
// as 0. Never more than stored_terms; monotone: more pixels or lower limits never draw fewer.
uint32_t termLodCount(const SegmentTermStats& stats, uint32_t stored_terms, double pixels, double exposure,
                      const TermLodLimits& limits);

}  // namespace lfm::renderer
