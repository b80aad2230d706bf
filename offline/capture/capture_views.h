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

// The range of CaptureLoadOptions::max_image_size besides 0 (no limit): below 16 pixels a view
// cannot resolve a triangle; the top is the loaders' own limit.
inline constexpr uint32_t kMinMaxImageSize = 16;
inline constexpr uint32_t kMaxMaxImageSize = kMaxImageDimension;

struct CaptureLoadOptions {
  unsigned threads = 0;  // 0 = all cores
  // Longest side of every image in pixels, 0 = as stored. A larger image is resized right after
  // it is decoded (limitedImageSize, resizeImage in image_resize.h), its mask with it, and its
  // camera's intrinsics are scaled to match (resizedIntrinsics); an image within it is untouched.
  uint32_t max_image_size = 0;
};

// Images of one original size and the size they were loaded at.
struct ImageSizeGroup {
  ImageSize original, loaded;
  uint32_t images = 0;
};

struct CaptureLoadStats {
  uint64_t pixels = 0;             // all pixels of all images, as loaded
  uint64_t foreground_pixels = 0;  // alpha > 0.5
  uint64_t non_finite_pixels = 0;  // NaN or infinite colour: masked out (made background)
  uint32_t images_with_non_finite = 0;
  uint32_t images = 0;
  uint32_t images_resized = 0;        // larger than max_image_size
  uint32_t max_image_size = 0;        // the limit they were loaded under, 0 = none
  std::vector<ImageSizeGroup> sizes;  // one per distinct (original, loaded) pair, in frame order
};

// Loads every frame's image (and mask), in parallel. A pixel with a NaN or infinite colour
// channel is masked (alpha 0) and counted rather than rejected: renderers leave the odd
// non-finite firefly in EXR files, and one bad pixel should cost its samples, not the capture.
// With options.max_image_size each worker resizes its image before it decodes the next, so the
// full-size images held at once are one per thread, not one per frame.
// Errors: a missing or unreadable file, an image whose size differs from its camera's.
Result<std::vector<CaptureView>> loadCaptureViews(const std::vector<CaptureFrame>& frames,
                                                  const CaptureLoadOptions& options, CaptureLoadStats* stats,
                                                  const std::function<void(size_t, size_t)>& progress = {});

// Masks non-finite pixels of one image; returns how many there were.
uint64_t maskNonFinitePixels(Image* image);

}  // namespace lfm
