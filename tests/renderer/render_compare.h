#pragma once
// Per-pixel comparison of a Vulkan frame's accumulation image with a CPU reference render.

#include <cstdint>

#include "offline/capture/image.h"
#include "renderer/renderer.h"

namespace lfm::render_testing {

struct FrameComparison {
  uint32_t interior_pixels = 0;    // compared: the reference's 3 × 3 neighbourhood all on the object
  uint32_t coverage_mismatch = 0;  // interior pixels the GPU left uncovered
  double psnr_db = 0;              // over interior pixels, sRGB-encoded [0, 1] values, peak 1
  double max_error_steps = 0;      // largest |difference| in 8-bit sRGB steps
  double max_linear_error = 0;     // largest |difference| of linear radiance (unclamped)
};

// Linear values are clamped to [0, 1] and sRGB-encoded before the PSNR and step errors, as an
// 8-bit display would show them; max_linear_error compares the raw values.
FrameComparison compareWithReference(const renderer::FrameImages& frame, const Image& reference);

}  // namespace lfm::render_testing
