#pragma once
// Filtered downsizing of loaded images, for lfmconvert --max-image-size (quick previews of large
// captures). The camera that goes with a resized image: resizedIntrinsics (camera.h).

#include <cstdint>

#include "lfmformat/status.h"
#include "offline/capture/image.h"

namespace lfm {

// The size an image of `size` is loaded at when its longest side may be at most max_side pixels:
// `size` itself when both sides are within it or max_side is 0; else the longest side becomes
// max_side and the other keeps the aspect ratio, rounded to nearest (at least 1).
// E.g. 2832x2128 under 1024 → 1024x769.
ImageSize limitedImageSize(ImageSize size, uint32_t max_side);

// Resamples *image to width × height (both 1 … kMaxImageDimension) with OpenImageIO's filtered
// resize (ImageBufAlgo::resize, a Blackman–Harris filter 3 destination pixels wide, normalised),
// the full image window onto the full window: the centre of new pixel i lies at old position
// (i + 0.5) · old width / width, so nothing shifts by half a pixel. Colour is filtered weighted by
// alpha (premultiplied, then divided by the filtered alpha), so background pixels (alpha 0), whose
// colour is kept but never fitted, do not bleed into the object's silhouette; a new pixel with
// alpha 0 gets colour 0. Alpha (coverage, from the file or a mask) is filtered as it is. The image
// must hold no NaN or infinite value (maskNonFinitePixels first). Errors: Internal when
// OpenImageIO fails (*image is then unusable); InvalidArgument for a size out of range.
Status resizeImage(Image* image, uint32_t width, uint32_t height);

}  // namespace lfm
