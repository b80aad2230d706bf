#include "app/png_io.h"

#include <cstdio>
#include <filesystem>
#include <span>

#include "lfmformat/atomic_file.h"
#include "offline/capture/input_file.h"

// stb's headers are not warning-clean under -Wall -Wextra -Wshadow; their implementation lives
// in this one file, so the warnings are silenced here only.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wall"
#pragma GCC diagnostic ignored "-Wextra"
#pragma GCC diagnostic ignored "-Wshadow"
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#pragma GCC diagnostic ignored "-Wsign-compare"
#pragma GCC diagnostic ignored "-Wunused-function"
#pragma GCC diagnostic ignored "-Wunused-but-set-variable"
#define STB_IMAGE_IMPLEMENTATION
#define STBI_ONLY_PNG
#define STBI_ONLY_JPEG
#define STBI_FAILURE_USERMSG
#include <stb_image.h>
#define STB_IMAGE_WRITE_IMPLEMENTATION
#include <stb_image_write.h>
#pragma GCC diagnostic pop

namespace lfm::app {
namespace {

// Largest side accepted: larger images are almost surely a corrupt header, and width × height × 4
// must stay far from overflowing.
constexpr int kMaxImageSide = 1 << 15;

void appendBytes(void* context, void* data, int size) {
  auto* bytes = static_cast<std::vector<uint8_t>*>(context);
  const auto* begin = static_cast<const uint8_t*>(data);
  bytes->insert(bytes->end(), begin, begin + size);
}

}  // namespace

Result<Rgba8Image> readImageRgba8(const std::string& path, bool* has_alpha) {
  LFM_RETURN_IF_ERROR(rejectFolder(path, "an image file"));
  std::error_code error;
  if (!std::filesystem::is_regular_file(path, error)) return ioError(path + ": image file not found");
  int width = 0, height = 0, channels = 0;
  if (!stbi_info(path.c_str(), &width, &height, &channels)) {
    return invalidData(path + ": not a readable PNG or JPEG image (" + stbi_failure_reason() + ")");
  }
  if (width <= 0 || height <= 0 || width > kMaxImageSide || height > kMaxImageSide) {
    return invalidData(path + ": image size " + std::to_string(width) + "x" + std::to_string(height) +
                       " is out of range (1 ... " + std::to_string(kMaxImageSide) + ")");
  }
  if (stbi_is_16_bit(path.c_str())) {
    return Status(StatusCode::Unsupported, path + ": 16-bit images are not supported (8-bit sRGB expected)");
  }
  stbi_uc* pixels = stbi_load(path.c_str(), &width, &height, &channels, 4);
  if (!pixels) return invalidData(path + ": cannot decode image (" + stbi_failure_reason() + ")");
  if (has_alpha) *has_alpha = channels == 2 || channels == 4;  // the file's own channels, not the 4 asked for
  Rgba8Image image;
  image.width = uint32_t(width);
  image.height = uint32_t(height);
  image.pixels.assign(pixels, pixels + size_t(width) * size_t(height) * 4);
  stbi_image_free(pixels);
  return image;
}

Result<std::vector<uint8_t>> encodePng(const Rgba8Image& image) {
  if (image.width == 0 || image.height == 0 || image.width > uint32_t(kMaxImageSide) ||
      image.height > uint32_t(kMaxImageSide) || image.pixels.size() != size_t(image.width) * image.height * 4) {
    return invalidArgument("cannot write a " + std::to_string(image.width) + "x" + std::to_string(image.height) +
                           " image with " + std::to_string(image.pixels.size()) + " bytes of pixels");
  }
  std::vector<uint8_t> encoded;
  if (!stbi_write_png_to_func(appendBytes, &encoded, int(image.width), int(image.height), 4, image.pixels.data(),
                              int(image.width) * 4)) {
    return Status(StatusCode::Internal, "PNG encoding failed");
  }
  return encoded;
}

Status writePng(const std::string& path, const Rgba8Image& image) {
  // Encoded in memory, then written atomically: stbi_write_png's own file output could leave a
  // torn file behind on a full disk.
  Result<std::vector<uint8_t>> encoded = encodePng(image);
  if (!encoded.isOk()) return Status(encoded.status().code(), path + ": " + encoded.status().message());
  return writeFileAtomically(path, std::span<const uint8_t>(encoded.value()));
}

}  // namespace lfm::app
