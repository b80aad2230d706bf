#pragma once
// Renders a decoded .lfm from a camera on the CPU (Embree primary rays through pixel centres,
// ReferenceDecoder at each hit): what tests compare against ground-truth images and against the
// Vulkan renderer.

#include "lfmformat/status.h"
#include "offline/capture/camera.h"
#include "offline/capture/image.h"
#include "offline/decode/reference_decoder.h"

namespace lfm {

// Linear RGBA image of the camera's size: colour from the decoder with `term_count` terms, alpha 1
// on the object and 0 (with black colour) elsewhere. One ray per pixel from the camera position
// through the pixel centre (docs/conventions.md), with the lens distortion inverted
// (pixelRayDirection); the eye passed to the decoder is the camera position. Embree's hit (u, v)
// weights corners 1 and 2, i.e. it is (b1, b2). The nearest hit counts whichever face it is (no
// back-face culling), and traversal is Embree's robust mode so that pixel centres on shared edges
// never fall through. Rows run on hardware_concurrency threads; the image does not depend on
// their schedule. Errors: unusable intrinsics (InvalidArgument), Embree failures (Internal).
Result<Image> renderReferenceView(const ReferenceDecoder& decoder, const Camera& camera, uint32_t term_count);

}  // namespace lfm
