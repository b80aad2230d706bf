#include "app/screenshot.h"

#include <cmath>
#include <cstdio>

#include "app/benchmark.h"
#include "app/capture_cameras.h"
#include "app/png_io.h"
#include "lfmformat/atomic_file.h"
#include "lfmformat/cli/exit_codes.h"
#include "lfmformat/reader.h"
#include "renderer/frame_targets.h"

namespace lfm::app {
namespace {

constexpr uint32_t kMaxSide = 16384;
constexpr uint32_t kOrbitWidth = 1024, kOrbitHeight = 768;  // the benchmark's default size

// The camera the options name: a capture frame, or a stop of the benchmark's orbit.
Result<renderer::ViewCamera> chooseCamera(const ScreenshotOptions& options, const LfmFile& file) {
  if (options.camera.empty()) {
    if (options.frame >= kOrbitStops) {
      return invalidArgument("--frame " + std::to_string(options.frame) + ": without --camera it is a stop of the " +
                             "benchmark orbit, 0 ... " + std::to_string(kOrbitStops - 1));
    }
    const uint32_t width = options.width ? options.width : options.height ? 0 : kOrbitWidth;
    const uint32_t height = options.height ? options.height : options.width ? 0 : kOrbitHeight;
    // One side given: the other follows the orbit's 4:3.
    const uint32_t w = width ? width : uint32_t(std::lround(height * 4.0 / 3.0));
    const uint32_t h = height ? height : uint32_t(std::lround(width * 3.0 / 4.0));
    const UpAxis up = chooseUpAxis(options.up, file).axis;
    return orbitCamera(frameOrbit(file, w, std::max(1u, h), up), w, std::max(1u, h), options.frame);
  }
  CaptureCameraOptions read;
  read.note = [](const std::string& note) { std::fprintf(stderr, "lfmview: note: %s\n", note.c_str()); };
  LFM_ASSIGN_OR_RETURN(std::vector<CaptureCamera> views, loadCaptureCameras(options.camera, read));
  if (options.frame >= views.size()) {
    return invalidArgument("--frame " + std::to_string(options.frame) + ": " + options.camera + " has " +
                           std::to_string(views.size()) + " frames (0 ... " + std::to_string(views.size() - 1) + ")");
  }
  const CaptureCamera& view = views[options.frame];
  if (!view.distortion.empty()) std::fprintf(stderr, "lfmview: warning: %s\n", distortionWarning(view).c_str());
  return resizedCamera(view.camera, options.width, options.height);
}

// The files the screenshot reads, which its output must not replace.
std::vector<cli::NamedPath> inputsOf(const ScreenshotOptions& options) {
  std::vector<cli::NamedPath> inputs{{"the scene", options.scene}};
  for (const cli::NamedPath& file : captureCameraFiles("--camera", options.camera)) inputs.push_back(file);
  return inputs;
}

Status writeScreenshot(const std::string& path, const Rgba8Image& image) {
  Result<std::vector<uint8_t>> png = encodePng(image);
  if (!png.isOk()) return Status(png.status().code(), path + ": " + png.status().message());
  return writeFileAtomically(path, png.value(), cli::writeFaultFromEnvironment());
}

void addScreenshotOptions(CLI::App& app, ScreenshotOptions* o) {
  app.add_option("--screenshot", o->out, "the PNG to write (required)")->option_text("OUT.png")->required();
  app.add_option("--camera", o->camera,
                 "NeRF transforms.json or COLMAP model folder (text or binary):\n"
                 "frame i's camera at its own size (COLMAP: images sorted by NAME);\n"
                 "without it, stop i (0-23) of the benchmark orbit at 1024 x 768")
      ->option_text("PATH");
  app.add_option("--frame", o->frame, "which frame (or orbit stop), 0-1048576 [0]")
      ->option_text("i")
      ->check(cli::wholeNumber(0, 1u << 20));
  app.add_option("--up", o->up, std::string(kUpOptionHelp) + "; without --camera only")
      ->option_text("AXIS")
      ->check(cli::oneOf(upOptionNames()));
  app.add_option("--terms", o->terms, "terms drawn, 0-1024 (more than K: K) [all, K]")
      ->option_text("k")
      ->check(cli::wholeNumber(0, 1024));
  app.add_option_function<std::string>(
         "--mode", [o](const std::string& v) { o->fused = v == "fused"; }, "multipass or fused [multipass]")
      ->option_text("M")
      ->check(cli::oneOf({"multipass", "fused"}));
  app.add_option("--format", o->format,
                 "BC1 files: bc1 (sampled natively) or rgba8 (decoded at upload)\n"
                 "[the device's faster one: rgba8 on CPU devices, else bc1]")
      ->option_text("F")
      ->check(cli::oneOf({"bc1", "rgba8"}));
  app.add_option("--width", o->width, "output width, 1-16384; the intrinsics are scaled to it")
      ->option_text("W")
      ->check(cli::wholeNumber(1, kMaxSide));
  app.add_option("--height", o->height, "output height, 1-16384 (one side given: the other\nkeeps the aspect ratio)")
      ->option_text("H")
      ->check(cli::wholeNumber(1, kMaxSide));
}

}  // namespace

std::string screenshotUsage() {
  ScreenshotOptions unused;
  return "lfmview --screenshot out.png scene.lfm [--camera transforms.json|COLMAP_DIR] [--frame i] [--up AXIS] [--terms k]\n"
         "        [--mode multipass|fused] [--width W --height H] [common options]\n"
         "  Writes one offscreen frame as an sRGB PNG, background black, alpha = coverage.\n" +
         commandOptionsHelp("Screenshot options", [&](CLI::App& app) { addScreenshotOptions(app, &unused); });
}

Result<ScreenshotOptions> parseScreenshotArguments(const std::vector<std::string>& args) {
  ScreenshotOptions o;
  std::vector<std::string> scenes;
  CLI::App app("", "lfmview");
  configureCommand(&app);
  addScreenshotOptions(app, &o);
  addCommonOptions(app, &o.common);
  app.add_option("scene", scenes, "the .lfm");
  LFM_RETURN_IF_ERROR(parseCommand(app, args, &o.common));
  if (o.common.request != cli::Request::Run) return o;
  LFM_RETURN_IF_ERROR(
      takeScene(scenes, "--screenshot needs a scene file (lfmview --screenshot out.png scene.lfm)", &o.scene));
  return o;
}

renderer::ViewCamera resizedCamera(const renderer::ViewCamera& camera, uint32_t width, uint32_t height) {
  if (width == 0 && height == 0) return camera;
  double sx = width ? double(width) / camera.width : double(height) / camera.height;
  double sy = height ? double(height) / camera.height : sx;
  if (!width) width = std::max(1u, uint32_t(std::lround(camera.width * sx)));
  if (!height) height = std::max(1u, uint32_t(std::lround(camera.height * sy)));
  sx = double(width) / camera.width;  // exact per-axis scale after rounding
  sy = double(height) / camera.height;
  renderer::ViewCamera out = camera;
  out.width = width;
  out.height = height;
  out.fx *= sx;
  out.cx *= sx;  // corner convention: scaling pixel coordinates scales the principal point too
  out.fy *= sy;
  out.cy *= sy;
  return out;
}

int runScreenshot(const ScreenshotOptions& options) {
  const Status outputs = prepareOutputs({{"--screenshot", options.out}}, inputsOf(options));
  if (!outputs.isOk()) return reportFailure(outputs);
  Result<LfmFile> file = readLfmFile(options.scene);
  if (!file.isOk()) return reportFailure(file.status());
  Result<renderer::ViewCamera> camera = chooseCamera(options, file.value());
  if (!camera.isOk()) return reportFailure(camera.status());
  Result<RenderSession> session = createRenderSession(options.common);
  if (!session.isOk()) return reportFailure(session.status());
  renderer::Renderer& renderer = *session.value().renderer;
  const Status fits = renderer::checkFrameSize(renderer.device(), camera.value().width, camera.value().height);
  if (!fits.isOk()) return finishRenderSession(&session.value(), reportFailure(fits));
  if (!options.format.empty())
    renderer.setBc1Upload(options.format == "bc1" ? renderer::Bc1Upload::Native : renderer::Bc1Upload::DecodeToRgba8);
  const Status loaded = renderer.loadScene(file.value());
  if (!loaded.isOk()) return finishRenderSession(&session.value(), reportFailure(loaded));
  renderer::FrameSettings settings;
  settings.mode = options.fused ? renderer::RenderMode::Fused : renderer::RenderMode::MultiPass;
  settings.term_count = options.terms;
  Result<renderer::FrameImages> frame = renderer.render(camera.value(), settings);
  if (!frame.isOk()) return finishRenderSession(&session.value(), reportFailure(frame.status()));
  const Rgba8Image image{frame.value().width, frame.value().height, std::move(frame.value().output)};
  const Status written = writeScreenshot(options.out, image);
  if (!written.isOk()) return finishRenderSession(&session.value(), reportFailure(written));
  if (!options.common.quiet) {
    std::fprintf(stderr, "lfmview: wrote %s (%ux%u, %u of %u terms)\n", options.out.c_str(), image.width, image.height,
                 std::min(options.terms, renderer.sceneTermCount()), renderer.sceneTermCount());
  }
  return finishRenderSession(&session.value(), kExitOk);
}

}  // namespace lfm::app
