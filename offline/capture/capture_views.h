#pragma once
// Loads a capture's photographs for conversion: linear images with alpha = foreground.

#include <cstdint>
#include <functional>
#include <vector>

#include "lfmformat/status.h"
#include "offline/capture/camera.h"
#include "offline/capture/image.h"

namespace lfm {

// One input photograph: its camera and its linear image (alpha > 0.5 = foreground).
struct CaptureView {
  Camera camera;
  Image image;
};

struct CaptureLoadStats {
  uint64_t pixels = 0;             // all pixels of all images
  uint64_t foreground_pixels = 0;  // alpha > 0.5
  uint64_t non_finite_pixels = 0;  // NaN or infinite colour: masked out (made background)
  uint32_t images_with_non_finite = 0;
};

// Loads every frame's image (and mask), in parallel. A pixel with a NaN or infinite colour
// channel is masked (alpha 0) and counted rather than rejected: renderers leave the odd
// non-finite firefly in EXR files, and one bad pixel should cost its samples, not the capture.
// Errors: a missing or unreadable file, an image whose size differs from its camera's.
Result<std::vector<CaptureView>> loadCaptureViews(const std::vector<CaptureFrame>& frames, unsigned threads,
                                                  CaptureLoadStats* stats,
                                                  const std::function<void(size_t, size_t)>& progress = {});

// Masks non-finite pixels of one image; returns how many there were.
uint64_t maskNonFinitePixels(Image* image);

}  // namespace lfm
