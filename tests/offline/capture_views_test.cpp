#include "offline/capture/capture_views.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "capture_test_files.h"
#include "offline/capture/image_resize.h"

namespace lfm {
namespace {

namespace fs = std::filesystem;

// A width × height EXR with a colour gradient, and a frame for it whose camera says so.
CaptureFrame gradientFrame(const fs::path& folder, uint32_t width, uint32_t height) {
  Image image;
  image.width = width, image.height = height;
  image.rgba.resize(size_t(width) * height * 4);
  for (uint32_t y = 0; y < height; ++y) {
    for (uint32_t x = 0; x < width; ++x) {
      float* px = image.pixel(x, y);
      px[0] = float(x) / width, px[1] = float(y) / height, px[2] = 0.25f, px[3] = 1;
    }
  }
  const fs::path path = folder / ("g" + std::to_string(width) + "x" + std::to_string(height) + ".exr");
  EXPECT_TRUE(writeExr(path.string(), image).isOk());
  CaptureFrame frame;
  frame.camera.intrinsics = {width, height, 0.9 * width, 0.9 * width, 0.47 * width, 0.52 * height, -0.1, 0.02, 0, 0};
  frame.camera.position = {0, 0, 5};
  frame.image_path = path.string();
  return frame;
}

TEST(CaptureViews, LargerImagesAreResizedWithTheirCameras) {
  const fs::path folder = testing_files::freshTempFolder();
  const std::vector<CaptureFrame> frames = {gradientFrame(folder, 96, 64), gradientFrame(folder, 40, 30),
                                            gradientFrame(folder, 96, 64)};
  CaptureLoadStats stats;
  Result<std::vector<CaptureView>> views = loadCaptureViews(frames, {.threads = 2, .max_image_size = 48}, &stats);
  ASSERT_TRUE(views.isOk()) << views.status().toString();
  for (size_t i : {size_t(0), size_t(2)}) {
    const CaptureView& view = views.value()[i];
    EXPECT_EQ(view.image.width, 48u);
    EXPECT_EQ(view.image.height, 32u);
    const CameraIntrinsics expected = resizedIntrinsics(frames[i].camera.intrinsics, 48, 32);
    EXPECT_EQ(view.camera.intrinsics.width, 48u);
    EXPECT_EQ(view.camera.intrinsics.fx, expected.fx);
    EXPECT_EQ(view.camera.intrinsics.cy, expected.cy);
    EXPECT_EQ(view.camera.intrinsics.k1, -0.1);
    EXPECT_EQ(view.camera.position, frames[i].camera.position);
    // The gradient is linear, so filtering keeps it: new pixel x's centre is old position
    // (x + 0.5) · 2, where the red channel is (2x + 1 − 0.5) / 96 (the old pixel centres' values).
    for (uint32_t x = 2; x + 2 < 48; ++x) EXPECT_NEAR(view.image.pixel(x, 16)[0], (2.0 * x + 0.5) / 96, 1e-5) << x;
  }
  // Within the limit: as stored.
  EXPECT_EQ(views.value()[1].image.width, 40u);
  EXPECT_EQ(views.value()[1].camera.intrinsics.fx, frames[1].camera.intrinsics.fx);
  EXPECT_EQ(stats.images, 3u);
  EXPECT_EQ(stats.images_resized, 2u);
  EXPECT_EQ(stats.max_image_size, 48u);
  EXPECT_EQ(stats.pixels, 2u * 48 * 32 + 40 * 30);
  ASSERT_EQ(stats.sizes.size(), 2u);
  EXPECT_EQ(stats.sizes[0].images, 2u);
  EXPECT_EQ(stats.sizes[0].original.width, 96u);
  EXPECT_EQ(stats.sizes[0].loaded.height, 32u);
  EXPECT_EQ(stats.sizes[1].images, 1u);
  EXPECT_EQ(stats.sizes[1].loaded.width, 40u);
}

TEST(CaptureViews, ImagesWithinTheLimitAreUntouched) {
  const fs::path folder = testing_files::freshTempFolder();
  const std::vector<CaptureFrame> frames = {gradientFrame(folder, 96, 64)};
  Result<std::vector<CaptureView>> plain = loadCaptureViews(frames, {}, nullptr);
  ASSERT_TRUE(plain.isOk()) << plain.status().toString();
  for (uint32_t limit : {96u, 97u, 65536u}) {
    CaptureLoadStats stats;
    Result<std::vector<CaptureView>> views = loadCaptureViews(frames, {.max_image_size = limit}, &stats);
    ASSERT_TRUE(views.isOk()) << views.status().toString();
    EXPECT_EQ(views.value()[0].image.rgba, plain.value()[0].image.rgba) << limit;  // bit for bit
    EXPECT_EQ(views.value()[0].camera.intrinsics.fx, frames[0].camera.intrinsics.fx);
    EXPECT_EQ(views.value()[0].camera.intrinsics.cx, frames[0].camera.intrinsics.cx);
    EXPECT_EQ(stats.images_resized, 0u);
  }
}

TEST(CaptureViews, MaskIsResizedWithTheImage) {
  // A 64 × 64 opaque grey image and a mask marking its right half: halved, the object is the
  // right 16 columns (the edge at x = 32 lands at x = 16), all 32 rows.
  const fs::path folder = testing_files::freshTempFolder();
  testing_files::writeGreyPng(folder / "image.png", 64, 64);
  Image mask;
  mask.width = mask.height = 64;
  mask.rgba.resize(64 * 64 * 4);
  for (uint32_t y = 0; y < 64; ++y) {
    for (uint32_t x = 0; x < 64; ++x) {
      float* px = mask.pixel(x, y);
      px[0] = px[1] = px[2] = x >= 32 ? 1.0f : 0.0f, px[3] = 1;
    }
  }
  ASSERT_TRUE(writePngSrgb((folder / "mask.png").string(), mask).isOk());
  CaptureFrame frame;
  frame.camera.intrinsics = {64, 64, 60, 60, 32, 32};
  frame.image_path = (folder / "image.png").string();
  frame.mask_path = (folder / "mask.png").string();
  CaptureLoadStats stats;
  Result<std::vector<CaptureView>> views = loadCaptureViews({frame}, {.max_image_size = 32}, &stats);
  ASSERT_TRUE(views.isOk()) << views.status().toString();
  const Image& image = views.value()[0].image;
  ASSERT_EQ(image.width, 32u);
  EXPECT_EQ(stats.foreground_pixels, 16u * 32u);
  for (uint32_t x = 0; x < 32; ++x) EXPECT_EQ(image.pixel(x, 10)[3] > 0.5f, x >= 16) << x;
  // The object's grey: writeGreyPng's 0.5 through its 8-bit sRGB code.
  const float grey = srgbToLinear(std::round(linearToSrgb(0.5f) * 255) / 255);
  EXPECT_NEAR(image.pixel(24, 10)[0], grey, 1e-5f);
}

TEST(CaptureViews, NonFinitePixelsAreMaskedBeforeResizing) {
  // A NaN would spread through the filter to its neighbours; masked first, it only lowers their
  // coverage.
  const fs::path folder = testing_files::freshTempFolder();
  Image image;
  image.width = 32, image.height = 32;
  image.rgba.assign(32 * 32 * 4, 0.5f);
  for (size_t p = 3; p < image.rgba.size(); p += 4) image.rgba[p] = 1;
  image.pixel(10, 10)[1] = NAN;
  image.pixel(20, 5)[0] = INFINITY;
  ASSERT_TRUE(writeExr((folder / "v.exr").string(), image).isOk());
  CaptureFrame frame;
  frame.camera.intrinsics = {32, 32, 30, 30, 16, 16};
  frame.image_path = (folder / "v.exr").string();
  CaptureLoadStats stats;
  Result<std::vector<CaptureView>> views = loadCaptureViews({frame}, {.max_image_size = 16}, &stats);
  ASSERT_TRUE(views.isOk()) << views.status().toString();
  EXPECT_EQ(stats.non_finite_pixels, 2u);
  for (float value : views.value()[0].image.rgba) ASSERT_TRUE(std::isfinite(value));
}

}  // namespace
}  // namespace lfm
