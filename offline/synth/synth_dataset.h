#pragma once
// Writes a synthetic ground-truth capture in the NeRF-synthetic layout:
//   DIR/mesh.glb               the scene's mesh and metallic-roughness materials (writeGlb)
//   DIR/train/r_<i>.png        RGBA 8-bit sRGB, alpha = pixel coverage, i = 0 … train_views − 1
//   DIR/transforms_train.json  writeNerfTransforms (file_path "train/r_<i>.png")
//   DIR/test/r_<i>.png         novel views, none coinciding with a training view
//   DIR/transforms_test.json
// DIR and its subfolders are created when missing; existing files of the same names are
// replaced (each atomically).

#include <cstdint>
#include <ostream>
#include <string>

#include "lfmformat/status.h"
#include "offline/synth/camera_layouts.h"
#include "offline/synth/synth_raytracer.h"
#include "offline/synth/synth_scenes.h"

namespace lfm {

struct SynthDatasetOptions {
  std::string scene = "chess";  // "chess", "sphere", "torus" or a mesh path (makeNamedScene)
  uint32_t train_views = 64;
  uint32_t test_views = 8;
  uint32_t width = 128, height = 128;
  uint32_t samples_per_pixel = 16;  // 4 × 4 jittered
  uint64_t seed = 1;
  SceneDetail detail;                              // tessellation of the built-in scenes (ignored for mesh files)
  CameraLayout layout = CameraLayout::Hemisphere;  // test views are drawn from the same region
  double fov_y_degrees = 40.0;
  uint32_t threads = 0;         // 0 = all cores
  uint32_t progress_every = 8;  // one stderr line per this many views
  bool quiet = false;           // no progress lines
};

struct SynthDatasetReport {
  uint32_t views = 0;  // train + test
  double seconds = 0;  // rendering and writing, wall clock
  RenderStats rays;
  double megaRaysPerSecond() const { return seconds > 0 ? double(rays.totalRays()) / seconds * 1e-6 : 0.0; }
};

// Builds options.scene and writes the dataset into out_dir. progress gets lines like
// "lfmsynth: train 8/64 (1.2 s)" unless options.quiet (null: none).
Result<SynthDatasetReport> writeSynthDataset(const std::string& out_dir, const SynthDatasetOptions& options,
                                             std::ostream* progress = nullptr);
// The same with a scene already built (tests use small custom scenes).
Result<SynthDatasetReport> writeSynthDatasetForScene(const std::string& out_dir, const SynthScene& scene,
                                                     const SynthDatasetOptions& options,
                                                     std::ostream* progress = nullptr);

// The rig every synthetic capture of scene uses (target = bounding-sphere centre).
CameraRig synthCameraRig(const SynthScene& scene, const SynthDatasetOptions& options);

}  // namespace lfm
