#pragma once
// `lfmview --benchmark scene.lfm`: offscreen frame timing per term count, render mode and
// texture format on a fixed orbit around the object, optionally with the error against a
// capture's reference views (architecture.md, "Benchmark protocol").

#include <string>
#include <vector>

#include "app/bench_orbit.h"
#include "app/bench_output.h"
#include "app/cli_args.h"
#include "lfmformat/model.h"
#include "renderer/view_camera.h"

namespace lfm::app {

struct BenchmarkOptions {
  std::string scene;                                        // the .lfm (positional)
  std::string reference;                                    // --reference transforms.json or COLMAP dir; empty: none
  std::string images;                                       // --images: a COLMAP reference's images; empty: found
  bool accept_distortion = false;                           // --accept-distortion (distorted refs drawn as pinhole)
  uint32_t width = 1024, height = 768;                      // --width, --height of the timed frames
  uint32_t frames = 24, warmup = 3;                         // --frames timed per row, --warmup discarded before them
  std::vector<std::string> modes = {"multipass", "fused"};  // --modes
  std::vector<std::string> formats = {"bc1", "rgba8"};      // --formats (BC1 files only)
  bool formats_given = false;
  std::string json_path, csv_path, plot_path;  // --json, --csv, --plot; empty: not written
  CommonOptions common;
};

// The arguments of `lfmview --benchmark ...` with "--benchmark" itself among them. Errors:
// InvalidArgument naming the option.
Result<BenchmarkOptions> parseBenchmarkArguments(const std::vector<std::string>& args);
std::string benchmarkUsage();

// Runs the benchmark and writes its outputs; returns the process exit code.
int runBenchmark(const BenchmarkOptions& options);

}  // namespace lfm::app
