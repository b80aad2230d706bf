#pragma once
// The desktop viewer: `lfmview scene.lfm [options]` opens a GLFW window with an orbit camera and
// draws the scene with the renderer into the window's swapchain, with a text overlay.

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/orbit_camera.h"
#include "app/png_io.h"
#include "app/window_surface.h"
#include "offline/capture/cameras_nerf.h"
#include "renderer/renderer.h"

namespace lfm::app {

struct ViewerOptions {
  std::string scene_path;
  std::string camera_path;  // transforms.json or COLMAP folder: start from frame camera_frame; empty: framed orbit
  uint32_t camera_frame = 0;
  PoseKeys pose_keys = PoseKeys::Reject;  // --pose-keys, for a --camera transforms.json
  std::string up = "auto";                // --up: the orbit's axis (app/orbit_axes.h)
  uint32_t width = 1024, height = 768;    // window size, screen coordinates
  uint32_t terms = UINT32_MAX;            // initial term count (clamped to the file's K)
  renderer::RenderMode mode = renderer::RenderMode::MultiPass;
  renderer::DeviceOptions device;
  bool validation = false;                      // Khronos validation layer
  bool synchronization_validation = false;      // also its synchronisation checks (tests)
  renderer::DebugMessages* messages = nullptr;  // where its messages go (caller-owned, outlives the
                                                // Viewer); null: printed to stderr
  uint32_t frames = 0;                          // run(): exit after this many presented frames; 0: until closed
  std::string screenshot_dir = ".";             // the S key writes lfmview-<n>.png here
  bool vsync = true;                            // FIFO; false: MAILBOX or IMMEDIATE when offered
  bool overlay = true;
};

// An error with the process exit code it maps to.
struct ViewerFailure {
  int exit_code = 1;
  std::string message;
};

enum class FrameOutcome {
  Presented,  // a frame reached the window
  Skipped,    // the swapchain was out of date or the window minimised: nothing drawn this time
  Closed,     // the user closed the window
  Failed,     // see Viewer::failure()
};

// Counters tests look at.
struct ViewerStats {
  uint64_t presented = 0;
  uint64_t skipped = 0;
  uint64_t swapchains_created = 0;
};

class Viewer {
 public:
  // Opens the window, creates the renderer on it, loads the scene and, with camera_path, the
  // starting camera. Errors: no display (kExitNoDisplay), unreadable or invalid scene or camera
  // file (named in the message; lfmformat's exit codes), renderer errors (exitCodeFor).
  static std::unique_ptr<Viewer> create(const ViewerOptions& options, ViewerFailure* failure);
  ~Viewer();  // destroys the swapchain, the renderer (surface, device) and the window, in that order
  Viewer(const Viewer&) = delete;
  Viewer& operator=(const Viewer&) = delete;

  // Frames until the window closes (returns 0) or options.frames have been presented (0), or
  // an error (its exit code, message on stderr).
  int run();
  // One iteration: events, input, and one frame drawn and presented when the window has an
  // area; a minimised window waits for events (at most 0.1 s).
  FrameOutcome frame();
  const ViewerFailure& failure() const { return failure_; }

  // The key bindings, as when pressed (GLFW_KEY_*): digits set the term count, M mode, T texture
  // upload, L term LOD on / off, F frame, R reset, S screenshot (written with the next frame),
  // Escape close.
  void onKey(int key);
  // The image of the next presented frame as the window received it (read back from the
  // swapchain image; where the swapchain cannot be read, the renderer's output without overlay).
  // Presents frames until one succeeds (at most a few). Errors: Internal with the reason.
  Result<Rgba8Image> screenshotFromWindow(bool with_overlay = false);

  GLFWwindow* window() const { return window_; }
  renderer::Renderer& renderer() { return *renderer_; }
  const Swapchain& swapchain() const { return swapchain_; }
  const ViewerStats& stats() const { return stats_; }
  // The camera the next frame uses, for a width × height image.
  renderer::ViewCamera cameraFor(uint32_t width, uint32_t height) const;
  renderer::FrameSettings frameSettings() const;
  std::vector<std::string> overlayLines() const;

 private:
  Viewer() = default;
  ViewerFailure initialise(const ViewerOptions& options);
  void installCallbacks();
  bool ensureSwapchain();  // false on failure (failure_ set); a minimised window has no handle
  FrameOutcome drawFrame(bool capture, bool overlay, std::vector<uint8_t>* captured);
  void resetView();
  void frameObject();
  void leaveCapturedView();  // the first interaction turns the captured camera into an orbit
  void cycleTextureUpload();
  void saveScreenshot();
  void fail(const Status& status);

  static void onKeyEvent(GLFWwindow* window, int key, int scancode, int action, int mods);
  static void onMouseButton(GLFWwindow* window, int button, int action, int mods);
  static void onCursor(GLFWwindow* window, double x, double y);
  static void onScroll(GLFWwindow* window, double dx, double dy);

  ViewerOptions options_;
  bool glfw_started_ = false;
  GLFWwindow* window_ = nullptr;
  std::unique_ptr<renderer::Renderer> renderer_;
  Swapchain swapchain_;
  bool swapchain_stale_ = false;              // suboptimal / out of date: recreate before the next frame
  LfmFile file_;                              // kept for reloading with another texture upload
  std::vector<renderer::Bc1Upload> uploads_;  // what T cycles through
  size_t upload_index_ = 0;
  OrbitCamera orbit_;
  UpAxis up_;                                          // the orbit's axis, from options.up and the file
  std::optional<renderer::ViewCamera> start_view_;     // --camera, at its capture size
  std::optional<renderer::ViewCamera> captured_view_;  // shown until the first interaction
  uint32_t terms_ = UINT32_MAX;
  renderer::RenderMode mode_ = renderer::RenderMode::MultiPass;
  // Off at start: the viewer shows the full render (what the file holds) unless asked; L turns
  // terms by need on, which matters for distant objects (renderer/term_lod.h).
  bool term_lod_ = false;
  bool screenshot_pending_ = false;
  uint32_t screenshot_counter_ = 0;
  std::string note_;  // a line for the overlay: the last action's result
  // Input state.
  bool rotating_ = false, panning_ = false;
  double cursor_x_ = 0, cursor_y_ = 0;
  // Timing: frame ends of the last half second, and the last frame's render time.
  std::vector<double> frame_ends_;
  double render_seconds_ = 0;
  uint32_t last_draws_ = 0;
  uint32_t last_segments_drawn_ = 0;  // FrameImages::segments_drawn: left after frustum culling
  bool last_back_faces_culled_ = false;  // the overlay says so (closed mesh, eye outside its box)
  double last_mean_terms_ = 0;          // FrameImages::mean_terms_drawn of the last frame
  uint32_t last_segments_reduced_ = 0;  // FrameImages::segments_reduced likewise
  ViewerStats stats_;
  ViewerFailure failure_;
};

// Runs the viewer with lfmview's arguments (program name excluded; the first is not a command
// such as --benchmark). Returns the process exit code (0 when the window was closed).
int runViewerCommand(const std::vector<std::string>& args);

// The viewer's part of `lfmview --help`.
std::string viewerUsage();

}  // namespace lfm::app
