#pragma once
// CPU reference decoder: evaluates the approximation an .lfm stores, for a surface point and an
// eye position, with exactly the renderer's sampling rules (docs/light-field-maps.md). Tests and
// the renderer's golden tests compare against it.

#include <array>
#include <memory>
#include <vector>

#include "lfmformat/model.h"
#include "lfmformat/status.h"

namespace lfm {

using Rgb = std::array<float, 3>;

// Sampling choices the contract leaves open (the renderer matches them):
// - Texel coordinates and filtering are computed in float, as a GPU does; the per-channel
//   scale/bias is applied after filtering (the same value up to rounding, as weights sum to 1).
// - Scale/bias: the atlas's per-tile values when it has them, else the TERM's surface or view
//   values; diffuse tiles use identity without per-tile values.
// - The diffuse layer's resolution is the diffuse tile's: S = tile_width − 2 · gutter, so that a
//   file without TERM decodes too. Surface and view maps use the TERM's resolutions.
// - An eye exactly at a vertex gives that vertex the direction 0 (its XY points are 0) instead
//   of a NaN, for either view_parameterisation (the reflection of 0 is 0).
// - view_parameterisation 1 reflects each triangle vertex's direction about that vertex's frame
//   normal (FRAM's z), then projects and interpolates as for 0 (docs/light-field-maps.md,
//   "Reflected view maps"); the choice is per term.
//
// Copies share the decoded data; every method is const and safe to call from many threads.
class ReferenceDecoder {
 public:
  // Runs validateModel (returning its error) and checkRenderableViewMapping (Unsupported for a
  // term whose view mapping is not an XY map, of the view direction or of the reflected one),
  // decodes every atlas to float RGB texels
  // (decodeAtlasRgb: RGBA16F, RGBA8 and BC1) and checks that every
  // referenced tile holds its term's map and gutter (InvalidData otherwise). Keeps a copy of
  // what it needs; the file may be dropped afterwards.
  static Result<ReferenceDecoder> create(const LfmFile& file);

  // Linear RGB radiance of triangle `triangle` (< geometry().triangleCount()) at barycentric
  // (b1, b2) (towards corners 1 and 2), seen from `eye` (world space), with the diffuse layer and
  // terms 0 … min(term_count, termCount()) − 1.
  Rgb evaluate(uint32_t triangle, float b1, float b2, const Vec3& eye, uint32_t term_count) const;
  // The diffuse layer alone (black when the file has no DIFF).
  Rgb evaluateDiffuse(uint32_t triangle, float b1, float b2) const;
  // One term's Σ over corners of surface ⊙ view (0 when term ≥ termCount()).
  Rgb evaluateTerm(uint32_t triangle, float b1, float b2, const Vec3& eye, uint32_t term) const;

  uint32_t termCount() const;
  const Geometry& geometry() const;

 private:
  ReferenceDecoder() = default;  // only create() makes one, so impl_ is never null

  struct Impl;
  std::shared_ptr<const Impl> impl_;
};

}  // namespace lfm
