#include "app/viewer.h"

#include <gtest/gtest.h>

#include <GLFW/glfw3.h>

#include <algorithm>
#include <filesystem>
#include <string>

#include "app/window_test_support.h"
#include "lfmformat/cli/exit_codes.h"

namespace lfm::app_testing {
namespace {

// Draws that put something on screen: a frame of only background would make comparisons moot.
size_t coveredPixels(const std::vector<uint8_t>& rgba) {
  size_t covered = 0;
  for (size_t i = 3; i < rgba.size(); i += 4) covered += rgba[i] > 0;
  return covered;
}

void expectSwapchainMatchesFramebuffer(const app::Viewer& viewer) {
  int width = 0, height = 0;
  glfwGetFramebufferSize(viewer.window(), &width, &height);
  EXPECT_EQ(viewer.swapchain().extent.width, uint32_t(width));
  EXPECT_EQ(viewer.swapchain().extent.height, uint32_t(height));
}

TEST_F(WindowTest, OpensAndRendersFrames) {
  app::ViewerOptions options;
  options.width = 320;
  options.height = 240;
  options.synchronization_validation = true;  // the swapchain path's barriers and semaphores too
  openViewer(options);
  presentFrames(10);
  expectSwapchainMatchesFramebuffer(*viewer_);
  EXPECT_EQ(viewer_->stats().swapchains_created, 1u);  // no resize: no recreation
  EXPECT_NE(viewer_->swapchain().format, VK_FORMAT_UNDEFINED);
  // The overlay reports what is drawn.
  const std::vector<std::string> lines = viewer_->overlayLines();
  ASSERT_GE(lines.size(), 4u);
  EXPECT_EQ(lines[0].rfind("FPS ", 0), 0u) << lines[0];
  EXPECT_NE(lines[2].find("triangles " + std::to_string(viewer_->renderer().sceneTriangleCount())), std::string::npos)
      << lines[2];
  EXPECT_NE(lines[3].find("GPU textures"), std::string::npos) << lines[3];
}

// Two frames in flight (renderer::kFramesInFlight): consecutive frames record into alternating
// slots, and the overlap stays clean under synchronisation validation (TearDown checks its
// messages) through what touches in-flight resources: a resize (new targets and swapchain), a
// texture reload (T: the scene replaced) and a window screenshot (a frame waited for).
TEST_F(WindowTest, TwoFramesInFlightAlternateSlotsCleanlyUnderSynchronisationValidation) {
  static_assert(renderer::kFramesInFlight == 2);
  app::ViewerOptions options;
  options.width = 160;
  options.height = 120;
  options.vsync = false;
  options.synchronization_validation = true;
  options.screenshot_dir = ::testing::TempDir();
  openViewer(options);
  for (uint32_t frame = 0; frame < 6; ++frame) {
    auto slot = viewer_->renderer().waitForFrameSlot();
    ASSERT_TRUE(slot.isOk()) << slot.status().toString();
    EXPECT_EQ(slot.value(), frame % 2) << "frame " << frame;
    ASSERT_EQ(viewer_->frame(), app::FrameOutcome::Presented) << viewer_->failure().message;
  }
  glfwSetWindowSize(viewer_->window(), 200, 150);
  presentFrames(3);
  viewer_->onKey(GLFW_KEY_T);  // reloads the scene (or notes that one upload exists) with a frame pending
  presentFrames(3);
  auto shot = viewer_->screenshotFromWindow(false);
  ASSERT_TRUE(shot.isOk()) << shot.status().toString();
  EXPECT_GT(coveredPixels(shot.value().pixels), 0u);
  presentFrames(2);
  expectSwapchainMatchesFramebuffer(*viewer_);
}

TEST_F(WindowTest, SurvivesAResizeStorm) {
  app::ViewerOptions options;
  options.width = 200;
  options.height = 150;
  options.vsync = false;
  options.screenshot_dir = ::testing::TempDir();
  openViewer(options);
  presentFrames(2);
  const int sizes[][2] = {{1, 1}, {400, 300}, {17, 333}, {640, 8}, {1, 90}, {250, 250}};
  for (int i = 0; i < 30; ++i) {
    const int* size = sizes[i % 6];
    glfwSetWindowSize(viewer_->window(), size[0] + i, size[1] + (i % 3));
    // Half the time a frame at once, half the time two resizes before the next frame.
    if (i % 2 == 1 || i % 4 == 0) presentFrames(1);
    if (HasFatalFailure()) return;
  }
  glfwSetWindowSize(viewer_->window(), 1, 1);
  presentFrames(1);
  viewer_->onKey(GLFW_KEY_S);  // a screenshot of a 1 × 1 window, with the overlay clipped to it

  presentFrames(2);
  expectSwapchainMatchesFramebuffer(*viewer_);
  glfwSetWindowSize(viewer_->window(), 240, 180);
  presentFrames(2);
  expectSwapchainMatchesFramebuffer(*viewer_);
  EXPECT_GE(viewer_->stats().swapchains_created, 20u);
}

TEST_F(WindowTest, SurvivesMinimiseAndRestore) {
  app::ViewerOptions options;
  options.width = 160;
  options.height = 120;
  openViewer(options);
  presentFrames(2);
  glfwIconifyWindow(viewer_->window());
  // Without a window manager Xvfb keeps the window's size, so frames may still be presented; with
  // one the framebuffer is 0 × 0 and frames are skipped. Either way nothing may fail.
  for (int i = 0; i < 5; ++i) {
    const app::FrameOutcome outcome = viewer_->frame();
    ASSERT_TRUE(outcome == app::FrameOutcome::Presented || outcome == app::FrameOutcome::Skipped)
        << viewer_->failure().message;
  }
  glfwRestoreWindow(viewer_->window());
  presentFrames(3);
  expectSwapchainMatchesFramebuffer(*viewer_);
}

TEST(SwapchainExtent, EmptyFramebufferMeansMinimised) {
  VkSurfaceCapabilitiesKHR caps{};
  caps.currentExtent = {UINT32_MAX, UINT32_MAX};  // the window decides
  caps.minImageExtent = {1, 1};
  caps.maxImageExtent = {4096, 4096};
  EXPECT_EQ(app::chooseExtent(caps, 0, 0).width, 0u);
  EXPECT_EQ(app::chooseExtent(caps, 640, 0).height, 0u);
  EXPECT_EQ(app::chooseExtent(caps, 8000, 3).width, 4096u);
  EXPECT_EQ(app::chooseExtent(caps, 8000, 3).height, 3u);
  caps.currentExtent = {300, 200};  // X11: the surface's size wins
  EXPECT_EQ(app::chooseExtent(caps, 310, 210).width, 300u);
}

TEST(SwapchainPresentMode, VsyncIsFifoElseTheFastestOffered) {
  const std::vector<VkPresentModeKHR> all = {VK_PRESENT_MODE_IMMEDIATE_KHR, VK_PRESENT_MODE_FIFO_KHR,
                                             VK_PRESENT_MODE_MAILBOX_KHR};
  EXPECT_EQ(app::choosePresentMode(all, true), VK_PRESENT_MODE_FIFO_KHR);
  EXPECT_EQ(app::choosePresentMode(all, false), VK_PRESENT_MODE_MAILBOX_KHR);
  EXPECT_EQ(app::choosePresentMode({VK_PRESENT_MODE_FIFO_KHR, VK_PRESENT_MODE_IMMEDIATE_KHR}, false),
            VK_PRESENT_MODE_IMMEDIATE_KHR);
  EXPECT_EQ(app::choosePresentMode({VK_PRESENT_MODE_FIFO_KHR}, false), VK_PRESENT_MODE_FIFO_KHR);
}

// The window receives exactly the offscreen render of the same camera. Bit-exact: the renderer
// copies (RGBA swapchains) or blits sRGB to sRGB at the same size with nearest filtering
// (BGRA swapchains), and the decode/encode pair of a blit returns each 8-bit value.
TEST_F(WindowTest, WindowScreenshotEqualsOffscreenRenderOfTheCapturedCamera) {
  const TestCapture& capture = smallTestCapture();
  ASSERT_FALSE(capture.lfm.empty());
  app::ViewerOptions options;
  options.camera_path = capture.transforms_test;
  options.camera_frame = 1;
  options.width = 96;  // the capture's image size, so the captured intrinsics apply unchanged
  options.height = 96;
  openViewer(options);
  presentFrames(1);
  auto window = viewer_->screenshotFromWindow();
  ASSERT_TRUE(window.isOk()) << window.status().toString();
  EXPECT_TRUE(viewer_->swapchain().can_capture) << "lavapipe's X11 swapchain should be readable";

  const Rgba8Image& shot = window.value();
  renderer::FrameSettings settings = viewer_->frameSettings();
  settings.readback = true;
  auto offscreen = viewer_->renderer().render(viewer_->cameraFor(shot.width, shot.height), settings);
  ASSERT_TRUE(offscreen.isOk()) << offscreen.status().toString();
  ASSERT_EQ(offscreen.value().width, shot.width);
  ASSERT_EQ(offscreen.value().height, shot.height);
  EXPECT_EQ(shot.width, 96u);
  const std::vector<uint8_t>& expected = offscreen.value().output;
  ASSERT_EQ(shot.pixels.size(), expected.size());
  EXPECT_GT(coveredPixels(expected), expected.size() / 4 / 10) << "the object should cover part of the view";
  size_t differing = 0;
  for (size_t i = 0; i < expected.size(); ++i) differing += shot.pixels[i] != expected[i];
  EXPECT_EQ(differing, 0u) << "of " << expected.size() << " bytes";
}

// The overlay draws over the frame (only where its rectangles are) when the screenshot keeps it.
TEST_F(WindowTest, OverlayChangesOnlyTheTopLeftCorner) {
  app::ViewerOptions options;
  options.width = 400;
  options.height = 300;
  openViewer(options);
  presentFrames(1);
  auto plain = viewer_->screenshotFromWindow(false);
  auto with_overlay = viewer_->screenshotFromWindow(true);
  ASSERT_TRUE(plain.isOk() && with_overlay.isOk());
  const Rgba8Image& a = plain.value();
  const Rgba8Image& b = with_overlay.value();
  ASSERT_EQ(a.pixels.size(), b.pixels.size());
  size_t changed = 0, changed_outside = 0;
  for (uint32_t y = 0; y < a.height; ++y)
    for (uint32_t x = 0; x < a.width; ++x) {
      const size_t i = (size_t(y) * a.width + x) * 4;
      const bool differs = a.pixels[i] != b.pixels[i] || a.pixels[i + 1] != b.pixels[i + 1];
      changed += differs;
      // The overlay's lines are at most ~100 px tall at scale 1 and start at the top left.
      changed_outside += differs && y > 120;
    }
  EXPECT_GT(changed, 1000u);
  EXPECT_EQ(changed_outside, 0u);
}

TEST_F(WindowTest, KeysChangeTermsModeTexturesAndSaveScreenshots) {
  const std::filesystem::path dir = std::filesystem::path(::testing::TempDir()) / "lfmview_shots";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  app::ViewerOptions options;
  options.width = 128;
  options.height = 96;
  options.screenshot_dir = dir.string();
  openViewer(options);
  presentFrames(1);
  viewer_->onKey(GLFW_KEY_0);
  EXPECT_EQ(viewer_->frameSettings().term_count, 0u);
  presentFrames(1);
  viewer_->onKey(GLFW_KEY_2);
  EXPECT_EQ(viewer_->frameSettings().term_count, 2u);
  // L: terms by need on and off again, shown in the overlay.
  EXPECT_FALSE(viewer_->frameSettings().term_lod);
  viewer_->onKey(GLFW_KEY_L);
  EXPECT_TRUE(viewer_->frameSettings().term_lod);
  presentFrames(1);
  const std::vector<std::string> lines = viewer_->overlayLines();
  EXPECT_TRUE(std::any_of(lines.begin(), lines.end(),
                          [](const std::string& l) { return l.rfind("term LOD on: ", 0) == 0; }));
  viewer_->onKey(GLFW_KEY_L);
  EXPECT_FALSE(viewer_->frameSettings().term_lod);
  const bool fused_available = viewer_->renderer().device().capabilities.fused_mode;
  viewer_->onKey(GLFW_KEY_M);
  EXPECT_EQ(viewer_->frameSettings().mode,
            fused_available ? renderer::RenderMode::Fused : renderer::RenderMode::MultiPass);
  presentFrames(1);
  const uint64_t texture_bytes = viewer_->renderer().sceneTextureBytes();
  viewer_->onKey(GLFW_KEY_T);  // BC1 native ↔ decoded: the bytes on the GPU change by 8×
  presentFrames(1);
  if (viewer_->renderer().device().capabilities.bc1_sampling) {
    EXPECT_NE(viewer_->renderer().sceneTextureBytes(), texture_bytes);
  }
  viewer_->onKey(GLFW_KEY_T);
  EXPECT_EQ(viewer_->renderer().sceneTextureBytes(), texture_bytes);
  const renderer::ViewCamera framed = viewer_->cameraFor(128, 96);
  viewer_->onKey(GLFW_KEY_R);
  EXPECT_EQ(viewer_->cameraFor(128, 96).position, framed.position);  // reset = the initial framing
  viewer_->onKey(GLFW_KEY_S);
  presentFrames(1);
  EXPECT_TRUE(std::filesystem::exists(dir / "lfmview-1.png"));
  auto saved = app::readImageRgba8((dir / "lfmview-1.png").string());
  ASSERT_TRUE(saved.isOk()) << saved.status().toString();
  EXPECT_EQ(saved.value().width, 128u);
  EXPECT_EQ(saved.value().height, 96u);
  viewer_->onKey(GLFW_KEY_ESCAPE);
  EXPECT_EQ(viewer_->frame(), app::FrameOutcome::Closed);
  EXPECT_EQ(viewer_->run(), 0);  // closing the window exits 0
}

// The viewer's orbit turns around --up: the axis appears upwards (camera −y leans towards it by
// the default pitch), +Z with auto on a file whose META records +z or nothing; a drag keeps it.
// One axis per test, so that each opens one viewer in its own process (and Xvfb) like every other
// window test: a process that opened and closed several had its display fail to open now and then.
class OrbitUpAxisTest : public WindowTest, public ::testing::WithParamInterface<std::string> {};

TEST_P(OrbitUpAxisTest, OrbitTurnsAroundTheUpAxis) {
  const std::string up = GetParam();
  app::ViewerOptions options;
  options.width = 128;
  options.height = 96;
  options.up = up;
  openViewer(options);
  if (HasFatalFailure()) return;
  const std::array<double, 3> axis = upVector(up == "auto" ? UpAxis{} : parseUpAxis(up).value());
  for (const int key : {GLFW_KEY_F, GLFW_KEY_R, 0}) {
    const renderer::ViewCamera camera = viewer_->cameraFor(128, 96);
    double right_up = 0, down_up = 0;
    for (size_t i = 0; i < 3; ++i) {
      right_up += camera.rotation[i * 3] * axis[i];
      down_up += camera.rotation[i * 3 + 1] * axis[i];
    }
    EXPECT_NEAR(right_up, 0, 1e-12) << "a level horizon";
    EXPECT_LT(down_up, -0.5) << "the axis is up in the image";
    if (key) viewer_->onKey(key);
    presentFrames(1);
  }
}

INSTANTIATE_TEST_SUITE_P(Axes, OrbitUpAxisTest, ::testing::Values("auto", "-x", "y"),
                         [](const ::testing::TestParamInfo<std::string>& axis) {
                           return axis.param[0] == '-' ? "minus_" + axis.param.substr(1) : axis.param;
                         });

TEST(ViewerProcess, RendersFramesWithValidationAndExitsZero) {
  const TestCapture& capture = smallTestCapture();
  ASSERT_FALSE(capture.lfm.empty());
  std::string output;
  const int code = runCommand(
      std::string(LFMVIEW_PATH) + " " + capture.lfm + " --frames 5 --validation --width 200 --height 150", &output);
  EXPECT_EQ(code, 0) << output;
}

TEST(ViewerProcess, WithoutADisplaySaysSoAndExitsWithItsCode) {
  const TestCapture& capture = smallTestCapture();
  ASSERT_FALSE(capture.lfm.empty());
  std::string output;
  const int code =
      runCommand("env -u DISPLAY " + std::string(LFMVIEW_PATH) + " " + capture.lfm + " --frames 1", &output);
  EXPECT_EQ(code, kExitNoDisplay) << output;
  EXPECT_NE(output.find("lfmview: no display (set DISPLAY, or use --benchmark / --screenshot"), std::string::npos)
      << output;
}

TEST(ViewerProcess, MissingSceneFileIsNamed) {
  std::string output;
  const int code = runCommand(std::string(LFMVIEW_PATH) + " /nonexistent/scene.lfm --frames 1", &output);
  EXPECT_EQ(code, 4) << output;  // lfmformat's kExitIoError
  EXPECT_NE(output.find("/nonexistent/scene.lfm"), std::string::npos) << output;
}

TEST(ViewerProcess, BadOptionIsAUsageError) {
  std::string output;
  EXPECT_EQ(runCommand(std::string(LFMVIEW_PATH) + " scene.lfm --mode sideways", &output), 2) << output;
  EXPECT_NE(output.find("--mode"), std::string::npos) << output;
}

}  // namespace
}  // namespace lfm::app_testing
