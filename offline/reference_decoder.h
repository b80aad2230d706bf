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

class ReferenceDecoder {
 public:
  // Decodes every atlas to float texels (RGBA16F and RGBA8 now; BC1 when the compression stage
  // writes it). The file must pass validateLfm. Keeps a copy of what it needs.
  static Result<ReferenceDecoder> create(const LfmFile& file);

  // Linear RGB radiance of triangle `triangle` at barycentric (b1, b2) (towards corners 1 and 2),
  // seen from `eye` (world space), with the diffuse layer and terms 0 … term_count − 1.
  Rgb evaluate(uint32_t triangle, float b1, float b2, const Vec3& eye, uint32_t term_count) const;
  Rgb evaluateDiffuse(uint32_t triangle, float b1, float b2) const;
  Rgb evaluateTerm(uint32_t triangle, float b1, float b2, const Vec3& eye, uint32_t term) const;

  uint32_t termCount() const;
  const Geometry& geometry() const;

 private:
  struct Impl;
  std::shared_ptr<const Impl> impl_;
};

}  // namespace lfm
