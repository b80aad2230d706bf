#pragma once
// `lfmview --screenshot out.png scene.lfm`: one offscreen frame written as an sRGB PNG with black
// background and alpha = coverage, so it compares pixel for pixel with a capture's photograph.

#include <cstdint>
#include <string>

#include "app/cli_args.h"
#include "renderer/view_camera.h"

namespace lfm::app {

struct ScreenshotOptions {
  std::string out;                 // --screenshot PATH
  std::string scene;               // the .lfm (positional)
  std::string camera;              // --camera transforms.json; empty: the benchmark's orbit
  uint32_t frame = 0;              // --frame: index into the camera file's frames (or orbit stop)
  uint32_t terms = UINT32_MAX;     // --terms: min(this, K) terms
  bool fused = false;              // --mode fused
  std::string format;              // --format bc1|rgba8 (BC1 sampled natively or decoded); empty: the device's default
  uint32_t width = 0, height = 0;  // --width/--height; 0: the camera's own (orbit: 1024 × 768)
  std::string up = "auto";         // --up: the orbit's axis (app/orbit_axes.h); unused with --camera
  CommonOptions common;
};

// The arguments of `lfmview --screenshot ...` (with "--screenshot PATH" among them). Errors:
// InvalidArgument naming the option.
Result<ScreenshotOptions> parseScreenshotArguments(const std::vector<std::string>& args);
std::string screenshotUsage();

// `camera` resized to width × height (0: keep that side, or follow the other side's scale so
// the aspect ratio stays), focal lengths and principal point scaled with it per axis.
renderer::ViewCamera resizedCamera(const renderer::ViewCamera& camera, uint32_t width, uint32_t height);

// Renders and writes the screenshot; returns the process exit code.
int runScreenshot(const ScreenshotOptions& options);

}  // namespace lfm::app
