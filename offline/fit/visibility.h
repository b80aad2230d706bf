#pragma once
// Stage 2, visibility (§8.1.1): which triangles each camera sees whole. A vertex view counts only
// when every triangle of the vertex's ring is seen whole in it (the conservative rule), so that
// the resampled ring has no holes and partitions stay continuous in the surface domain.

#include <array>
#include <cstdint>
#include <functional>
#include <span>
#include <vector>

#include "lfmformat/status.h"
#include "offline/capture/camera.h"
#include "offline/capture/capture_views.h"
#include "offline/capture/image.h"
#include "offline/fit/conversion_mesh.h"

namespace lfm {

struct VisibilityOptions {
  int surface_resolution = 8;  // the node grid whose samples must all be usable
  unsigned threads = 0;        // 0 = all cores
};

class TriangleVisibility {
 public:
  TriangleVisibility() = default;
  TriangleVisibility(uint32_t view_count, uint32_t triangle_count)
      : triangle_count_(triangle_count), words_((triangle_count + 63) / 64), bits_(size_t(view_count) * words_, 0) {}

  bool visible(uint32_t view, uint32_t triangle) const {
    return (bits_[size_t(view) * words_ + triangle / 64] >> (triangle % 64)) & 1;
  }
  void set(uint32_t view, uint32_t triangle) {
    bits_[size_t(view) * words_ + triangle / 64] |= 1ull << (triangle % 64);
  }
  uint32_t viewCount() const { return words_ ? uint32_t(bits_.size() / words_) : 0; }

 private:
  uint32_t triangle_count_ = 0;
  size_t words_ = 0;
  std::vector<uint64_t> bits_;
};

// A triangle is seen whole in a view when it is front-facing (its geometric normal points to the
// camera centre), every node of its surface grid projects inside the image with its whole
// bilinear footprint on foreground pixels, and rays from the camera centre to test points
// spread over it (the corners, edges and interior, pulled 1 % towards the centroid so that they
// do not graze neighbours) reach it unoccluded. A zero-area triangle covers no pixel: only the
// image and foreground test applies to it, so that it never hides its vertices' views.
// progress(done, total) is called from worker threads as views complete (may be empty).
Result<TriangleVisibility> computeTriangleVisibility(const ConversionMesh& mesh, std::span<const CaptureView> views,
                                                     const VisibilityOptions& options,
                                                     const std::function<void(size_t, size_t)>& progress = {});

// Views in which every triangle of vertex v's ring is seen whole (ascending view order).
std::vector<uint32_t> usableViews(const ConversionMesh& mesh, const TriangleVisibility& visibility, uint32_t vertex);

// Bilinear sample of image (RGB, linear) at pixel coordinates (u, v) in the corner convention of
// docs/conventions.md (pixel centres at + 0.5), clamped to the image.
std::array<float, 3> sampleBilinear(const Image& image, double u, double v);

// True when the four pixels of the bilinear footprint at (u, v) lie inside the image and are
// foreground (alpha > 0.5).
bool footprintInForeground(const Image& image, double u, double v);

}  // namespace lfm
