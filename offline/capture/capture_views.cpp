#include "offline/capture/capture_views.h"

#include <atomic>
#include <cmath>
#include <mutex>
#include <string>

#include "offline/capture/image_resize.h"
#include "offline/capture/parallel_for.h"

namespace lfm {
namespace {

bool sameSize(ImageSize a, ImageSize b) { return a.width == b.width && a.height == b.height; }

// One frame's image, masked, checked against its camera, non-finite pixels masked, and resized to
// the limit with its camera; what it found goes into *stats (pixels, foreground, non-finite).
Status loadView(const CaptureFrame& frame, uint32_t max_image_size, CaptureView* view, CaptureLoadStats* stats) {
  LFM_ASSIGN_OR_RETURN(Image image, loadImage(frame.image_path));
  if (!frame.mask_path.empty()) LFM_RETURN_IF_ERROR(applyMask(frame.mask_path, &image));
  const CameraIntrinsics& k = frame.camera.intrinsics;
  if (image.width != k.width || image.height != k.height) {
    return {StatusCode::InvalidData, frame.image_path + ": image is " + std::to_string(image.width) + "x" +
                                         std::to_string(image.height) + ", its camera says " + std::to_string(k.width) +
                                         "x" + std::to_string(k.height)};
  }
  // Before resizing: a NaN would spread through the filter to its neighbours.
  stats->non_finite_pixels = maskNonFinitePixels(&image);
  stats->images_with_non_finite = stats->non_finite_pixels > 0;
  view->camera = frame.camera;
  const ImageSize loaded = limitedImageSize({image.width, image.height}, max_image_size);
  if (!sameSize(loaded, {image.width, image.height})) {
    LFM_RETURN_IF_ERROR(resizeImage(&image, loaded.width, loaded.height));
    view->camera.intrinsics = resizedIntrinsics(k, loaded.width, loaded.height);
  }
  stats->pixels = uint64_t(image.width) * image.height;
  for (size_t p = 3; p < image.rgba.size(); p += 4) stats->foreground_pixels += image.rgba[p] > 0.5f;
  view->image = std::move(image);
  return Status::ok();
}

void addSize(ImageSize original, ImageSize loaded, CaptureLoadStats* stats) {
  stats->images_resized += !sameSize(original, loaded);
  for (ImageSizeGroup& group : stats->sizes) {
    if (sameSize(group.original, original) && sameSize(group.loaded, loaded)) {
      ++group.images;
      return;
    }
  }
  stats->sizes.push_back({original, loaded, 1});
}

}  // namespace

uint64_t maskNonFinitePixels(Image* image) {
  uint64_t masked = 0;
  for (size_t p = 0; p < image->rgba.size(); p += 4) {
    float* px = &image->rgba[p];
    if (std::isfinite(px[0]) && std::isfinite(px[1]) && std::isfinite(px[2]) && std::isfinite(px[3])) continue;
    px[0] = px[1] = px[2] = px[3] = 0.0f;
    ++masked;
  }
  return masked;
}

Result<std::vector<CaptureView>> loadCaptureViews(const std::vector<CaptureFrame>& frames,
                                                  const CaptureLoadOptions& options, CaptureLoadStats* stats,
                                                  const std::function<void(size_t, size_t)>& progress) {
  std::vector<CaptureView> views(frames.size());
  std::vector<Status> errors(frames.size());
  std::vector<CaptureLoadStats> per_view(frames.size());
  std::atomic<size_t> done{0};
  std::mutex progress_mutex;
  parallelFor(frames.size(), options.threads, [&](size_t i) {
    errors[i] = loadView(frames[i], options.max_image_size, &views[i], &per_view[i]);
    if (!errors[i].isOk()) return;
    const size_t finished = ++done;
    if (progress) {
      std::lock_guard lock(progress_mutex);
      progress(finished, frames.size());
    }
  });
  for (const Status& error : errors) {
    if (!error.isOk()) return error;
  }
  if (stats) {
    stats->max_image_size = options.max_image_size;
    for (size_t i = 0; i < frames.size(); ++i) {
      const CaptureLoadStats& s = per_view[i];
      stats->pixels += s.pixels;
      stats->foreground_pixels += s.foreground_pixels;
      stats->non_finite_pixels += s.non_finite_pixels;
      stats->images_with_non_finite += s.images_with_non_finite;
      ++stats->images;
      const CameraIntrinsics& original = frames[i].camera.intrinsics;
      addSize({original.width, original.height}, {views[i].image.width, views[i].image.height}, stats);
    }
  }
  return views;
}

}  // namespace lfm
