#include "offline/capture/image.h"

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>
#include <span>

#include "lfmformat/atomic_file.h"
#include "offline/capture/input_file.h"

namespace lfm {
namespace {

// Pixels as stored in the file, before any colour conversion: integer formats keep their codes
// (8-bit as 0..255, every other integer type widened to 0..65535) so that linearisation is an
// exact table lookup; float formats are read as float.
struct StoredPixels {
  uint32_t width = 0, height = 0;
  int channels = 0;
  bool is_float = false;
  uint32_t max_code = 0;        // 255 or 65535; integer formats only
  std::vector<uint16_t> codes;  // integer formats: width × height × channels
  std::vector<float> values;    // float formats: width × height × channels

  float normalised(size_t index) const { return is_float ? values[index] : float(codes[index] / double(max_code)); }
};

Status checkSize(const std::string& path, int64_t width, int64_t height, int depth) {
  if (width <= 0 || height <= 0 || width > kMaxImageDimension || height > kMaxImageDimension ||
      uint64_t(width) * uint64_t(height) > kMaxImagePixels) {
    return invalidData(path + ": image size " + std::to_string(width) + "x" + std::to_string(height) +
                       ", expected 1.." + std::to_string(kMaxImageDimension) + " per side and at most " +
                       std::to_string(kMaxImagePixels) + " pixels");
  }
  if (depth > 1) return {StatusCode::Unsupported, path + ": volume images (depth > 1) are not supported"};
  return Status::ok();
}

// Opens path for reading with straight (unassociated) alpha: without the hint OpenImageIO
// premultiplies PNG and TIFF colour by alpha on load, which would erase the colour of alpha-0
// pixels and darken edges.
Result<std::unique_ptr<OIIO::ImageInput>> openImage(const std::string& path) {
  // The system would open the name up to the NUL while OpenImageIO picks its reader by the
  // extension after it ("a.png\0.qt" reached FFmpeg, which leaks): such a name is no file's.
  if (path.find('\0') != std::string::npos)
    return invalidData(std::string(path.c_str()) + "...: image file name contains a NUL byte");
  LFM_RETURN_IF_ERROR(rejectFolder(path, "an image file"));
  std::error_code error;
  if (!std::filesystem::is_regular_file(path, error)) return ioError(path + ": image file not found");
  OIIO::ImageSpec config;
  config.attribute("oiio:UnassociatedAlpha", 1);
  std::unique_ptr<OIIO::ImageInput> input = OIIO::ImageInput::open(path, &config);
  if (!input) return invalidData(path + ": cannot read image: " + OIIO::geterror());
  const OIIO::ImageSpec& spec = input->spec();
  LFM_RETURN_IF_ERROR(checkSize(path, spec.width, spec.height, spec.depth));
  if (spec.nchannels < 1) return invalidData(path + ": image has no channels");
  return input;
}

Result<StoredPixels> readStoredPixels(const std::string& path) {
  LFM_ASSIGN_OR_RETURN(std::unique_ptr<OIIO::ImageInput> input, openImage(path));
  const OIIO::ImageSpec& spec = input->spec();
  StoredPixels pixels;
  pixels.width = uint32_t(spec.width);
  pixels.height = uint32_t(spec.height);
  pixels.channels = spec.nchannels;
  pixels.is_float = spec.format.is_floating_point();
  size_t count = size_t(pixels.width) * pixels.height * size_t(pixels.channels);
  bool ok = false;
  if (pixels.is_float) {
    pixels.values.resize(count);
    ok = input->read_image(0, 0, 0, pixels.channels, OIIO::TypeDesc::FLOAT, pixels.values.data());
  } else if (spec.format.basetype == OIIO::TypeDesc::UINT8) {
    std::vector<uint8_t> bytes(count);
    ok = input->read_image(0, 0, 0, pixels.channels, OIIO::TypeDesc::UINT8, bytes.data());
    pixels.max_code = 255;
    pixels.codes.assign(bytes.begin(), bytes.end());
  } else {
    pixels.codes.resize(count);
    ok = input->read_image(0, 0, 0, pixels.channels, OIIO::TypeDesc::UINT16, pixels.codes.data());
    pixels.max_code = 65535;
  }
  if (!ok) return invalidData(path + ": cannot read pixels: " + input->geterror());
  return pixels;
}

// Index of the alpha channel for the channel layouts of loadImage's contract, or -1.
int alphaChannel(int channels) { return channels == 2 ? 1 : channels >= 4 ? 3 : -1; }

// Straight linear RGBA from stored pixels: colour channels of integer formats through the exact
// sRGB curve (a table over every code), alpha scaled only.
Image toLinearRgba(const StoredPixels& stored) {
  std::vector<float> table;
  if (!stored.is_float) {
    table.resize(stored.max_code + 1);
    for (uint32_t code = 0; code <= stored.max_code; ++code)
      table[code] = srgbToLinear(float(code / double(stored.max_code)));
  }
  Image image;
  image.width = stored.width;
  image.height = stored.height;
  size_t pixel_count = size_t(stored.width) * stored.height;
  image.rgba.resize(pixel_count * 4);
  int n = stored.channels;
  int alpha = alphaChannel(n);
  for (size_t p = 0; p < pixel_count; ++p) {
    size_t base = p * size_t(n);
    float* out = &image.rgba[p * 4];
    for (int c = 0; c < 3; ++c) {
      size_t index = base + size_t(n < 3 ? 0 : c);  // grey images repeat channel 0
      out[c] = stored.is_float ? stored.values[index] : table[stored.codes[index]];
    }
    out[3] = alpha < 0 ? 1.0f : stored.normalised(base + size_t(alpha));
  }
  return image;
}

Status checkImageForWrite(const std::string& path, const Image& image) {
  if (image.width == 0 || image.height == 0 || image.width > kMaxImageDimension || image.height > kMaxImageDimension) {
    return invalidArgument(path + ": cannot write an image of size " + std::to_string(image.width) + "x" +
                           std::to_string(image.height));
  }
  if (image.rgba.size() != size_t(image.width) * image.height * 4) {
    return invalidArgument(path + ": image holds " + std::to_string(image.rgba.size()) + " floats, expected " +
                           std::to_string(size_t(image.width) * image.height * 4) + " (width x height x 4)");
  }
  return Status::ok();
}

// Encodes pixels with OpenImageIO into memory: OIIO's own writers write in place, so a crash
// mid-write would leave a torn file under the final name.
Result<std::vector<uint8_t>> encodeToMemory(const std::string& path, const char* format_name,
                                            const OIIO::ImageSpec& spec, OIIO::TypeDesc pixel_type,
                                            const void* pixels) {
  std::vector<unsigned char> bytes;
  OIIO::Filesystem::IOVecOutput proxy(bytes);
  std::unique_ptr<OIIO::ImageOutput> output = OIIO::ImageOutput::create(format_name);
  if (!output) return Status{StatusCode::Internal, path + ": OpenImageIO has no " + format_name + " writer"};
  if (!output->set_ioproxy(&proxy)) {
    return Status{StatusCode::Internal, path + ": the " + std::string(format_name) + " writer cannot write to memory"};
  }
  if (!output->open(path, spec) || !output->write_image(pixel_type, pixels) || !output->close()) {
    return ioError(path + ": cannot encode " + format_name + ": " + output->geterror());
  }
  return bytes;  // uint8_t is unsigned char
}

// encodeToMemory, then replaces path atomically.
Status encodeAndWrite(const std::string& path, const char* format_name, const OIIO::ImageSpec& spec,
                      OIIO::TypeDesc pixel_type, const void* pixels) {
  LFM_ASSIGN_OR_RETURN(std::vector<uint8_t> bytes, encodeToMemory(path, format_name, spec, pixel_type, pixels));
  return writeFileAtomically(path, bytes);
}

OIIO::ImageSpec exrSpec(const Image& image, ExrPixelType pixel_type) {
  OIIO::TypeDesc stored = pixel_type == ExrPixelType::Half ? OIIO::TypeDesc::HALF : OIIO::TypeDesc::FLOAT;
  OIIO::ImageSpec spec(int(image.width), int(image.height), 4, stored);
  spec.attribute("oiio:ColorSpace", "Linear");
  spec.attribute("compression", "zip");
  return spec;
}

uint8_t quantise8(float value) {
  if (!(value > 0)) return 0;  // also NaN
  if (value >= 1) return 255;
  return uint8_t(std::lround(double(value) * 255.0));
}

}  // namespace

float srgbToLinear(float v) {
  double x = v;
  return float(x <= 0.04045 ? x / 12.92 : std::pow((x + 0.055) / 1.055, 2.4));
}

float linearToSrgb(float v) {
  double x = v;
  return float(x <= 0.0031308 ? x * 12.92 : 1.055 * std::pow(x, 1.0 / 2.4) - 0.055);
}

Result<ImageSize> readImageSize(const std::string& path) {
  LFM_ASSIGN_OR_RETURN(std::unique_ptr<OIIO::ImageInput> input, openImage(path));
  return ImageSize{uint32_t(input->spec().width), uint32_t(input->spec().height)};
}

Result<Image> loadImage(const std::string& path) {
  LFM_ASSIGN_OR_RETURN(StoredPixels stored, readStoredPixels(path));
  return toLinearRgba(stored);
}

Status applyMask(const std::string& mask_path, Image* image) {
  LFM_ASSIGN_OR_RETURN(StoredPixels mask, readStoredPixels(mask_path));
  if (mask.width != image->width || mask.height != image->height) {
    return invalidData(mask_path + ": mask is " + std::to_string(mask.width) + "x" + std::to_string(mask.height) +
                       " pixels, expected the image's " + std::to_string(image->width) + "x" +
                       std::to_string(image->height));
  }
  size_t pixel_count = size_t(mask.width) * mask.height;
  for (size_t p = 0; p < pixel_count; ++p) {
    if (!(mask.normalised(p * size_t(mask.channels)) > 0.5f)) image->rgba[p * 4 + 3] = 0;
  }
  return Status::ok();
}

Rgba8Image toSrgb8(const Image& image) {
  Rgba8Image encoded{image.width, image.height, std::vector<uint8_t>(image.rgba.size())};
  for (size_t i = 0; i + 3 < image.rgba.size(); i += 4) {
    for (size_t c = 0; c < 3; ++c) {
      encoded.pixels[i + c] = quantise8(linearToSrgb(std::clamp(image.rgba[i + c], 0.0f, 1.0f)));
    }
    encoded.pixels[i + 3] = quantise8(image.rgba[i + 3]);
  }
  return encoded;
}

Status writePngSrgb(const std::string& path, const Image& image) {
  LFM_RETURN_IF_ERROR(checkImageForWrite(path, image));
  const std::vector<uint8_t> encoded = toSrgb8(image).pixels;
  OIIO::ImageSpec spec(int(image.width), int(image.height), 4, OIIO::TypeDesc::UINT8);
  spec.attribute("oiio:ColorSpace", "sRGB");
  spec.attribute("oiio:UnassociatedAlpha", 1);  // colour is straight already: OIIO must not divide by alpha
  return encodeAndWrite(path, "png", spec, OIIO::TypeDesc::UINT8, encoded.data());
}

Status writeJpegSrgb(const std::string& path, const Image& image, int quality) {
  LFM_RETURN_IF_ERROR(checkImageForWrite(path, image));
  if (quality < 1 || quality > 100) {
    return invalidArgument(path + ": JPEG quality " + std::to_string(quality) + ", expected 1 … 100");
  }
  const std::vector<uint8_t> rgba = toSrgb8(image).pixels;
  std::vector<uint8_t> rgb(size_t(image.width) * image.height * 3);
  for (size_t p = 0; p < size_t(image.width) * image.height; ++p) {
    for (int c = 0; c < 3; ++c) rgb[3 * p + c] = rgba[4 * p + c];
  }
  OIIO::ImageSpec spec(int(image.width), int(image.height), 3, OIIO::TypeDesc::UINT8);
  spec.attribute("oiio:ColorSpace", "sRGB");
  spec.attribute("compression", "jpeg:" + std::to_string(quality));
  return encodeAndWrite(path, "jpeg", spec, OIIO::TypeDesc::UINT8, rgb.data());
}

Status writeExr(const std::string& path, const Image& image) { return writeExr(path, image, ExrPixelType::Float); }

Status writeExr(const std::string& path, const Image& image, ExrPixelType pixel_type) {
  LFM_RETURN_IF_ERROR(checkImageForWrite(path, image));
  return encodeAndWrite(path, "openexr", exrSpec(image, pixel_type), OIIO::TypeDesc::FLOAT, image.rgba.data());
}

Result<std::vector<uint8_t>> encodePngBytes(const std::string& name, const Rgba8Image& image) {
  if (image.width == 0 || image.height == 0 || image.width > kMaxImageDimension || image.height > kMaxImageDimension ||
      image.pixels.size() != size_t(image.width) * image.height * 4) {
    return invalidArgument(name + ": cannot encode a " + std::to_string(image.width) + "x" +
                           std::to_string(image.height) + " image from " + std::to_string(image.pixels.size()) +
                           " bytes");
  }
  OIIO::ImageSpec spec(int(image.width), int(image.height), 4, OIIO::TypeDesc::UINT8);
  spec.attribute("oiio:ColorSpace", "sRGB");
  spec.attribute("oiio:UnassociatedAlpha", 1);  // colour is straight already: OIIO must not divide by alpha
  return encodeToMemory(name, "png", spec, OIIO::TypeDesc::UINT8, image.pixels.data());
}

Result<std::vector<uint8_t>> encodeExrBytes(const std::string& name, const Image& image, ExrPixelType pixel_type) {
  LFM_RETURN_IF_ERROR(checkImageForWrite(name, image));
  OIIO::ImageSpec spec = exrSpec(image, pixel_type);
  spec.attribute("DateTime", "");  // else OIIO stamps the time: one input would give new bytes every second
  return encodeToMemory(name, "openexr", spec, OIIO::TypeDesc::FLOAT, image.rgba.data());
}

}  // namespace lfm
