#include "offline/capture/capture_views.h"

#include <atomic>
#include <cmath>
#include <mutex>
#include <string>

#include "offline/capture/parallel_for.h"

namespace lfm {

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

Result<std::vector<CaptureView>> loadCaptureViews(const std::vector<CaptureFrame>& frames, unsigned threads,
                                                  CaptureLoadStats* stats,
                                                  const std::function<void(size_t, size_t)>& progress) {
  std::vector<CaptureView> views(frames.size());
  std::vector<Status> errors(frames.size());
  std::vector<CaptureLoadStats> per_view(frames.size());
  std::atomic<size_t> done{0};
  std::mutex progress_mutex;
  parallelFor(frames.size(), threads, [&](size_t i) {
    const CaptureFrame& frame = frames[i];
    Result<Image> image = loadImage(frame.image_path);
    if (!image.isOk()) {
      errors[i] = image.status();
      return;
    }
    if (!frame.mask_path.empty()) {
      if (Status masked = applyMask(frame.mask_path, &image.value()); !masked.isOk()) {
        errors[i] = masked;
        return;
      }
    }
    const CameraIntrinsics& k = frame.camera.intrinsics;
    const Image& loaded = image.value();
    if (loaded.width != k.width || loaded.height != k.height) {
      errors[i] = {StatusCode::InvalidData, frame.image_path + ": image is " + std::to_string(loaded.width) + "x" +
                                                std::to_string(loaded.height) + ", its camera says " +
                                                std::to_string(k.width) + "x" + std::to_string(k.height)};
      return;
    }
    CaptureLoadStats& s = per_view[i];
    s.non_finite_pixels = maskNonFinitePixels(&image.value());
    s.images_with_non_finite = s.non_finite_pixels > 0;
    s.pixels = uint64_t(loaded.width) * loaded.height;
    for (size_t p = 3; p < loaded.rgba.size(); p += 4) s.foreground_pixels += loaded.rgba[p] > 0.5f;
    views[i].camera = frame.camera;
    views[i].image = std::move(image).value();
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
    for (const CaptureLoadStats& s : per_view) {
      stats->pixels += s.pixels;
      stats->foreground_pixels += s.foreground_pixels;
      stats->non_finite_pixels += s.non_finite_pixels;
      stats->images_with_non_finite += s.images_with_non_finite;
    }
  }
  return views;
}

}  // namespace lfm
