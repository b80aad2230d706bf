#pragma once
// 8-bit RGBA PNG files (stb_image / stb_image_write from Debian's libstb-dev): screenshots,
// reference images, the benchmark plot.

#include <cstdint>
#include <string>
#include <vector>

#include "lfmformat/status.h"
#include "offline/capture/image.h"  // Rgba8Image

namespace lfm::app {

// Any 8-bit PNG/JPEG, expanded to RGBA (no alpha channel: alpha 255). *has_alpha, when given,
// says whether the file has an alpha channel (grey + alpha or RGBA). Errors name the file.
Result<Rgba8Image> readImageRgba8(const std::string& path, bool* has_alpha = nullptr);
// The bytes of a PNG file holding `image`. Errors: InvalidArgument for an empty or oversized image
// or one whose pixels do not match its size; Internal when encoding fails.
Result<std::vector<uint8_t>> encodePng(const Rgba8Image& image);
// Writes through a temporary file renamed into place, so a failed write leaves no torn file.
// Errors name the path.
Status writePng(const std::string& path, const Rgba8Image& image);

}  // namespace lfm::app
