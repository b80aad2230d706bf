#pragma once
// Images as the offline stages use them: linear-light float RGBA, rows top to bottom.
// Loading linearises 8- and 16-bit integer files (sRGB) and keeps float files (EXR) as they are.
//
// Alpha is coverage and colour is straight (not premultiplied by alpha): a pixel with alpha 0
// keeps the colour stored in the file. PNG and TIFF are read with OpenImageIO's
// "oiio:UnassociatedAlpha" hint, which stops it from premultiplying on load; EXR (whose files are
// conventionally premultiplied) is taken as stored, without dividing by alpha, so that
// writeExr → loadImage is exact. See docs/conventions.md.

#include <cstdint>
#include <string>
#include <vector>

#include "lfmformat/status.h"

namespace lfm {

struct Image {
  uint32_t width = 0, height = 0;
  std::vector<float> rgba;  // width × height × 4, linear; alpha = coverage (1 where no alpha channel)

  float* pixel(uint32_t x, uint32_t y) { return &rgba[(size_t(y) * width + x) * 4]; }
  const float* pixel(uint32_t x, uint32_t y) const { return &rgba[(size_t(y) * width + x) * 4]; }
};

// 8-bit sRGB RGBA, as PNG files and the renderer's output hold it (alpha straight, not sRGB).
struct Rgba8Image {
  uint32_t width = 0, height = 0;
  std::vector<uint8_t> pixels;  // width × height × 4, rows top to bottom
};

// The exact piecewise sRGB transfer curve (IEC 61966-2-1), evaluated in double precision:
// linear = v / 12.92 for v <= 0.04045, else ((v + 0.055) / 1.055)^2.4; linearToSrgb is its
// inverse (12.92 v for v <= 0.0031308, else 1.055 v^(1/2.4) − 0.055). Values outside [0, 1]
// follow the same formulas (negative values stay on the linear segment); nothing is clamped.
float srgbToLinear(float v);
float linearToSrgb(float v);

// Largest width or height, and pixel count, that the loaders accept (a 4 GiB float buffer).
constexpr uint32_t kMaxImageDimension = 1u << 16;
constexpr uint64_t kMaxImagePixels = uint64_t(1) << 28;

struct ImageSize {
  uint32_t width = 0, height = 0;
};

// Size of an image file from its header only (no pixels are read). Errors name the path: a
// missing file, a name with a NUL byte, an unreadable header, a size of 0 or beyond the limits above.
Result<ImageSize> readImageSize(const std::string& path);

// Reads PNG, JPEG, EXR, TIFF (anything OpenImageIO reads). Errors name the path.
// Channels: 1 = grey, 2 = grey + alpha, 3 = RGB (alpha 1), 4 or more = RGBA (the rest ignored).
// Integer pixel formats are sRGB-encoded and linearised (alpha is not: it is coverage); float
// formats (EXR, float TIFF, HDR) are linear already.
Result<Image> loadImage(const std::string& path);

// Applies a mask image (any format; its first channel > 0.5 = foreground) to image's alpha:
// background pixels get alpha 0, foreground pixels keep theirs. The mask's stored values are
// compared, without sRGB linearisation (a mask holds coverage, not colour).
// The mask must have the image's size.
Status applyMask(const std::string& mask_path, Image* image);

// What a viewer shows of a linear image: colour clamped to [0, 1], sRGB-encoded and rounded to
// nearest; alpha clamped and rounded, straight. NaN becomes 0.
Rgba8Image toSrgb8(const Image& image);

// Writes an 8-bit sRGB PNG with alpha (crash-safe: encoded in memory, then written with
// writeFileAtomically), encoded by toSrgb8.
// image.rgba must hold width × height × 4 values, width and height > 0.
Status writePngSrgb(const std::string& path, const Image& image);

// Writes an 8-bit sRGB baseline JPEG (RGB: alpha is dropped, JPEG has none) at quality
// 1 … 100, encoded by toSrgb8 first (crash-safe, as writePngSrgb).
Status writeJpegSrgb(const std::string& path, const Image& image, int quality);

enum class ExrPixelType {
  Float,  // 32-bit: lossless for every float
  Half,   // 16-bit: half the size; exact for values representable in half precision
};

// Writes a linear RGBA EXR (ZIP compression), straight alpha (crash-safe, as writePngSrgb).
// The two-argument form writes 32-bit float.
Status writeExr(const std::string& path, const Image& image);
Status writeExr(const std::string& path, const Image& image, ExrPixelType pixel_type);

// The bytes of such files, for outputs that commit together (an OutputBatch) or are embedded
// (a glTF texture). `name` only labels error messages. encodePngBytes stores `image` as it is:
// the caller has encoded it (toSrgb8) already. Both give the same bytes for the same pixels
// (encodeExrBytes writes no time stamp).
Result<std::vector<uint8_t>> encodePngBytes(const std::string& name, const Rgba8Image& image);
Result<std::vector<uint8_t>> encodeExrBytes(const std::string& name, const Image& image, ExrPixelType pixel_type);

}  // namespace lfm
