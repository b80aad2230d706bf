#include "offline/capture/image_resize.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>

namespace lfm {
namespace {

Image makeImage(uint32_t width, uint32_t height, const std::function<std::array<float, 4>(uint32_t, uint32_t)>& at) {
  Image image;
  image.width = width, image.height = height;
  image.rgba.resize(size_t(width) * height * 4);
  for (uint32_t y = 0; y < height; ++y) {
    for (uint32_t x = 0; x < width; ++x) {
      const std::array<float, 4> px = at(x, y);
      std::copy(px.begin(), px.end(), image.pixel(x, y));
    }
  }
  return image;
}

// Where row y's channel 0 crosses 0.5, in pixel coordinates (corner convention: pixel i's centre is
// i + 0.5), linearly interpolated between the centres on either side.
double crossingAt(const Image& image, uint32_t y) {
  for (uint32_t x = 0; x + 1 < image.width; ++x) {
    const float a = image.pixel(x, y)[0], b = image.pixel(x + 1, y)[0];
    if (a < 0.5f && b >= 0.5f) return x + 0.5 + (0.5 - a) / (b - a);
  }
  return -1;
}

// A vertical edge from 0 to 1 at x = edge of a width-wide image.
Image edgeImage(uint32_t width, uint32_t height, uint32_t edge) {
  return makeImage(width, height, [=](uint32_t x, uint32_t) -> std::array<float, 4> {
    const float v = x < edge ? 0.0f : 1.0f;
    return {v, v, v, 1};
  });
}

TEST(LimitedImageSize, LongestSideBecomesTheLimitAndTheAspectRatioStays) {
  auto limited = [](uint32_t w, uint32_t h, uint32_t n) {
    const ImageSize s = limitedImageSize({w, h}, n);
    return std::to_string(s.width) + "x" + std::to_string(s.height);
  };
  EXPECT_EQ(limited(2832, 2128, 1024), "1024x769");  // 769.45 rounds down
  EXPECT_EQ(limited(2128, 2832, 1024), "769x1024");
  EXPECT_EQ(limited(300, 200, 100), "100x67");  // 66.67 rounds up
  EXPECT_EQ(limited(128, 128, 64), "64x64");
  EXPECT_EQ(limited(65536, 3, 16), "16x1");         // never 0
  EXPECT_EQ(limited(1024, 769, 1024), "1024x769");  // within: untouched
  EXPECT_EQ(limited(500, 400, 2000), "500x400");
  EXPECT_EQ(limited(2832, 2128, 0), "2832x2128");  // 0 = no limit
}

TEST(ResizeImage, UniformColourStaysThatColour) {
  // 97 × 61 → 40 × 25: a ratio with no common factor, so every new pixel's filter weights differ.
  Image image = makeImage(97, 61, [](uint32_t, uint32_t) -> std::array<float, 4> { return {0.2f, 0.5f, 0.8f, 1}; });
  ASSERT_TRUE(resizeImage(&image, 40, 25).isOk());
  ASSERT_EQ(image.width, 40u);
  ASSERT_EQ(image.height, 25u);
  ASSERT_EQ(image.rgba.size(), 40u * 25u * 4u);
  const float expected[4] = {0.2f, 0.5f, 0.8f, 1};
  float worst = 0;
  for (size_t i = 0; i < image.rgba.size(); ++i) worst = std::max(worst, std::fabs(image.rgba[i] - expected[i % 4]));
  EXPECT_LT(worst, 1e-6f);  // the filter's weights sum to 1 everywhere, borders included
}

TEST(ResizeImage, EdgeStaysInPlace) {
  // Halving: the edge at x = 64 of 128 lands at x = 32 (a half-pixel shift would put it at 31.5
  // or 32.5). By symmetry the crossing is exact here, up to float rounding.
  const Image halved = [] {
    Image image = edgeImage(128, 8, 64);
    EXPECT_TRUE(resizeImage(&image, 64, 4).isOk());
    return image;
  }();
  for (uint32_t y = 0; y < halved.height; ++y) EXPECT_NEAR(crossingAt(halved, y), 32.0, 1e-3) << y;
  // A non-integer ratio, the edge off-centre: 100 → 40, x = 30 → 12. The sampled profile is not
  // symmetric about the edge, so its crossing is near, not at, 12; a half-pixel shift is 0.5 away.
  Image image = edgeImage(100, 10, 30);
  ASSERT_TRUE(resizeImage(&image, 40, 4).isOk());
  for (uint32_t y = 0; y < image.height; ++y) EXPECT_NEAR(crossingAt(image, y), 12.0, 0.1) << y;
}

TEST(ResizeImage, IsFilteredNotPointSampled) {
  // One-pixel stripes, 0 and 1: a filter gives their mean, 0.5, wherever it averages; point or
  // nearest sampling would give 0 or 1 everywhere.
  Image image = makeImage(128, 16, [](uint32_t x, uint32_t) -> std::array<float, 4> {
    const float v = float(x % 2);
    return {v, v, v, 1};
  });
  ASSERT_TRUE(resizeImage(&image, 64, 8).isOk());
  for (uint32_t y = 0; y < image.height; ++y) {
    for (uint32_t x = 1; x + 1 < image.width; ++x) EXPECT_NEAR(image.pixel(x, y)[0], 0.5f, 0.02f) << x << "," << y;
  }
}

TEST(ResizeImage, BackgroundColourDoesNotBleedIntoTheObject) {
  // Left half background (alpha 0) in red, right half object in green: after resizing, every pixel
  // with coverage is green (colour weighted by alpha), and coverage falls across the edge.
  Image image = makeImage(64, 8, [](uint32_t x, uint32_t) -> std::array<float, 4> {
    return x < 32 ? std::array<float, 4>{1, 0, 0, 0} : std::array<float, 4>{0, 1, 0, 1};
  });
  ASSERT_TRUE(resizeImage(&image, 32, 4).isOk());
  for (uint32_t x = 0; x < image.width; ++x) {
    const float* px = image.pixel(x, 2);
    EXPECT_GE(px[3], 0.0f);
    EXPECT_LE(px[3], 1.0f);
    if (px[3] > 0) {
      EXPECT_NEAR(px[0], 0.0f, 1e-6f) << x;
      EXPECT_NEAR(px[1], 1.0f, 1e-5f) << x;
    }
    EXPECT_EQ(px[3] > 0.5f, x >= 16) << x;  // the silhouette stays at x = 16
  }
  EXPECT_EQ(image.pixel(0, 2)[3], 0.0f);
  EXPECT_NEAR(image.pixel(31, 2)[3], 1.0f, 1e-6f);
}

TEST(ResizeImage, ValuesStayInTheirRange) {
  // A non-negative filter: no ringing below 0 or above 1 next to hard edges (a checkerboard of
  // 3-pixel squares, values 0 and 1, alpha 0 and 1).
  Image image = makeImage(90, 60, [](uint32_t x, uint32_t y) -> std::array<float, 4> {
    const float v = float((x / 3 + y / 3) % 2);
    return {v, 1 - v, v, (x / 5) % 2 ? 1.0f : 0.0f};
  });
  ASSERT_TRUE(resizeImage(&image, 37, 25).isOk());
  for (float value : image.rgba) {
    EXPECT_GE(value, 0.0f);
    EXPECT_LE(value, 1.0f + 1e-6f);
  }
}

TEST(ResizeImage, RejectsAnEmptySize) {
  Image image = edgeImage(8, 8, 4);
  EXPECT_EQ(resizeImage(&image, 0, 4).code(), StatusCode::InvalidArgument);
  EXPECT_EQ(image.width, 8u);
}

}  // namespace
}  // namespace lfm
