#include "app/screenshot.h"

#include <cmath>
#include <cstdio>

#include "app/benchmark.h"
#include "app/capture_cameras.h"
#include "app/png_io.h"
#include "lfmformat/cli/exit_codes.h"
#include "lfmformat/reader.h"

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
    return orbitCamera(frameOrbit(file, w, std::max(1u, h)), w, std::max(1u, h), options.frame);
  }
  LFM_ASSIGN_OR_RETURN(std::vector<CaptureCamera> views, loadCaptureCameras(options.camera));
  if (options.frame >= views.size()) {
    return invalidArgument("--frame " + std::to_string(options.frame) + ": " + options.camera + " has " +
                           std::to_string(views.size()) + " frames (0 ... " + std::to_string(views.size() - 1) + ")");
  }
  return resizedCamera(views[options.frame].camera, options.width, options.height);
}

}  // namespace

std::string screenshotUsage() {
  return "lfmview --screenshot out.png scene.lfm [--camera transforms.json] [--frame i] [--terms k]\n"
         "        [--mode multipass|fused] [--width W --height H] [common options]\n"
         "  Writes one offscreen frame as an sRGB PNG, background black, alpha = coverage.\n"
         "  --camera PATH      NeRF transforms.json: frame i's camera at its own size; without it,\n"
         "                     stop i (0-23) of the benchmark orbit at 1024 x 768\n"
         "  --frame i          which frame (or orbit stop)                                        [0]\n"
         "  --terms k          terms drawn, 0 ... K                                          [all, K]\n"
         "  --mode M           multipass or fused                                        [multipass]\n"
         "  --format F         BC1 files: bc1 (sampled natively) or rgba8 (decoded at upload)\n"
         "                     [the device's faster one: rgba8 on CPU devices, else bc1]\n"
         "  --width, --height  output size; the intrinsics are scaled to it (one side given: the\n"
         "                     other keeps the aspect ratio)\n";
}

Result<ScreenshotOptions> parseScreenshotArguments(ArgCursor args) {
  ScreenshotOptions o;
  while (!args.done()) {
    const std::string arg = args.next();
    LFM_ASSIGN_OR_RETURN(bool common, parseCommonOption(arg, &args, &o.common));
    if (common) continue;
    if (!arg.starts_with("--")) {
      if (!o.scene.empty())
        return invalidArgument("more than one scene file given: '" + o.scene + "' and '" + arg + "'");
      o.scene = arg;
      continue;
    }
    LFM_ASSIGN_OR_RETURN(std::string value, args.value(arg));
    if (arg == "--screenshot") {
      o.out = value;
    } else if (arg == "--camera") {
      o.camera = value;
    } else if (arg == "--frame") {
      LFM_ASSIGN_OR_RETURN(o.frame, parseUnsignedOption(arg, value, 0, 1u << 20));
    } else if (arg == "--terms") {
      LFM_ASSIGN_OR_RETURN(o.terms, parseUnsignedOption(arg, value, 0, 1024));
    } else if (arg == "--mode") {
      LFM_ASSIGN_OR_RETURN(std::string mode, parseChoice(arg, value, {"multipass", "fused"}));
      o.fused = mode == "fused";
    } else if (arg == "--format") {
      LFM_ASSIGN_OR_RETURN(o.format, parseChoice(arg, value, {"bc1", "rgba8"}));
    } else if (arg == "--width") {
      LFM_ASSIGN_OR_RETURN(o.width, parseUnsignedOption(arg, value, 1, kMaxSide));
    } else if (arg == "--height") {
      LFM_ASSIGN_OR_RETURN(o.height, parseUnsignedOption(arg, value, 1, kMaxSide));
    } else {
      return invalidArgument("unknown option '" + arg + "' for --screenshot (see lfmview --help)");
    }
  }
  if (o.out.empty() || o.out.starts_with("--")) return invalidArgument("--screenshot needs an output PNG path");
  if (o.scene.empty())
    return invalidArgument("--screenshot needs a scene file (lfmview --screenshot out.png scene.lfm)");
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
  Result<LfmFile> file = readLfmFile(options.scene);
  if (!file.isOk()) return reportFailure(file.status());
  Result<renderer::ViewCamera> camera = chooseCamera(options, file.value());
  if (!camera.isOk()) return reportFailure(camera.status());
  Result<RenderSession> session = createRenderSession(options.common);
  if (!session.isOk()) return reportFailure(session.status());
  renderer::Renderer& renderer = *session.value().renderer;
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
  const Status written = writePng(options.out, image);
  if (!written.isOk()) return finishRenderSession(&session.value(), reportFailure(written));
  if (!options.common.quiet) {
    std::fprintf(stderr, "lfmview: wrote %s (%ux%u, %u of %u terms)\n", options.out.c_str(), image.width, image.height,
                 std::min(options.terms, renderer.sceneTermCount()), renderer.sceneTermCount());
  }
  return finishRenderSession(&session.value(), kExitOk);
}

}  // namespace lfm::app
