// `lfmview --screenshot` as a process on the small test capture (validation layer on): the size
// of the camera, sRGB with a black background and alpha = coverage, comparable with the capture.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>

#include "app/app_test_capture.h"
#include "app/app_test_colmap.h"
#include "app/bench_orbit.h"
#include "app/capture_cameras.h"
#include "app/png_io.h"
#include "lfmformat/reader.h"
#include "lfmformat/writer.h"

namespace lfm::app {
namespace {

namespace fs = std::filesystem;
using app_testing::runCommand;
using app_testing::smallTestCapture;

fs::path scratch() {
  const fs::path folder = fs::path(::testing::TempDir()) / ("lfmview_shot_" + std::to_string(::getpid()));
  fs::create_directories(folder);
  return folder;
}

Rgba8Image screenshotOf(const std::string& lfm, const std::string& arguments, std::string* log_out = nullptr) {
  const std::string png = (scratch() / "shot.png").string();
  fs::remove(png);
  std::string log;
  const std::string command =
      std::string(LFMVIEW_PATH) + " --screenshot " + png + " " + lfm + " --validation --quiet " + arguments;
  EXPECT_EQ(runCommand(command, &log), 0) << command << "\n" << log;
  if (log_out) *log_out = log;
  Result<Rgba8Image> image = readImageRgba8(png);
  EXPECT_TRUE(image.isOk()) << image.status().toString();
  return image.isOk() ? image.value() : Rgba8Image{};
}

Rgba8Image screenshot(const std::string& arguments, std::string* log_out = nullptr) {
  return screenshotOf(smallTestCapture().lfm, arguments, log_out);
}

size_t coveredPixels(const Rgba8Image& image) {
  size_t covered = 0;
  for (size_t p = 3; p < image.pixels.size(); p += 4) covered += image.pixels[p] > 0;
  return covered;
}

TEST(Screenshot, CameraSizeBlackBackgroundAlphaIsCoverage) {
  Result<std::vector<CaptureCamera>> views = loadCaptureCameras(smallTestCapture().transforms_test);
  ASSERT_TRUE(views.isOk()) << views.status().toString();
  const Rgba8Image shot = screenshot("--camera " + smallTestCapture().transforms_test + " --frame 1 --terms 1");
  ASSERT_EQ(shot.width, views.value()[1].camera.width);
  ASSERT_EQ(shot.height, views.value()[1].camera.height);
  Result<Rgba8Image> reference = readImageRgba8(views.value()[1].image_path);
  ASSERT_TRUE(reference.isOk());
  size_t empty_not_black = 0, full = 0, disagree = 0, foreground = 0;
  for (size_t p = 0; p < size_t(shot.width) * shot.height; ++p) {
    const uint8_t* s = &shot.pixels[p * 4];
    const uint8_t* r = &reference.value().pixels[p * 4];
    if (s[3] == 0 && (s[0] | s[1] | s[2]) != 0) ++empty_not_black;
    full += s[3] == 255;
    foreground += r[3] >= 128;
    disagree += (s[3] >= 128) != (r[3] >= 128);
  }
  EXPECT_EQ(empty_not_black, 0u) << "the background must be black";
  EXPECT_GT(full, 0u);
  ASSERT_GT(foreground, 100u);
  // Same camera, same mesh: coverage differs only along silhouettes (mesh vs ray-traced edge
  // samples). 10% of the foreground is several silhouette rings at this size; a wrong camera
  // (a flipped axis, an offset principal point) disagrees on far more.
  EXPECT_LT(disagree, foreground / 10) << disagree << " of " << foreground;
}

TEST(Screenshot, WidthAndHeightScaleTheIntrinsics) {
  const Rgba8Image full = screenshot("--camera " + smallTestCapture().transforms_test + " --frame 0");
  const Rgba8Image half =
      screenshot("--camera " + smallTestCapture().transforms_test + " --frame 0 --width 48 --height 48");
  ASSERT_EQ(half.width, 48u);
  ASSERT_EQ(half.height, 48u);
  // The same view at half the size covers a quarter of the pixels; 15% for the edge pixels.
  const double ratio = double(coveredPixels(half)) / double(coveredPixels(full));
  EXPECT_NEAR(ratio, 0.25, 0.25 * 0.15) << coveredPixels(half) << " vs " << coveredPixels(full);
}

TEST(Screenshot, WithoutCameraUsesTheBenchmarkOrbit) {
  const Rgba8Image shot = screenshot("--width 160 --height 120 --mode fused");
  ASSERT_EQ(shot.width, 160u);
  ASSERT_EQ(shot.height, 120u);
  // Stop 0 of the benchmark orbit: the GPU's coverage matches the CPU silhouette estimate the
  // framing uses, evaluated at every pixel centre of the same camera. They differ only where the
  // rasterisers' edge rules differ, about one pixel along the outline, so 10 %.
  Result<LfmFile> file = readLfmFile(smallTestCapture().lfm);
  ASSERT_TRUE(file.isOk()) << file.status().toString();
  const renderer::ViewCamera camera = orbitCamera(frameOrbit(file.value(), 160, 120), 160, 120, 0);
  const double expected = silhouetteCoverage(file.value().geometry, camera, 160, 120);
  size_t covered = 0;
  bool on_border = false;
  for (uint32_t y = 0; y < shot.height; ++y) {
    for (uint32_t x = 0; x < shot.width; ++x) {
      const bool drawn = shot.pixels[(size_t(y) * shot.width + x) * 4 + 3] > 0;
      covered += drawn;
      on_border = on_border || (drawn && (x == 0 || y == 0 || x + 1 == shot.width || y + 1 == shot.height));
    }
  }
  EXPECT_NEAR(double(covered) / (160 * 120), expected, 0.1 * expected);
  EXPECT_FALSE(on_border) << "the orbit never cuts the object off";
}

// The same cameras as a COLMAP model, in either encoding, render the same pixels as the
// transforms.json they came from: frame i is image i sorted by NAME (test/r_0.png ...), the pose
// went through a quaternion, and a difference far below a float's precision cannot move a
// rasterised edge. A distorted camera renders its pinhole part, with one warning line.
TEST(Screenshot, ColmapFolderRendersLikeItsTransformsJson) {
  const std::string text = app_testing::writeTestViewsAsColmap("text", false);
  const std::string binary = app_testing::writeTestViewsAsColmap("binary", true);
  const std::string distorted = app_testing::writeTestViewsAsColmap("distorted", true, 0.05);
  for (uint32_t frame : {0u, 2u}) {
    SCOPED_TRACE("frame " + std::to_string(frame));
    const std::string which = " --frame " + std::to_string(frame) + " --terms 2";
    const Rgba8Image expected = screenshot("--camera " + smallTestCapture().transforms_test + which);
    ASSERT_GT(coveredPixels(expected), 100u);
    std::string log;
    for (const std::string& model : {text, binary}) {
      const Rgba8Image shot = screenshot("--camera " + model + which, &log);
      EXPECT_EQ(shot.width, expected.width);
      EXPECT_EQ(shot.height, expected.height);
      EXPECT_TRUE(shot.pixels == expected.pixels) << model;
      EXPECT_EQ(log.find("warning"), std::string::npos) << log;
    }
    const Rgba8Image shot = screenshot("--camera " + distorted + which, &log);
    EXPECT_TRUE(shot.pixels == expected.pixels) << "the pinhole part of the distorted camera";
    EXPECT_NE(log.find("lfmview: warning: " + distorted + ": image test/r_" + std::to_string(frame) +
                       ".png: lens distortion (k1 = 0.05) is not drawn"),
              std::string::npos)
        << log;
    EXPECT_EQ(std::count(log.begin(), log.end(), '\n'), 1) << log;
  }
}

TEST(Screenshot, BadArgumentsGiveTheirExitCodes) {
  std::string log;
  const std::string base = std::string(LFMVIEW_PATH) + " --screenshot /tmp/unused.png " + smallTestCapture().lfm;
  EXPECT_EQ(runCommand(base + " --camera " + smallTestCapture().transforms_test + " --frame 99", &log), 2) << log;
  EXPECT_NE(log.find("--frame"), std::string::npos) << log;
  log.clear();
  EXPECT_EQ(runCommand(base + " --camera /nonexistent/transforms.json", &log), 4) << log;
  log.clear();
  EXPECT_EQ(runCommand(std::string(LFMVIEW_PATH) + " --screenshot /nonexistent/dir/out.png " + smallTestCapture().lfm +
                           " --quiet",
                       &log),
            4)
      << log;
}

// World (x, y, z) → (x, −z, y): the quarter turn about X that takes +Z to −Y (a COLMAP-style
// capture's up). Exact in floating point: it only moves and negates coordinates.
Vec3 turnedToMinusY(const Vec3& v) { return {v.x, -v.z, v.y}; }

// The small capture's .lfm turned so that its up is −Y, with META saying so, written losslessly
// (re-quantising turned positions would move them).
std::string turnedCapture() {
  Result<LfmFile> read = readLfmFile(smallTestCapture().lfm);
  EXPECT_TRUE(read.isOk()) << read.status().toString();
  LfmFile file = std::move(read).value();
  for (size_t i = 0; i + 2 < file.geometry.positions.size(); i += 3) {
    float* p = &file.geometry.positions[i];
    const Vec3 turned = turnedToMinusY({p[0], p[1], p[2]});
    p[0] = turned.x, p[1] = turned.y, p[2] = turned.z;
  }
  file.geometry.position_quantization_bits = 0;
  for (VertexFrame& frame : file.frames) {
    frame.tangent = turnedToMinusY(frame.tangent);
    frame.bitangent = turnedToMinusY(frame.bitangent);
    frame.normal = turnedToMinusY(frame.normal);
  }
  for (Segment& segment : file.segments) {
    const Vec3 a = turnedToMinusY(segment.bounds_min), b = turnedToMinusY(segment.bounds_max);
    segment.bounds_min = {std::min(a.x, b.x), std::min(a.y, b.y), std::min(a.z, b.z)};
    segment.bounds_max = {std::max(a.x, b.x), std::max(a.y, b.y), std::max(a.z, b.z)};
  }
  file.metadata_json = R"({"capture": {"up_axis": "-y"}})";
  const std::string path = (scratch() / "turned.lfm").string();
  const Status written = writeLfmFile(path, file);
  EXPECT_TRUE(written.isOk()) << written.toString();
  return path;
}

struct ImageDifference {
  size_t pixels = 0, differing = 0;  // differing: any channel off by more than 8 levels
  double mean_absolute = 0;          // over all channels, 8-bit levels
};

ImageDifference difference(const Rgba8Image& a, const Rgba8Image& b) {
  ImageDifference d;
  EXPECT_EQ(a.pixels.size(), b.pixels.size());
  d.pixels = std::min(a.pixels.size(), b.pixels.size()) / 4;
  for (size_t p = 0; p < d.pixels; ++p) {
    bool differs = false;
    for (size_t c = 0; c < 4; ++c) {
      const int delta = std::abs(int(a.pixels[p * 4 + c]) - int(b.pixels[p * 4 + c]));
      d.mean_absolute += delta;
      differs = differs || delta > 8;
    }
    d.differing += differs;
  }
  d.mean_absolute /= 4.0 * std::max<size_t>(d.pixels, 1);
  return d;
}

// --screenshot --frame i without --camera honours --up: a capture turned to −Y up, whose META
// records "-y", is orbited as the original was around +Z (auto reads META); --up z on it shows
// something else. The two scenes are the same numbers in another order, so only rounding in the
// framing and the transforms may differ: at most 1 % of the pixels by more than 8 levels (a
// silhouette pixel or two flipping; measured: none, stop 0 bit-identical), against a quarter of
// them for a wrong axis (measured: 31 %).
TEST(Screenshot, OrbitHonoursTheUpAxisOfTheFile) {
  const std::string turned = turnedCapture();
  for (const char* stop : {"0", "7"}) {
    SCOPED_TRACE(std::string("stop ") + stop);
    const std::string size = std::string(" --width 128 --height 96 --format rgba8 --frame ") + stop;
    const Rgba8Image original = screenshot(size);
    const Rgba8Image automatic = screenshotOf(turned, size);
    const ImageDifference same = difference(original, automatic);
    EXPECT_LE(same.differing, same.pixels / 100) << "mean |difference| " << same.mean_absolute;
    const Rgba8Image given = screenshotOf(turned, size + " --up=-y");
    EXPECT_EQ(given.pixels, automatic.pixels) << "--up -y is what auto read from META";
    const Rgba8Image wrong = screenshotOf(turned, size + " --up z");
    EXPECT_GT(difference(original, wrong).differing, original.pixels.size() / 4 / 4);
  }
}

}  // namespace
}  // namespace lfm::app
