// Over 500 lines: the window loop, its input and its overlay share one viewer state (the rest is in own files).
#include "app/viewer.h"

#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "app/capture_cameras.h"
#include "app/cli_args.h"
#include "app/overlay_text.h"
#include "lfmformat/cli/exit_codes.h"
#include "lfmformat/reader.h"

namespace lfm::app {

namespace {

constexpr uint64_t kAcquireTimeoutNs = 5'000'000'000ull;    // a window that shows nothing for 5 s is stuck
constexpr double kDefaultYaw = -1.1, kDefaultPitch = 0.35;  // a three-quarter view from above
constexpr int kMaxScreenshotTries = 8;                      // frames skipped while resizing, at most

double nowSeconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

ViewerFailure fromRender(const Status& status, const std::string& context) {
  return {exitCodeFor(status), "lfmview: " + context + status.toString()};
}

ViewerFailure fromStatus(const Status& status) { return {exitCodeFor(status), "lfmview: " + status.message()}; }

bool hasBc1Atlases(const LfmFile& file) {
  return std::any_of(file.atlases.begin(), file.atlases.end(),
                     [](const Atlas& a) { return a.format == TexelFormat::Bc1Rgb; });
}

std::string mib(uint64_t bytes) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.2f MiB", double(bytes) / (1024.0 * 1024.0));
  return text;
}

const char* uploadName(renderer::Bc1Upload upload) {
  switch (upload) {
    case renderer::Bc1Upload::Native: return "BC1 native";
    case renderer::Bc1Upload::DecodeToRgba8: return "BC1 decoded to RGBA8";
    case renderer::Bc1Upload::Auto: return "as stored";
  }
  return "?";
}

Viewer* viewerOf(GLFWwindow* window) { return static_cast<Viewer*>(glfwGetWindowUserPointer(window)); }

}  // namespace

std::unique_ptr<Viewer> Viewer::create(const ViewerOptions& options, ViewerFailure* failure) {
  std::unique_ptr<Viewer> viewer(new Viewer);
  *failure = viewer->initialise(options);
  if (failure->exit_code != 0) return nullptr;
  return viewer;
}

ViewerFailure Viewer::initialise(const ViewerOptions& options) {
  options_ = options;
  terms_ = options.terms;
  mode_ = options.mode;
  Result<LfmFile> file = readLfmFile(options.scene_path);
  if (!file.isOk()) return fromStatus(file.status());
  file_ = std::move(file).value();
  up_ = chooseUpAxis(options.up, file_).axis;
  if (!options.camera_path.empty()) {
    CaptureCameraOptions read;
    read.pose_keys = options.pose_keys;
    read.note = [](const std::string& note) { std::fprintf(stderr, "lfmview: note: %s\n", note.c_str()); };
    Result<std::vector<CaptureCamera>> views = loadCaptureCameras(options.camera_path, read);
    if (!views.isOk()) return fromStatus(views.status());
    if (options.camera_frame >= views.value().size())
      return {kExitUsage, "lfmview: " + options.camera_path + " has " + std::to_string(views.value().size()) +
                              " frames; --frame " + std::to_string(options.camera_frame) + " does not exist"};
    const CaptureCamera& view = views.value()[options.camera_frame];
    if (!view.distortion.empty()) std::fprintf(stderr, "lfmview: warning: %s\n", distortionWarning(view).c_str());
    start_view_ = view.camera;
  }

  const Status glfw = initGlfw();
  if (!glfw.isOk()) {
    if (glfwFailedForDisplay())
      return {kExitNoDisplay,
              "lfmview: no display (set DISPLAY, or use --benchmark / --screenshot for offscreen "
              "rendering): " +
                  glfw.message()};
    return fromStatus(glfw);
  }
  glfw_started_ = true;
  Result<GLFWwindow*> window = openWindow(options.width, options.height, "lfmview: " + options.scene_path);
  if (!window.isOk()) return fromStatus(window.status());
  window_ = window.value();

  renderer::RendererOptions render_options;
  render_options.instance.validation = options.validation;
  render_options.instance.synchronization_validation = options.synchronization_validation;
  render_options.instance.messages = options.messages;
  render_options.instance.extensions = requiredInstanceExtensions();
  render_options.device = options.device;
  render_options.device.extensions.push_back(VK_KHR_SWAPCHAIN_EXTENSION_NAME);
  GLFWwindow* surface_window = window_;
  render_options.create_surface = [surface_window](VkInstance instance) {
    return createWindowSurface(instance, surface_window);
  };
  auto created = renderer::Renderer::create(render_options);
  if (!created.isOk()) return fromRender(created.status(), "");
  renderer_ = std::move(created).value();

  // T switches between the uploads the device can sample; files without BC1 have one.
  // The device's faster upload first (renderer::preferredBc1Upload).
  if (hasBc1Atlases(file_) && renderer_->device().capabilities.bc1_sampling) {
    uploads_ = {renderer::Bc1Upload::Native, renderer::Bc1Upload::DecodeToRgba8};
    if (renderer::preferredBc1Upload(renderer_->device()) != uploads_[0]) std::swap(uploads_[0], uploads_[1]);
  } else
    uploads_ = {hasBc1Atlases(file_) ? renderer::Bc1Upload::DecodeToRgba8 : renderer::Bc1Upload::Auto};
  renderer_->setBc1Upload(uploads_[0]);
  const Status loaded = renderer_->loadScene(file_);
  if (!loaded.isOk()) return fromRender(loaded, options.scene_path + ": ");
  resetView();
  installCallbacks();
  return {0, {}};
}

Viewer::~Viewer() {
  if (renderer_) {
    vkDeviceWaitIdle(renderer_->device().device);  // presentation may still read the last image
    destroySwapchain(renderer_->device(), &swapchain_);
  }
  renderer_.reset();  // the surface goes with it, before the window
  if (window_) glfwDestroyWindow(window_);
  if (glfw_started_) terminateGlfw();
}

void Viewer::installCallbacks() {
  glfwSetWindowUserPointer(window_, this);
  glfwSetKeyCallback(window_, onKeyEvent);
  glfwSetMouseButtonCallback(window_, onMouseButton);
  glfwSetCursorPosCallback(window_, onCursor);
  glfwSetScrollCallback(window_, onScroll);
}

void Viewer::onKeyEvent(GLFWwindow* window, int key, int, int action, int) {
  if (action == GLFW_PRESS) viewerOf(window)->onKey(key);
}

void Viewer::onMouseButton(GLFWwindow* window, int button, int action, int) {
  Viewer* v = viewerOf(window);
  const bool down = action == GLFW_PRESS;
  if (button == GLFW_MOUSE_BUTTON_LEFT) v->rotating_ = down;
  if (button == GLFW_MOUSE_BUTTON_RIGHT || button == GLFW_MOUSE_BUTTON_MIDDLE) v->panning_ = down;
  glfwGetCursorPos(window, &v->cursor_x_, &v->cursor_y_);
}

void Viewer::onCursor(GLFWwindow* window, double x, double y) {
  Viewer* v = viewerOf(window);
  const double dx = x - v->cursor_x_, dy = y - v->cursor_y_;
  v->cursor_x_ = x;
  v->cursor_y_ = y;
  if (!v->rotating_ && !v->panning_) return;
  v->leaveCapturedView();
  if (v->rotating_) rotate(&v->orbit_, dx, dy);
  if (v->panning_) {
    int width = 0, height = 0;
    glfwGetWindowSize(window, &width, &height);  // cursor positions are in screen coordinates
    pan(&v->orbit_, dx, dy, uint32_t(std::max(height, 1)));
  }
}

void Viewer::onScroll(GLFWwindow* window, double, double dy) {
  Viewer* v = viewerOf(window);
  v->leaveCapturedView();
  zoom(&v->orbit_, dy);
}

void Viewer::onKey(int key) {
  if (key >= GLFW_KEY_0 && key <= GLFW_KEY_9) {
    terms_ = uint32_t(key - GLFW_KEY_0);
    note_.clear();
  } else if (key == GLFW_KEY_M) {
    const bool fused = mode_ == renderer::RenderMode::Fused;
    if (!fused && !renderer_->device().capabilities.fused_mode) {
      note_ = "fused mode: not available on this device";
    } else {
      mode_ = fused ? renderer::RenderMode::MultiPass : renderer::RenderMode::Fused;
      note_.clear();
    }
  } else if (key == GLFW_KEY_L) {
    term_lod_ = !term_lod_;
    note_.clear();
  } else if (key == GLFW_KEY_T) {
    cycleTextureUpload();
  } else if (key == GLFW_KEY_F) {
    frameObject();
  } else if (key == GLFW_KEY_R) {
    resetView();
  } else if (key == GLFW_KEY_S) {
    screenshot_pending_ = true;
  } else if (key == GLFW_KEY_ESCAPE) {
    glfwSetWindowShouldClose(window_, GLFW_TRUE);
  }
}

void Viewer::resetView() {
  captured_view_.reset();
  orbit_ = OrbitCamera{};
  orbit_.up = up_;
  orbit_.yaw = kDefaultYaw;
  orbit_.pitch = kDefaultPitch;
  frameObject();
  captured_view_ = start_view_;  // with --camera, a reset returns to the captured camera
}

void Viewer::frameObject() {
  leaveCapturedView();
  const renderer::SceneBounds bounds = renderer_->sceneBounds();
  int width = 0, height = 0;
  glfwGetFramebufferSize(window_, &width, &height);
  frameBounds(&orbit_, bounds.min, bounds.max, height > 0 ? double(width) / height : 1.0);
}

void Viewer::leaveCapturedView() {
  if (!captured_view_) return;
  const renderer::SceneBounds b = renderer_->sceneBounds();
  const std::array<double, 3> centre{0.5 * (double(b.min.x) + b.max.x), 0.5 * (double(b.min.y) + b.max.y),
                                     0.5 * (double(b.min.z) + b.max.z)};
  orbit_ = orbitFromView(*captured_view_, centre, up_);
  captured_view_.reset();
}

void Viewer::cycleTextureUpload() {
  if (uploads_.size() < 2) {
    note_ = std::string("textures: only ") + uploadName(uploads_[0]) + " is available";
    return;
  }
  upload_index_ = (upload_index_ + 1) % uploads_.size();
  renderer_->setBc1Upload(uploads_[upload_index_]);
  const Status loaded = renderer_->loadScene(file_);
  if (!loaded.isOk()) fail(loaded);
  note_.clear();
}

renderer::ViewCamera Viewer::cameraFor(uint32_t width, uint32_t height) const {
  if (captured_view_) return resizedView(*captured_view_, width, height);
  return viewCamera(orbit_, width, height);
}

renderer::FrameSettings Viewer::frameSettings() const {
  renderer::FrameSettings settings;
  settings.mode = mode_;
  settings.term_count = terms_;
  settings.term_lod = term_lod_;
  settings.readback = false;
  return settings;
}

std::vector<std::string> Viewer::overlayLines() const {
  double fps = 0, frame_ms = 0;
  if (frame_ends_.size() >= 2) {
    const double span = frame_ends_.back() - frame_ends_.front();
    fps = double(frame_ends_.size() - 1) / span;
    frame_ms = 1000.0 * span / double(frame_ends_.size() - 1);
  }
  const uint32_t k = renderer_->sceneTermCount();
  char line[160];
  std::vector<std::string> lines;
  std::snprintf(line, sizeof(line), "FPS %.1f   frame %.2f ms   render %.2f ms", fps, frame_ms,
                1000.0 * render_seconds_);
  lines.emplace_back(line);
  std::snprintf(line, sizeof(line), "terms %u of %u%s   %s", std::min(terms_, k), k,
                terms_ == 0 ? " (diffuse only)" : "", mode_ == renderer::RenderMode::Fused ? "fused" : "multipass");
  lines.emplace_back(line);
  std::snprintf(line, sizeof(line), "triangles %u   segments drawn %u of %u   draws %u%s",
                renderer_->sceneTriangleCount(), last_segments_drawn_, renderer_->sceneSegmentCount(), last_draws_,
                last_back_faces_culled_ ? "   back faces culled" : "");
  lines.emplace_back(line);
  lines.push_back("GPU textures " + mib(renderer_->sceneTextureBytes()) + " (" + uploadName(uploads_[upload_index_]) +
                  ")   buffers " + mib(renderer_->sceneBufferBytes()));
  // Terms by need: the last frame's mean terms per drawn segment (by triangles), which LOD lowers.
  if (term_lod_) {
    std::snprintf(line, sizeof(line), "term LOD on: %.2f terms per segment drawn, %u segments reduced",
                  last_mean_terms_, last_segments_reduced_);
  } else {
    std::snprintf(line, sizeof(line), "term LOD off: %.2f terms per segment drawn", last_mean_terms_);
  }
  lines.emplace_back(line);
  if (!note_.empty()) lines.push_back(note_);
  lines.emplace_back("drag: rotate   right/middle drag: pan   scroll: zoom   F frame   R reset");
  lines.emplace_back("0-9 terms   L term LOD   M mode   T textures   S screenshot   Esc quit");
  return lines;
}

void Viewer::fail(const Status& status) { failure_ = fromRender(status, ""); }

bool Viewer::ensureSwapchain() {
  int width = 0, height = 0;
  glfwGetFramebufferSize(window_, &width, &height);
  const bool resized = width != swapchain_.framebuffer_width || height != swapchain_.framebuffer_height;
  if (swapchain_.swapchain != VK_NULL_HANDLE && !resized && !swapchain_stale_) return true;
  if ((width == 0 || height == 0) && !resized && stats_.swapchains_created > 0) return true;  // still minimised
  const renderer::Device& device = renderer_->device();
  vkDeviceWaitIdle(device.device);  // the old images and semaphores may still be in use by presentation
  auto created = createSwapchain(device, renderer_->presentSurface(), window_, options_.vsync, &swapchain_);
  if (!created.isOk()) {
    fail(created.status());
    return false;
  }
  swapchain_ = std::move(created).value();
  swapchain_stale_ = false;
  ++stats_.swapchains_created;
  return true;
}

FrameOutcome Viewer::frame() {
  glfwPollEvents();
  if (glfwWindowShouldClose(window_)) return FrameOutcome::Closed;
  if (!failure_.message.empty()) return FrameOutcome::Failed;
  const bool screenshot = screenshot_pending_;
  std::vector<uint8_t> captured;
  const FrameOutcome outcome = drawFrame(screenshot, false, &captured);
  if (outcome == FrameOutcome::Presented && screenshot) {
    screenshot_pending_ = false;
    Rgba8Image image{swapchain_.extent.width, swapchain_.extent.height, std::move(captured)};
    std::string path;
    do {
      path = (std::filesystem::path(options_.screenshot_dir) /
              ("lfmview-" + std::to_string(++screenshot_counter_) + ".png"))
                 .string();
    } while (std::filesystem::exists(path));
    const Status written = writePng(path, image);
    note_ = written.isOk() ? "saved " + path : "screenshot failed: " + written.message();
    std::printf("lfmview: %s\n", note_.c_str());
  }
  return outcome;
}

FrameOutcome Viewer::drawFrame(bool capture, bool overlay, std::vector<uint8_t>* captured) {
  if (!ensureSwapchain()) return FrameOutcome::Failed;
  if (swapchain_.swapchain == VK_NULL_HANDLE) {  // minimised: nothing to draw into
    glfwWaitEventsTimeout(0.1);
    ++stats_.skipped;
    return FrameOutcome::Skipped;
  }
  const renderer::Device& device = renderer_->device();
  // Two frames in flight: the slot's acquire semaphore is free once its previous frame is done.
  auto slot = renderer_->waitForFrameSlot();
  if (!slot.isOk()) {
    fail(slot.status());
    return FrameOutcome::Failed;
  }
  uint32_t index = 0;
  auto acquired = acquireImage(device, swapchain_, slot.value(), kAcquireTimeoutNs, &index);
  if (!acquired.isOk()) {
    fail(acquired.status());
    return FrameOutcome::Failed;
  }
  if (acquired.value() == SwapchainState::OutOfDate) {
    swapchain_stale_ = true;
    ++stats_.skipped;
    return FrameOutcome::Skipped;
  }
  if (acquired.value() == SwapchainState::Suboptimal) swapchain_stale_ = true;  // draw this one, then recreate

  const VkExtent2D extent = swapchain_.extent;
  std::vector<renderer::OverlayRect> rects;
  if (options_.overlay && (overlay || !capture)) {
    OverlayStyle style;
    style.scale = extent.height >= 600 ? 2.0f : 1.0f;
    rects = layoutOverlayText(overlayLines(), style, extent.width, extent.height);
  }
  renderer::PresentImage image;
  image.image = swapchain_.images[index];
  image.format = swapchain_.format;
  image.extent = extent;
  image.wait = swapchain_.acquired[slot.value()];
  image.signal = swapchain_.render_done[index];
  image.overlay = rects;
  image.capture = capture && swapchain_.can_capture;
  auto rendered = renderer_->renderToSwapchainImage(cameraFor(extent.width, extent.height), frameSettings(), image);
  if (!rendered.isOk()) {
    fail(rendered.status());
    return FrameOutcome::Failed;
  }
  if (rendered.value().seconds > 0) render_seconds_ = rendered.value().seconds;  // an earlier frame's, two in flight
  last_draws_ = rendered.value().draws;
  last_segments_drawn_ = rendered.value().segments_drawn;
  last_back_faces_culled_ = rendered.value().back_faces_culled;
  last_mean_terms_ = rendered.value().mean_terms_drawn;
  last_segments_reduced_ = rendered.value().segments_reduced;
  if (capture) {
    if (image.capture) {
      *captured = std::move(rendered.value().output);
    } else {  // the swapchain cannot be read: the same frame offscreen
      renderer::FrameSettings settings = frameSettings();
      settings.readback = true;
      auto offscreen = renderer_->render(cameraFor(extent.width, extent.height), settings);
      if (!offscreen.isOk()) {
        fail(offscreen.status());
        return FrameOutcome::Failed;
      }
      *captured = std::move(offscreen.value().output);
    }
  }
  auto presented = presentImage(device, swapchain_, index);
  if (!presented.isOk()) {
    fail(presented.status());
    return FrameOutcome::Failed;
  }
  if (presented.value() != SwapchainState::Ok) swapchain_stale_ = true;

  const double now = nowSeconds();
  frame_ends_.push_back(now);
  while (frame_ends_.size() > 2 && now - frame_ends_.front() > 0.5) frame_ends_.erase(frame_ends_.begin());
  ++stats_.presented;
  return FrameOutcome::Presented;
}

Result<Rgba8Image> Viewer::screenshotFromWindow(bool with_overlay) {
  for (int attempt = 0; attempt < kMaxScreenshotTries; ++attempt) {
    glfwPollEvents();
    std::vector<uint8_t> pixels;
    const FrameOutcome outcome = drawFrame(true, with_overlay, &pixels);
    if (outcome == FrameOutcome::Failed) return Status(StatusCode::Internal, failure_.message);
    if (outcome == FrameOutcome::Presented)
      return Rgba8Image{swapchain_.extent.width, swapchain_.extent.height, std::move(pixels)};
  }
  return Status(StatusCode::Internal, "no frame could be presented for a screenshot (minimised window?)");
}

int Viewer::run() {
  while (true) {
    const FrameOutcome outcome = frame();
    if (outcome == FrameOutcome::Closed) return 0;
    if (outcome == FrameOutcome::Failed) {
      std::fprintf(stderr, "%s\n", failure_.message.c_str());
      return failure_.exit_code;
    }
    if (options_.frames > 0 && stats_.presented >= options_.frames) return 0;
  }
}

}  // namespace lfm::app

namespace lfm::app {

namespace {

void addViewerOptions(CLI::App& app, ViewerOptions* o) {
  app.add_option("--camera", o->camera_path,
                 "start from a captured camera (NeRF transforms.json, or a COLMAP\nmodel folder, text or binary) ...")
      ->option_text("PATH");
  app.add_option("--frame", o->camera_frame, "... its frames[I] (COLMAP: images sorted by NAME) [0]")
      ->option_text("I")
      ->check(cli::wholeNumber(0, UINT32_MAX));
  addPoseKeysOption(app, &o->pose_keys);
  app.add_option("--up", o->up, kUpOptionHelp)->option_text("AXIS")->check(cli::oneOf(upOptionNames()));
  app.add_option("--width", o->width, "window width, 1-16384 [1024]")
      ->option_text("W")
      ->check(cli::wholeNumber(1, 16384));
  app.add_option("--height", o->height, "window height, 1-16384 [768]")
      ->option_text("H")
      ->check(cli::wholeNumber(1, 16384));
  app.add_option("--terms", o->terms, "initial term count [all; 0 = diffuse only]")
      ->option_text("N")
      ->check(cli::wholeNumber(0, UINT32_MAX));
  app.add_option_function<std::string>(
         "--mode",
         [o](const std::string& v) {
           o->mode = v == "fused" ? renderer::RenderMode::Fused : renderer::RenderMode::MultiPass;
         },
         "initial render mode [multipass]")
      ->option_text("multipass|fused")
      ->check(cli::oneOf({"multipass", "fused"}));
  app.add_option("--frames", o->frames, "exit 0 after N presented frames (scripts, tests)")
      ->option_text("N")
      ->check(cli::wholeNumber(1, UINT32_MAX));
  app.add_option("--screenshot-dir", o->screenshot_dir, "where S writes lfmview-<n>.png [current folder]")
      ->option_text("DIR");
  app.add_flag_callback(
      "--no-vsync", [o] { o->vsync = false; }, "MAILBOX or IMMEDIATE presentation instead of FIFO");
  app.add_flag_callback(
      "--no-overlay", [o] { o->overlay = false; }, "hide the text overlay");
}

// Fills *options from the command line (program name excluded); --help or --version go to
// *request. Errors: InvalidArgument naming the option.
Status parseViewerArguments(const std::vector<std::string>& args, ViewerOptions* options, cli::Request* request) {
  CommonOptions common;
  std::vector<std::string> scenes;
  CLI::App app("", "lfmview");
  configureCommand(&app);
  addViewerOptions(app, options);
  addCommonOptions(app, &common);
  app.add_option("scene", scenes, "the .lfm");
  LFM_RETURN_IF_ERROR(parseCommand(app, args, &common));
  *request = common.request;
  if (common.request != cli::Request::Run) return Status::ok();
  LFM_RETURN_IF_ERROR(takeScene(scenes, "no scene file given", &options->scene_path));
  options->device = common.device;
  options->validation = common.validation;
  return Status::ok();
}

}  // namespace

int runViewerCommand(const std::vector<std::string>& args) {
  ViewerOptions options;
  cli::Request request = cli::Request::Run;
  const Status parsed = parseViewerArguments(args, &options, &request);
  if (!parsed.isOk()) return cli::usageError("lfmview", parsed);
  if (request != cli::Request::Run) return answerRequest(request, viewerUsage() + commonOptionsUsage());
  renderer::DebugMessages messages;  // outlives the viewer: messages at device destruction count too
  if (options.validation) options.messages = &messages;
  ViewerFailure failure;
  std::unique_ptr<Viewer> viewer = Viewer::create(options, &failure);
  int code = failure.exit_code;
  if (viewer) {
    code = viewer->run();
    viewer.reset();
  } else {
    std::fprintf(stderr, "%s\n", failure.message.c_str());
  }
  // As the other lfmview commands do: with --validation, any message fails the run.
  const std::vector<std::string> reported = messages.take();
  for (const std::string& m : reported) std::fprintf(stderr, "lfmview: validation %s\n", m.c_str());
  if (code == 0 && !reported.empty()) {
    std::fprintf(stderr, "lfmview: the validation layer reported %zu message(s)\n", reported.size());
    return kExitInternal;
  }
  return code;
}

std::string viewerUsage() {
  ViewerOptions unused;
  return "Viewer: lfmview SCENE.lfm [options]\n"
         "  Mouse: left drag rotate, right/middle drag pan, scroll zoom.\n"
         "  Keys: 0-9 term count, L term LOD on/off (terms by need; off at start),\n"
         "        M multi-pass/fused, T texture upload (BC1 native / decoded),\n"
         "        F frame the object, R reset the view, S screenshot, Esc quit.\n"
         "  (and the common options). Exit code 0 when the window is closed or --frames are reached;\n"
         "  20: no display (set DISPLAY, or use --benchmark / --screenshot offscreen).\n" +
         commandOptionsHelp("Viewer options", [&](CLI::App& app) { addViewerOptions(app, &unused); });
}

}  // namespace lfm::app
