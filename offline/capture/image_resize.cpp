#include "offline/capture/image_resize.h"

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include <algorithm>
#include <string>
#include <vector>

namespace lfm {
namespace {

// Blackman–Harris rather than OpenImageIO's downsizing default, Lanczos-3: it has no negative
// lobes, so radiance stays non-negative, alpha stays in [0, 1], and a highlight in an HDR image
// leaves no dark ringing around it; dividing by the filtered alpha then gives a convex
// combination of foreground colours.
constexpr const char* kResizeFilter = "blackman-harris";

void premultiply(std::vector<float>* rgba) {
  for (size_t p = 0; p < rgba->size(); p += 4) {
    float* px = &(*rgba)[p];
    px[0] *= px[3], px[1] *= px[3], px[2] *= px[3];
  }
}

void unpremultiply(std::vector<float>* rgba) {
  for (size_t p = 0; p < rgba->size(); p += 4) {
    float* px = &(*rgba)[p];
    px[3] = std::clamp(px[3], 0.0f, 1.0f);  // rounding of the filter sum only
    const float scale = px[3] > 0 ? 1.0f / px[3] : 0.0f;
    px[0] *= scale, px[1] *= scale, px[2] *= scale;
  }
}

}  // namespace

ImageSize limitedImageSize(ImageSize size, uint32_t max_side) {
  const uint32_t longest = std::max(size.width, size.height);
  if (max_side == 0 || longest <= max_side) return size;
  // Nearest of other · max_side / longest, in integers (exact for every size the loaders accept).
  auto scaled = [&](uint32_t side) {
    return uint32_t(std::max<uint64_t>(1, (uint64_t(side) * max_side * 2 + longest) / (uint64_t(longest) * 2)));
  };
  return {scaled(size.width), scaled(size.height)};
}

Status resizeImage(Image* image, uint32_t width, uint32_t height) {
  if (width == 0 || height == 0 || width > kMaxImageDimension || height > kMaxImageDimension) {
    return invalidArgument("cannot resize an image to " + std::to_string(width) + "x" + std::to_string(height));
  }
  premultiply(&image->rgba);
  const OIIO::ImageSpec from_spec(int(image->width), int(image->height), 4, OIIO::TypeDesc::FLOAT);
  const OIIO::ImageSpec to_spec(int(width), int(height), 4, OIIO::TypeDesc::FLOAT);
  std::vector<float> resized(size_t(width) * height * 4);
  {
    // Both buffers are wrapped, not copied: the full-size image is held once.
    const OIIO::ImageBuf from(from_spec, image->rgba.data());
    OIIO::ImageBuf to(to_spec, resized.data());
    // One thread: the loaders resize one image per worker already.
    if (!OIIO::ImageBufAlgo::resize(to, from, kResizeFilter, 0.0f, OIIO::ROI(), /*nthreads=*/1)) {
      return {StatusCode::Internal, "resizing an image failed: " + to.geterror()};
    }
  }
  unpremultiply(&resized);
  image->rgba.swap(resized);
  image->width = width;
  image->height = height;
  return Status::ok();
}

}  // namespace lfm
