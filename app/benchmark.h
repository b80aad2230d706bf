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
#include "renderer/term_lod.h"
#include "renderer/view_camera.h"

namespace lfm::app {

struct BenchmarkOptions {
  std::string scene;                                        // the .lfm (positional)
  std::string reference;                                    // --reference transforms.json or COLMAP dir; empty: none
  std::string images;                                       // --images: a COLMAP reference's images; empty: found
  std::string masks;                                        // --masks: a COLMAP reference's masks (mask_folder.h); empty: none
  bool accept_distortion = false;                           // --accept-distortion (distorted refs drawn as pinhole)
  uint32_t width = 1024, height = 768;                      // --width, --height of the timed frames
  uint32_t frames = 24, warmup = 3;                         // --frames timed per row, --warmup discarded before them
  std::vector<std::string> modes = {"multipass", "fused"};  // --modes
  std::vector<std::string> formats = {"bc1", "rgba8"};      // --formats (BC1 files only)
  std::vector<std::string> culling = {"on"};                // --culling: on, off or both (rows for each)
  std::vector<std::string> backface = {"on"};               // --backface: on, off or both (rows for each)
  std::string orbit = "framed";                             // --orbit framed | half-out | far (bench_orbit.h)
  std::vector<std::string> term_lod = {"off"};              // --term-lod: off, on or both (rows for each)
  renderer::TermLodLimits term_lod_limits;                  // --term-lod-pixel-steps, --term-lod-max-steps
  bool formats_given = false;
  std::string json_path, csv_path, plot_path;  // --json, --csv, --plot; empty: not written
  uint32_t gpu_timeout_ms = 0;                 // --gpu-timeout-ms per submission; 0: gpuTimeoutMs's rule
  PoseKeys pose_keys = PoseKeys::Reject;       // --pose-keys, for a --reference transforms.json
  std::string up = "auto";                     // --up: the orbit's axis (app/orbit_axes.h)
  CommonOptions common;
};

// The fence timeout of one submission: `given` when not 0, else 20 s (what a 1024 × 768 frame of
// up to 3 terms gets) scaled up with the largest frame's pixels over 1024 × 768 and with
// (terms + 1) / 4, at most 1 hour. A timeout only catches a hung GPU, so it is generous: a
// loaded CPU device is slow, not stuck.
uint64_t gpuTimeoutMs(uint32_t given, uint64_t largest_frame_pixels, uint32_t term_count);

// The test hook for a failure after some rows: when the environment variable
// LFM_TEST_BENCHMARK_FAIL_AFTER_ROWS holds a number N, the run fails with a (simulated) GPU
// Timeout when it is about to measure row N + 1, as a real timeout would.
inline constexpr const char* kFailAfterRowsVariable = "LFM_TEST_BENCHMARK_FAIL_AFTER_ROWS";

// The arguments of `lfmview --benchmark ...` with "--benchmark" itself among them. Errors:
// InvalidArgument naming the option.
Result<BenchmarkOptions> parseBenchmarkArguments(const std::vector<std::string>& args);
std::string benchmarkUsage();

// Frames per row timed again with a timestamp after every pass (BenchmarkRow::gpu_ms_per_pass):
// apart from the timed frames, because those timestamps slow lavapipe down.
inline constexpr uint32_t kMaxPassTimingFrames = 8;

// Runs the benchmark and writes its outputs; returns the process exit code. A failure after the
// first row still writes the rows measured so far, marked incomplete (BenchmarkReport::complete),
// and returns the failure's exit code.
int runBenchmark(const BenchmarkOptions& options);

}  // namespace lfm::app
