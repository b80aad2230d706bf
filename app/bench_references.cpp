#include "app/bench_references.h"

#include "offline/capture/image_error.h"

namespace lfm::app {
namespace {

std::vector<cli::NamedPath> imagesOf(const std::vector<CaptureCamera>& views) {
  std::vector<cli::NamedPath> images;
  for (size_t i = 0; i < views.size(); ++i) {
    images.push_back({"--reference frame " + std::to_string(i) + "'s image", views[i].image_path});
    if (!views[i].mask_path.empty())
      images.push_back({"--reference frame " + std::to_string(i) + "'s mask", views[i].mask_path});
  }
  return images;
}

// The renderer draws pinhole cameras, so a distorted reference view is compared with an image the
// lens bent: its error measures the lens as well as the file. Refused unless accepted, and then said.
Status checkReferenceDistortion(const std::vector<CaptureCamera>& views, bool accept, std::vector<std::string>* notes) {
  size_t distorted = 0;
  const CaptureCamera* first = nullptr;
  for (const CaptureCamera& view : views) {
    if (view.distortion.empty()) continue;
    ++distorted;
    if (!first) first = &view;
  }
  if (!first) return Status::ok();
  const std::string count = std::to_string(distorted) + " of " + std::to_string(views.size()) + " reference views";
  if (!accept) {
    return Status(StatusCode::Unsupported,
                  "--reference: " + first->name + ": lens distortion (" + first->distortion + "; " + count +
                      " have some): the renderer draws pinhole cameras, so the error would include the lens's; "
                      "give --accept-distortion to measure anyway");
  }
  notes->push_back("--accept-distortion: " + count + " have lens distortion (first " + first->name + ": " +
                   first->distortion + "), rendered as pinhole cameras: their error includes the distortion");
  return Status::ok();
}

Status checkImageSize(const CaptureCamera& view, const char* field, const std::string& path, const Rgba8Image& image) {
  if (image.width == view.camera.width && image.height == view.camera.height) return Status::ok();
  return invalidData(view.name + ": w x h is " + std::to_string(view.camera.width) + "x" +
                     std::to_string(view.camera.height) + " but the " + field + " " + path + " is " +
                     std::to_string(image.width) + "x" + std::to_string(image.height));
}

// Background where the mask's first channel is at most half (its stored value, as applyMask reads it).
void applyReferenceMask(const Rgba8Image& mask, Rgba8Image* image) {
  for (size_t p = 0; p + 3 < image->pixels.size(); p += 4)
    if (!isForeground(mask.pixels[p])) image->pixels[p + 3] = 0;
}

}  // namespace

// `outputs` are checked against the images as soon as their paths are known, before any is read.
Result<References> loadReferences(const BenchmarkOptions& options, const std::vector<cli::NamedPath>& outputs,
                                  std::vector<std::string>* notes) {
  References references;
  CaptureCameraOptions read;
  read.images = options.images;
  read.masks = options.masks;
  read.pose_keys = options.pose_keys;
  read.need_images = true;
  read.note = [notes](const std::string& note) { notes->push_back(note); };
  LFM_ASSIGN_OR_RETURN(references.views, loadCaptureCameras(options.reference, read));
  LFM_RETURN_IF_ERROR(checkReferenceDistortion(references.views, options.accept_distortion, notes));
  LFM_RETURN_IF_ERROR(cli::checkOutputPaths(outputs, imagesOf(references.views)));
  for (const CaptureCamera& view : references.views) {
    bool has_alpha = false;
    LFM_ASSIGN_OR_RETURN(Rgba8Image image, readImageRgba8(view.image_path, &has_alpha));
    LFM_RETURN_IF_ERROR(checkImageSize(view, "image", view.image_path, image));
    if (!view.mask_path.empty()) {
      LFM_ASSIGN_OR_RETURN(const Rgba8Image mask, readImageRgba8(view.mask_path));
      LFM_RETURN_IF_ERROR(checkImageSize(view, "mask", view.mask_path, mask));
      applyReferenceMask(mask, &image);
    }
    references.images.push_back(std::move(image));
    references.marks_foreground.push_back(has_alpha || !view.mask_path.empty());
  }
  return references;
}

// The reference figures of the report, and a note when the error is not a foreground error.
void describeReferences(const References& references, BenchmarkReport* report) {
  report->reference_views = uint32_t(references.views.size());
  std::string unmarked;
  for (size_t i = 0; i < references.images.size(); ++i) {
    const Rgba8Image& image = references.images[i];
    report->reference_pixels += uint64_t(image.width) * image.height;
    for (size_t p = 3; p < image.pixels.size(); p += 4)
      report->reference_foreground_pixels += isForeground(image.pixels[p]);
    if (references.marks_foreground[i]) continue;
    if (++report->reference_views_without_alpha <= 3)
      unmarked += (unmarked.empty() ? "" : ", ") + references.views[i].image_path;
  }
  if (report->reference_views_without_alpha > 0) {
    report->notes.push_back(std::to_string(report->reference_views_without_alpha) + " of " +
                            std::to_string(report->reference_views) +
                            " reference images have no alpha channel and no mask_path (" + unmarked +
                            (report->reference_views_without_alpha > 3 ? ", ..." : "") +
                            "): all their pixels count as foreground, background included");
  }
  if (std::string(psnrPixels(*report)) == "all") {
    report->notes.push_back(
        "PSNR/APE are over all pixels of the reference views (psnr_pixels: all), not over a foreground: "
        "give the references an alpha channel (RGBA PNG) or a mask_path per frame to leave the background out");
  }
}

}  // namespace lfm::app
