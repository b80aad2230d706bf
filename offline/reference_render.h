#pragma once
// Renders a decoded .lfm from a camera on the CPU (Embree primary rays through pixel centres,
// ReferenceDecoder at each hit): what tests compare against ground-truth images and against the
// Vulkan renderer.

#include "lfmformat/status.h"
#include "offline/camera.h"
#include "offline/image.h"
#include "offline/reference_decoder.h"

namespace lfm {

// Linear RGBA: colour from the decoder with `term_count` terms, alpha 1 on the object and 0 (with
// black colour) elsewhere. One ray per pixel through the pixel centre (docs/conventions.md).
Result<Image> renderReferenceView(const ReferenceDecoder& decoder, const Camera& camera, uint32_t term_count);

}  // namespace lfm
