#pragma once
// Writes a synthetic ground-truth capture in the NeRF-synthetic layout:
//   DIR/mesh.glb               the scene's mesh and metallic-roughness materials (writeGlb)
//   DIR/train/r_<i>.png        RGBA 8-bit sRGB, alpha = pixel coverage, i = 0 … train_views − 1
//                              (r_<i>.jpg with ImageFormat::Jpeg; alpha 1 with background)
//   DIR/transforms_train.json  writeNerfTransforms (file_path "train/r_<i>.png")
//   DIR/test/r_<i>.png         novel views, none coinciding with a training view
//   DIR/transforms_test.json
// DIR and its subfolders are created when missing; existing files of the same names are
// replaced (each atomically).
//
// Training views are the capture: rendered at samples_per_pixel, then optionally given an
// opaque background, sensor noise and JPEG coding, like photographs. Test views are the
// held-out references: always PNG, alpha = coverage (the converter's held-out error is over
// the reference's foreground), no added noise, rendered at test_samples_per_pixel (far more
// than training) and test size, so that held-out PSNR measures the light field, not the
// references' own noise.

#include <cstdint>
#include <ostream>
#include <functional>
#include <string>

#include "lfmformat/status.h"
#include "offline/synth/camera_layouts.h"
#include "offline/synth/synth_raytracer.h"
#include "offline/synth/synth_scenes.h"

namespace lfm {

enum class ImageFormat { Png, Jpeg };

// Quality of JPEG training views (OpenImageIO's 1 … 100 scale): visible but mild artefacts.
constexpr int kSynthJpegQuality = 90;
// lfmsynth's test_samples_per_pixel (sceneCaptureDefaults): a 1024-spp test view is 47.5 dB
// (chess), 47.1 (sphere), 44.8 (torus), 53.2 (rough), 49.2 (textured), 51.2 (mirror) from a
// 4096-spp render of the same view, where 16 spp is 31 dB from it.
constexpr uint32_t kDefaultTestSamplesPerPixel = 1024;

struct SynthDatasetOptions {
  std::string scene = "chess";  // a makeNamedScene name or a mesh path
  uint32_t train_views = 64;
  uint32_t test_views = 8;
  uint32_t width = 128, height = 128;
  uint32_t samples_per_pixel = 16;  // 4 × 4 jittered; training views
  uint32_t test_samples_per_pixel = 0;       // test views; 0 = samples_per_pixel (lfmsynth: 1024)
  uint32_t test_width = 0, test_height = 0;  // test views; 0 = width × height
  float albedo_scale = 1.0f;  // scaleAlbedo on the scene (built-in or mesh file) before rendering
  bool background = false;    // training views: the environment behind the object, alpha 1
  // Training views: Gaussian noise of this standard deviation in 8-bit sRGB code values (0 … 255
  // scale, added to the sRGB-encoded value before rounding, clamped), independent per pixel and
  // channel, seeded by (seed, view). Pixels with alpha 0 get none. 0 = none.
  float noise_sigma = 0.0f;
  ImageFormat format = ImageFormat::Png;  // training views; Jpeg needs background (JPEG has no alpha)
  uint64_t seed = 1;
  SceneDetail detail;                              // tessellation of the built-in scenes (ignored for mesh files)
  CameraLayout layout = CameraLayout::Hemisphere;  // test views are drawn from the same region
  double fov_y_degrees = 40.0;
  uint32_t threads = 0;         // 0 = all cores
  bool quiet = false;           // no progress
};

struct SynthDatasetReport {
  uint32_t views = 0;  // train + test
  double seconds = 0;  // rendering and writing, wall clock
  RenderStats rays;
  double megaRaysPerSecond() const { return seconds > 0 ? double(rays.totalRays()) / seconds * 1e-6 : 0.0; }
};

// progress(split, done, total): split is "train" or "test"; called after each view is written.
using SynthProgress = std::function<void(const std::string&, size_t, size_t)>;

// Builds options.scene and writes the dataset into out_dir, calling progress (may be empty) unless
// options.quiet.
Result<SynthDatasetReport> writeSynthDataset(const std::string& out_dir, const SynthDatasetOptions& options,
                                             const SynthProgress& progress = {});
// The same with a scene already built (tests use small custom scenes).
Result<SynthDatasetReport> writeSynthDatasetForScene(const std::string& out_dir, const SynthScene& scene,
                                                     const SynthDatasetOptions& options,
                                                     const SynthProgress& progress = {});

// The rig every synthetic capture of scene uses (target = bounding-sphere centre), at the
// training size.
CameraRig synthCameraRig(const SynthScene& scene, const SynthDatasetOptions& options);

// The options lfmsynth starts a scene's capture from: SynthDatasetOptions{} with scene set and
// test_samples_per_pixel = kDefaultTestSamplesPerPixel, except "photo", the photo-like
// capture: 10 training views at 2832 × 2128, 4 spp, background, noise 2, JPEG; 4 test views at
// 708 × 532, 256 spp (fewer samples than the other scenes' references, as a 708 × 532 view
// costs 23 × a 128 × 128 one; 128 spp measured 40.6 dB from 1024 spp, so 256 is about 43.5).
// The library's own SynthDatasetOptions{} renders test views at the training spp.
SynthDatasetOptions sceneCaptureDefaults(const std::string& scene);

// "png" or "jpg": the training images' file extension.
const char* imageExtension(ImageFormat format);

}  // namespace lfm
