#include "offline/capture/image.h"

#include <gtest/gtest.h>

#include <OpenImageIO/imageio.h>

#include <cmath>
#include <random>

#include "capture_test_files.h"

namespace lfm {
namespace {

namespace fs = std::filesystem;
using testing_files::freshTempFolder;
using testing_files::writeTextFile;

// The IEC 61966-2-1 decoding curve in double, written out independently of image.cpp.
double closedFormSrgbToLinear(double v) { return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4); }

// Writes stored values exactly as given, bypassing image.cpp (and OIIO's alpha conversion).
template <typename T>
void writeRawImage(const fs::path& path, int width, int height, int channels, OIIO::TypeDesc type,
                   const std::vector<T>& data) {
  std::unique_ptr<OIIO::ImageOutput> out = OIIO::ImageOutput::create(path.string());
  ASSERT_TRUE(out);
  OIIO::ImageSpec spec(width, height, channels, type);
  if (channels == 2) {
    spec.channelnames = {"Y", "A"};
    spec.alpha_channel = 1;
  }
  spec.attribute("oiio:UnassociatedAlpha", 1);
  ASSERT_TRUE(out->open(path.string(), spec)) << out->geterror();
  ASSERT_TRUE(out->write_image(type, data.data())) << out->geterror();
  ASSERT_TRUE(out->close());
}

Image makeImage(uint32_t width, uint32_t height, std::vector<float> rgba) {
  Image image;
  image.width = width;
  image.height = height;
  image.rgba = std::move(rgba);
  return image;
}

TEST(ImageSrgb, CurveMatchesClosedFormAndInverts) {
  EXPECT_EQ(srgbToLinear(0), 0);
  EXPECT_FLOAT_EQ(srgbToLinear(1), 1);
  EXPECT_FLOAT_EQ(srgbToLinear(0.5f), 0.21404114f);      // ((0.5 + 0.055) / 1.055)^2.4
  EXPECT_FLOAT_EQ(srgbToLinear(0.04f), 0.04f / 12.92f);  // linear segment
  EXPECT_FLOAT_EQ(linearToSrgb(0.21404114f), 0.5f);
  EXPECT_FLOAT_EQ(linearToSrgb(0.002f), 0.002f * 12.92f);
  for (int i = 0; i <= 1000; ++i) {
    float v = float(i) / 1000;
    EXPECT_NEAR(linearToSrgb(srgbToLinear(v)), v, 2e-7) << v;  // float rounding of the two steps
  }
}

TEST(ImagePng, WriteThenReadIsWithinHalfStepAfterEncode) {
  fs::path folder = freshTempFolder();
  std::mt19937 random(7);
  std::uniform_real_distribution<float> unit(0, 1);
  Image image = makeImage(17, 9, {});
  for (size_t i = 0; i < size_t(17 * 9 * 4); ++i) image.rgba.push_back(unit(random));
  std::string path = (folder / "round.png").string();
  ASSERT_TRUE(writePngSrgb(path, image).isOk());
  Result<Image> read = loadImage(path);
  ASSERT_TRUE(read.isOk()) << read.status().toString();
  ASSERT_EQ(read.value().width, 17u);
  ASSERT_EQ(read.value().height, 9u);
  for (size_t i = 0; i < image.rgba.size(); ++i) {
    bool alpha = i % 4 == 3;
    float expected = alpha ? image.rgba[i] : linearToSrgb(image.rgba[i]);
    float actual = alpha ? read.value().rgba[i] : linearToSrgb(read.value().rgba[i]);
    // Rounding to 8 bits moves an encoded value by at most half a step; 1e-6 covers float rounding.
    EXPECT_NEAR(actual, expected, 0.5 / 255 + 1e-6) << i;
  }
  // Nothing but the final file is left in the folder (the temporary was renamed).
  EXPECT_EQ(std::distance(fs::directory_iterator(folder), fs::directory_iterator()), 1);
}

TEST(ImagePng, EightBitLinearisationMatchesClosedForm) {
  fs::path folder = freshTempFolder();
  std::vector<uint8_t> codes(256);
  for (int i = 0; i < 256; ++i) codes[size_t(i)] = uint8_t(i);
  writeRawImage(folder / "ramp.png", 256, 1, 1, OIIO::TypeDesc::UINT8, codes);
  Result<Image> image = loadImage((folder / "ramp.png").string());
  ASSERT_TRUE(image.isOk()) << image.status().toString();
  for (uint32_t i = 0; i < 256; ++i) {
    double expected = closedFormSrgbToLinear(i / 255.0);
    const float* p = image.value().pixel(i, 0);
    EXPECT_NEAR(p[0], expected, 1e-7 * std::max(1.0, expected * 2)) << i;  // float has 24 bits
    EXPECT_EQ(p[0], p[1]);
    EXPECT_EQ(p[0], p[2]);
    EXPECT_EQ(p[3], 1);
  }
}

TEST(ImagePng, SixteenBitLinearisationMatchesClosedForm) {
  fs::path folder = freshTempFolder();
  std::vector<uint16_t> codes = {0, 1, 2650, 2651, 32768, 50000, 65534, 65535, 7, 40000, 12345, 65535};
  writeRawImage(folder / "deep.png", 4, 1, 3, OIIO::TypeDesc::UINT16, codes);
  Result<Image> image = loadImage((folder / "deep.png").string());
  ASSERT_TRUE(image.isOk()) << image.status().toString();
  for (uint32_t x = 0; x < 4; ++x) {
    for (int c = 0; c < 3; ++c) {
      EXPECT_NEAR(image.value().pixel(x, 0)[c], closedFormSrgbToLinear(codes[x * 3 + size_t(c)] / 65535.0), 1e-7);
    }
  }
}

TEST(ImagePng, OneTwoThreeAndFourChannelsMapToRgba) {
  fs::path folder = freshTempFolder();
  const float g = srgbToLinear(100 / 255.0f), r = srgbToLinear(10 / 255.0f), b = srgbToLinear(250 / 255.0f);
  writeRawImage(folder / "c1.png", 1, 1, 1, OIIO::TypeDesc::UINT8, std::vector<uint8_t>{100});
  writeRawImage(folder / "c2.png", 1, 1, 2, OIIO::TypeDesc::UINT8, std::vector<uint8_t>{100, 51});
  writeRawImage(folder / "c3.png", 1, 1, 3, OIIO::TypeDesc::UINT8, std::vector<uint8_t>{10, 100, 250});
  writeRawImage(folder / "c4.png", 1, 1, 4, OIIO::TypeDesc::UINT8, std::vector<uint8_t>{10, 100, 250, 204});
  const std::vector<std::array<float, 4>> expected = {
      {g, g, g, 1}, {g, g, g, 0.2f}, {r, g, b, 1}, {r, g, b, 0.8f}};  // alpha is coverage: not linearised
  for (int n = 1; n <= 4; ++n) {
    Result<Image> image = loadImage((folder / ("c" + std::to_string(n) + ".png")).string());
    ASSERT_TRUE(image.isOk()) << image.status().toString();
    for (int c = 0; c < 4; ++c) EXPECT_FLOAT_EQ(image.value().rgba[size_t(c)], expected[size_t(n - 1)][size_t(c)]) << n;
  }
}

TEST(ImagePng, AlphaZeroPixelsKeepTheirColour) {
  fs::path folder = freshTempFolder();
  // Grazing case: a background pixel (alpha 0) and a half-covered edge pixel with full colour.
  writeRawImage(folder / "edge.png", 2, 1, 4, OIIO::TypeDesc::UINT8,
                std::vector<uint8_t>{200, 100, 50, 0, 200, 100, 50, 128});
  Result<Image> image = loadImage((folder / "edge.png").string());
  ASSERT_TRUE(image.isOk()) << image.status().toString();
  for (uint32_t x = 0; x < 2; ++x) {
    const float* p = image.value().pixel(x, 0);
    EXPECT_FLOAT_EQ(p[0], srgbToLinear(200 / 255.0f)) << x;  // not premultiplied by alpha
    EXPECT_FLOAT_EQ(p[1], srgbToLinear(100 / 255.0f)) << x;
    EXPECT_FLOAT_EQ(p[2], srgbToLinear(50 / 255.0f)) << x;
  }
  EXPECT_EQ(image.value().pixel(0, 0)[3], 0);
  EXPECT_FLOAT_EQ(image.value().pixel(1, 0)[3], 128 / 255.0f);

  // Our writer keeps them too (no division by alpha on write, no multiplication on read).
  ASSERT_TRUE(writePngSrgb((folder / "again.png").string(), image.value()).isOk());
  Result<Image> again = loadImage((folder / "again.png").string());
  ASSERT_TRUE(again.isOk());
  EXPECT_EQ(again.value().rgba, image.value().rgba);
}

TEST(ImageExr, HalfAndFloatRoundTripsAreExact) {
  fs::path folder = freshTempFolder();
  // Every value is a half (11-bit mantissa, exponent −14..15): 2^-10, 1.5, 1024, −2, …;
  // the second pixel has alpha 0 but keeps its colour.
  Image image =
      makeImage(3, 1, {0.5f, 0.25f, 0.0009765625f, 1, 1.5f, 1024, -2, 0, 0.1875f, 65504, 3.0517578125e-5f, 0.75f});
  for (ExrPixelType type : {ExrPixelType::Half, ExrPixelType::Float}) {
    std::string path = (folder / (type == ExrPixelType::Half ? "half.exr" : "float.exr")).string();
    ASSERT_TRUE(writeExr(path, image, type).isOk());
    Result<Image> read = loadImage(path);
    ASSERT_TRUE(read.isOk()) << read.status().toString();
    EXPECT_EQ(read.value().rgba, image.rgba);  // linear: no curve applied
  }
  // Float is lossless for any value, half-representable or not.
  Image awkward = makeImage(1, 1, {0.1f, 1e-20f, 123456.789f, 0.3f});
  ASSERT_TRUE(writeExr((folder / "awkward.exr").string(), awkward).isOk());
  Result<Image> read = loadImage((folder / "awkward.exr").string());
  ASSERT_TRUE(read.isOk());
  EXPECT_EQ(read.value().rgba, awkward.rgba);
}

TEST(ImageMask, BackgroundPixelsGetAlphaZero) {
  fs::path folder = freshTempFolder();
  writeRawImage(folder / "mask.png", 3, 1, 1, OIIO::TypeDesc::UINT8, std::vector<uint8_t>{255, 0, 129});
  Image image = makeImage(3, 1, {0.2f, 0.3f, 0.4f, 1, 0.2f, 0.3f, 0.4f, 1, 0.2f, 0.3f, 0.4f, 0.6f});
  ASSERT_TRUE(applyMask((folder / "mask.png").string(), &image).isOk());
  EXPECT_EQ(image.pixel(0, 0)[3], 1);
  EXPECT_EQ(image.pixel(1, 0)[3], 0);
  EXPECT_FLOAT_EQ(image.pixel(2, 0)[3], 0.6f);  // 129 / 255 > 0.5 as stored (not linearised): foreground
  EXPECT_EQ(image.pixel(1, 0)[0], 0.2f);        // colour is left alone
}

TEST(ImageMask, SizeMismatchIsAnError) {
  fs::path folder = freshTempFolder();
  writeRawImage(folder / "mask.png", 2, 2, 1, OIIO::TypeDesc::UINT8, std::vector<uint8_t>{255, 0, 0, 255});
  Image image = makeImage(3, 1, std::vector<float>(12, 1));
  Status status = applyMask((folder / "mask.png").string(), &image);
  EXPECT_EQ(status.code(), StatusCode::InvalidData);
  EXPECT_NE(status.message().find("mask.png: mask is 2x2 pixels, expected the image's 3x1"), std::string::npos)
      << status.message();
}

TEST(ImageErrors, MissingAndUnreadableFilesNameThePath) {
  fs::path folder = freshTempFolder();
  Result<Image> missing = loadImage((folder / "none.png").string());
  ASSERT_FALSE(missing.isOk());
  EXPECT_EQ(missing.status().code(), StatusCode::IoError);
  EXPECT_NE(missing.status().message().find("none.png: image file not found"), std::string::npos);

  writeTextFile(folder / "text.png", "this is not a PNG");
  Result<Image> garbage = loadImage((folder / "text.png").string());
  ASSERT_FALSE(garbage.isOk());
  EXPECT_NE(garbage.status().message().find("text.png: cannot read image"), std::string::npos)
      << garbage.status().message();
  EXPECT_FALSE(readImageSize((folder / "text.png").string()).isOk());
}

TEST(ImageErrors, AFolderIsNamedAsOne) {
  fs::path folder = freshTempFolder();
  fs::create_directories(folder / "dir.png");
  for (const Status& status :
       {loadImage((folder / "dir.png").string()).status(), readImageSize((folder / "dir.png").string()).status()}) {
    EXPECT_EQ(status.code(), StatusCode::IoError);
    EXPECT_NE(status.message().find("dir.png is a folder, not an image file"), std::string::npos) << status.message();
  }
}

// Found by the colmap_text fuzz harness (tests/fuzz/regressions/colmap_text/): the system opened
// "view.png" while OpenImageIO chose FFmpeg's reader for the ".qt" after the NUL, which leaked.
TEST(ImageErrors, NameWithNulByteIsAnError) {
  fs::path folder = freshTempFolder();
  testing_files::writeGreyPng(folder / "a.png", 2, 2);
  const std::string path = (folder / "a.png").string() + std::string("\0.qt", 4);
  for (const Status& status : {readImageSize(path).status(), loadImage(path).status()}) {
    EXPECT_EQ(status.code(), StatusCode::InvalidData);
    EXPECT_NE(status.message().find("a.png...: image file name contains a NUL byte"), std::string::npos)
        << status.message();
  }
}

TEST(ImageErrors, WritersRejectInconsistentImages) {
  fs::path folder = freshTempFolder();
  Image bad = makeImage(2, 2, std::vector<float>(15, 0));
  EXPECT_EQ(writePngSrgb((folder / "a.png").string(), bad).code(), StatusCode::InvalidArgument);
  EXPECT_EQ(writeExr((folder / "a.exr").string(), makeImage(0, 1, {})).code(), StatusCode::InvalidArgument);
  EXPECT_FALSE(fs::exists(folder / "a.png"));
  // A folder that does not exist: the atomic writer reports it, naming the path.
  Status status = writePngSrgb((folder / "no" / "b.png").string(), makeImage(1, 1, {0, 0, 0, 1}));
  EXPECT_EQ(status.code(), StatusCode::IoError);
  EXPECT_NE(status.message().find("b.png"), std::string::npos) << status.message();
}

TEST(ImageSizeHeader, ReadsSizeWithoutPixels) {
  fs::path folder = freshTempFolder();
  testing_files::writeGreyPng(folder / "a.png", 13, 7);
  Result<ImageSize> size = readImageSize((folder / "a.png").string());
  ASSERT_TRUE(size.isOk()) << size.status().toString();
  EXPECT_EQ(size.value().width, 13u);
  EXPECT_EQ(size.value().height, 7u);
}

}  // namespace
}  // namespace lfm
