// Foreground PSNR / APE (dissertation §6.3) on images small enough to compute by hand.
#include <gtest/gtest.h>

#include <cmath>

#include "offline/capture/image_error.h"

namespace lfm {
namespace {

Rgba8Image image(uint32_t width, uint32_t height, std::vector<uint8_t> pixels) { return {width, height, pixels}; }

TEST(ImageError, HandComputedPsnrAndApeOverForegroundOnly) {
  // Pixel 0: foreground, off by (3, 0, −3); pixel 1: foreground (alpha 128 > 0.5), off by (6, 6, 6);
  // pixel 2: background (alpha 127 ≤ 0.5), off by 255 everywhere — must not count.
  const Rgba8Image reference = image(3, 1, {100, 100, 100, 255, 50, 60, 70, 128, 0, 0, 0, 127});
  const Rgba8Image render = image(3, 1, {103, 100, 97, 255, 56, 66, 76, 200, 255, 255, 255, 255});
  Result<ImageErrorSums> sums = foregroundError(render, reference);
  ASSERT_TRUE(sums.isOk()) << sums.status().toString();
  EXPECT_EQ(sums.value().foreground_pixels, 2u);
  EXPECT_EQ(sums.value().squared_error, 9 + 0 + 9 + 36 * 3);
  EXPECT_EQ(sums.value().absolute_error, 3 + 0 + 3 + 6 * 3);
  // MSE = 126 / 6 = 21; PSNR = 10 log10(65025 / 21) = 34.9087... dB; APE = 24 / 6 = 4.
  EXPECT_NEAR(psnrDb(sums.value()), 10 * std::log10(65025.0 / 21.0), 1e-12);
  EXPECT_NEAR(psnrDb(sums.value()), 34.9087, 1e-4);
  EXPECT_DOUBLE_EQ(averagePixelError(sums.value()), 4.0);
}

TEST(ImageError, EmptyRenderOverForegroundCountsAsBlack) {
  // The render left the foreground pixel empty (0, 0, 0, 0): an error of the reference's colour.
  const Rgba8Image reference = image(1, 1, {30, 60, 90, 255});
  const Rgba8Image render = image(1, 1, {0, 0, 0, 0});
  Result<ImageErrorSums> sums = foregroundError(render, reference);
  ASSERT_TRUE(sums.isOk());
  EXPECT_EQ(sums.value().foreground_pixels, 1u);
  EXPECT_DOUBLE_EQ(averagePixelError(sums.value()), 60.0);
  EXPECT_NEAR(psnrDb(sums.value()), 10 * std::log10(65025.0 / ((900 + 3600 + 8100) / 3.0)), 1e-12);
}

TEST(ImageError, IdenticalForegroundIsInfiniteAndNoForegroundIsNan) {
  const Rgba8Image reference = image(2, 1, {10, 20, 30, 255, 1, 2, 3, 0});
  const Rgba8Image render = image(2, 1, {10, 20, 30, 255, 200, 200, 200, 255});  // differs on background only
  Result<ImageErrorSums> sums = foregroundError(render, reference);
  ASSERT_TRUE(sums.isOk());
  EXPECT_TRUE(std::isinf(psnrDb(sums.value())) && psnrDb(sums.value()) > 0);
  EXPECT_EQ(averagePixelError(sums.value()), 0.0);
  EXPECT_TRUE(std::isnan(psnrDb(ImageErrorSums{})));
  EXPECT_TRUE(std::isnan(averagePixelError(ImageErrorSums{})));
}

TEST(ImageError, PoolsPixelsNotViews) {
  // View a: 1 pixel with squared error 3 · 100; view b: 3 pixels without error. Pooled MSE is
  // 300 / 12 = 25, not the mean of the views' MSEs (100 and 0).
  Result<ImageErrorSums> a = foregroundError(image(1, 1, {10, 10, 10, 255}), image(1, 1, {0, 0, 0, 255}));
  Result<ImageErrorSums> b =
      foregroundError(image(3, 1, std::vector<uint8_t>(12, 255)), image(3, 1, std::vector<uint8_t>(12, 255)));
  ASSERT_TRUE(a.isOk() && b.isOk());
  ImageErrorSums pooled = a.value();
  pooled += b.value();
  EXPECT_EQ(pooled.foreground_pixels, 4u);
  EXPECT_NEAR(psnrDb(pooled), 10 * std::log10(65025.0 / 25.0), 1e-12);
}

TEST(ImageError, SizeMismatchIsAnError) {
  Result<ImageErrorSums> sums = foregroundError(image(1, 1, {0, 0, 0, 0}), image(1, 2, std::vector<uint8_t>(8, 0)));
  ASSERT_FALSE(sums.isOk());
  EXPECT_NE(sums.status().message().find("1x2"), std::string::npos) << sums.status().message();
}

TEST(ImageError, LinearImagesAreComparedAsTheirSrgb8Encoding) {
  // The converter's renders are linear floats: they are compared as a viewer shows them, so
  // values the 8-bit encoding cannot tell apart are no error, and the units are 8-bit steps.
  Image reference, rendered;
  reference.width = rendered.width = 2;
  reference.height = rendered.height = 1;
  reference.rgba = {1, 1, 1, 1, 0.5f, 0.5f, 0.5f, 0};  // pixel 1 is background
  rendered.rgba = {1, 1, 1, 1, 0, 0, 0, 0};
  Result<ImageErrorSums> sums = foregroundError(rendered, reference);
  ASSERT_TRUE(sums.isOk());
  EXPECT_EQ(sums.value().foreground_pixels, 1u);
  EXPECT_TRUE(std::isinf(psnrDb(sums.value())));
  rendered.rgba[0] = 1.0001f;  // clamped: still white
  rendered.rgba[1] = 0.9999f;  // sRGB 254.99: rounds to 255
  EXPECT_TRUE(std::isinf(psnrDb(foregroundError(rendered, reference).value())));
  rendered.rgba[0] = rendered.rgba[1] = rendered.rgba[2] = 0;  // foreground left black
  sums = foregroundError(rendered, reference);
  EXPECT_NEAR(psnrDb(sums.value()), 0.0, 1e-9);  // MSE 255² in 8-bit units
  EXPECT_NEAR(averagePixelError(sums.value()), 255.0, 1e-9);
  // Mid grey: linear 0.2140 is sRGB 128/255 (0.50196), one step off a reference at 127.
  rendered.rgba[0] = rendered.rgba[1] = rendered.rgba[2] = srgbToLinear(128 / 255.0f);
  reference.rgba[0] = reference.rgba[1] = reference.rgba[2] = srgbToLinear(127 / 255.0f);
  sums = foregroundError(rendered, reference);
  EXPECT_DOUBLE_EQ(averagePixelError(sums.value()), 1.0);
  EXPECT_NEAR(psnrDb(sums.value()), 10 * std::log10(65025.0), 1e-9);
}

}  // namespace
}  // namespace lfm
