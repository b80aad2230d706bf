#include "offline/synth/synth_dataset.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <system_error>

#include "offline/capture/cameras_nerf.h"
#include "offline/capture/image.h"
#include "offline/capture/mesh_gltf.h"
#include "offline/capture/splitmix64.h"
#include "offline/synth/synth_scenes.h"

namespace lfm {

namespace fs = std::filesystem;

namespace {

constexpr uint32_t kMaxImageSide = 16384;

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

Status checkOptions(const SynthDatasetOptions& o) {
  if (o.width == 0 || o.height == 0 || o.width > kMaxImageSide || o.height > kMaxImageSide) {
    return invalidArgument("synth dataset: image size " + std::to_string(o.width) + "x" + std::to_string(o.height) +
                           ", expected 1 … " + std::to_string(kMaxImageSide) + " per side");
  }
  if (o.train_views == 0) return invalidArgument("synth dataset: train_views is 0, expected at least 1");
  if (o.samples_per_pixel == 0) return invalidArgument("synth dataset: samples_per_pixel is 0, expected at least 1");
  if ((o.test_width == 0) != (o.test_height == 0) || o.test_width > kMaxImageSide || o.test_height > kMaxImageSide) {
    return invalidArgument("synth dataset: test image size " + std::to_string(o.test_width) + "x" +
                           std::to_string(o.test_height) + ", expected 1 … " + std::to_string(kMaxImageSide) +
                           " per side (or 0x0: the training size)");
  }
  if (!(o.noise_sigma >= 0.0f && o.noise_sigma <= 255.0f)) {
    return invalidArgument("synth dataset: noise sigma " + std::to_string(o.noise_sigma) +
                           ", expected 0 … 255 (8-bit sRGB code values)");
  }
  if (!(o.albedo_scale > 0.0f) || !std::isfinite(o.albedo_scale)) {
    return invalidArgument("synth dataset: albedo scale " + std::to_string(o.albedo_scale) +
                           ", expected a positive number");
  }
  if (o.format == ImageFormat::Jpeg && !o.background) {
    return invalidArgument(
        "synth dataset: JPEG training views need the background on (JPEG has no alpha to mark the object)");
  }
  if (!(o.fov_y_degrees > 1.0 && o.fov_y_degrees < 170.0)) {
    return invalidArgument("synth dataset: fov_y_degrees " + std::to_string(o.fov_y_degrees) +
                           ", expected between 1 and 170");
  }
  return Status::ok();
}

Status makeFolder(const fs::path& folder) {
  std::error_code error;
  fs::create_directories(folder, error);
  if (error) return ioError(folder.string() + ": cannot create folder: " + error.message());
  return Status::ok();
}

struct SplitJob {
  const char* name;  // "train" or "test"
  std::vector<Camera> cameras;
  uint32_t first_view_index;  // keeps the noise of every view in the dataset independent
  uint32_t samples_per_pixel;
  bool background = false;
  float noise_sigma = 0.0f;
  ImageFormat format = ImageFormat::Png;
};

// Standard normal from two hashed uniforms (Box–Muller): the same bits on every platform,
// unlike std::normal_distribution.
float gaussianAt(uint64_t key) {
  uint64_t a = splitMix64Hash(key), b = splitMix64Hash(a ^ 0x5851f42d4c957f2dull);
  double u1 = (double(a >> 11) + 1.0) * 0x1.0p-53, u2 = double(b >> 11) * 0x1.0p-53;  // u1 in (0, 1]
  return float(std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * 3.14159265358979323846 * u2));
}

// Sensor noise on the sRGB-encoded values (what the writer stores), per pixel and channel.
void addSensorNoise(Image* image, float sigma, uint64_t seed, uint32_t view_index) {
  const uint64_t view_key = splitMix64Hash(splitMix64Hash(seed ^ 0x6e6f697365ull) ^ view_index);
  const float step = sigma / 255.0f;
  for (size_t p = 0; p < size_t(image->width) * image->height; ++p) {
    float* px = &image->rgba[4 * p];
    if (!(px[3] > 0.0f)) continue;
    for (int c = 0; c < 3; ++c) {
      float encoded = linearToSrgb(std::clamp(px[c], 0.0f, 1.0f)) + step * gaussianAt(view_key ^ (3 * p + c));
      px[c] = srgbToLinear(std::clamp(encoded, 0.0f, 1.0f));
    }
  }
}

struct SplitContext {
  const RayTracer* tracer;
  const SynthDatasetOptions* options;
  const SynthProgress* progress;
  Clock::time_point start;
  SynthDatasetReport* report;
};

void addStats(RenderStats* total, const RenderStats& view) {
  total->camera_rays += view.camera_rays;
  total->shadow_rays += view.shadow_rays;
  total->bsdf_rays += view.bsdf_rays;
}

// Renders and writes one split's images, then its transforms_<split>.json.
Status writeSplit(const fs::path& out_dir, const SplitJob& job, const SplitContext& ctx) {
  LFM_RETURN_IF_ERROR(makeFolder(out_dir / job.name));
  std::vector<CaptureFrame> frames;
  uint32_t count = uint32_t(job.cameras.size());
  if (*ctx.progress && !ctx.options->quiet && count) (*ctx.progress)(job.name, 0, count);  // starts the split's clock
  for (uint32_t i = 0; i < count; ++i) {
    RenderOptions render;
    render.samples_per_pixel = job.samples_per_pixel;
    render.seed = ctx.options->seed;
    render.view_index = job.first_view_index + i;
    render.threads = ctx.options->threads;
    render.background = job.background;
    RenderStats stats;
    LFM_ASSIGN_OR_RETURN(Image image, ctx.tracer->render(job.cameras[i], render, &stats));
    addStats(&ctx.report->rays, stats);
    if (job.noise_sigma > 0) addSensorNoise(&image, job.noise_sigma, render.seed, render.view_index);
    CaptureFrame frame;
    frame.camera = job.cameras[i];
    const std::string file = "r_" + std::to_string(i) + "." + imageExtension(job.format);
    frame.image_path = (out_dir / job.name / file).string();
    if (job.format == ImageFormat::Jpeg) {
      LFM_RETURN_IF_ERROR(writeJpegSrgb(frame.image_path, image, kSynthJpegQuality));
    } else {
      LFM_RETURN_IF_ERROR(writePngSrgb(frame.image_path, image));
    }
    frames.push_back(std::move(frame));
    ++ctx.report->views;
    if (*ctx.progress && !ctx.options->quiet) (*ctx.progress)(job.name, i + 1, count);
  }
  if (frames.empty()) return Status::ok();
  return writeNerfTransforms((out_dir / (std::string("transforms_") + job.name + ".json")).string(), frames);
}

}  // namespace

CameraRig synthCameraRig(const SynthScene& scene, const SynthDatasetOptions& options) {
  CameraRig rig;
  rig.target = {scene.bounds_centre.x, scene.bounds_centre.y, scene.bounds_centre.z};
  rig.object_radius = scene.bounds_radius;
  rig.fov_y_degrees = options.fov_y_degrees;
  rig.width = options.width;
  rig.height = options.height;
  return rig;
}

Result<SynthDatasetReport> writeSynthDatasetForScene(const std::string& out_dir, const SynthScene& given_scene,
                                                     const SynthDatasetOptions& options, const SynthProgress& progress) {
  LFM_RETURN_IF_ERROR(checkOptions(options));
  Clock::time_point start = Clock::now();
  SynthScene scaled;
  if (options.albedo_scale != 1.0f) {
    scaled = given_scene;
    LFM_RETURN_IF_ERROR(scaleAlbedo(&scaled, options.albedo_scale));
  }
  const SynthScene& scene = options.albedo_scale != 1.0f ? scaled : given_scene;
  LFM_ASSIGN_OR_RETURN(std::unique_ptr<RayTracer> tracer, RayTracer::create(scene));
  fs::path root(out_dir);
  LFM_RETURN_IF_ERROR(makeFolder(root));
  LFM_RETURN_IF_ERROR(writeGlb((root / "mesh.glb").string(), scene.mesh));
  CameraRig rig = synthCameraRig(scene, options);
  SplitJob train{"train", layoutCameras(rig, options.layout, options.train_views), 0, options.samples_per_pixel};
  train.background = options.background;
  train.noise_sigma = options.noise_sigma;
  train.format = options.format;
  NovelViewOptions novel;
  novel.count = options.test_views;
  novel.seed = options.seed;
  novel.domain = options.layout;
  CameraRig test_rig = rig;
  if (options.test_width > 0) test_rig.width = options.test_width, test_rig.height = options.test_height;
  SplitJob test{"test", randomNovelCameras(test_rig, novel, train.cameras), options.train_views,
                options.test_samples_per_pixel ? options.test_samples_per_pixel : options.samples_per_pixel};
  SynthDatasetReport report;
  SplitContext ctx{tracer.get(), &options, &progress, start, &report};
  LFM_RETURN_IF_ERROR(writeSplit(root, train, ctx));
  LFM_RETURN_IF_ERROR(writeSplit(root, test, ctx));
  report.seconds = secondsSince(start);
  return report;
}

Result<SynthDatasetReport> writeSynthDataset(const std::string& out_dir, const SynthDatasetOptions& options,
                                             const SynthProgress& progress) {
  LFM_RETURN_IF_ERROR(checkOptions(options));
  LFM_ASSIGN_OR_RETURN(SynthScene scene, makeNamedScene(options.scene, options.detail));
  return writeSynthDatasetForScene(out_dir, scene, options, progress);
}

SynthDatasetOptions sceneCaptureDefaults(const std::string& scene) {
  SynthDatasetOptions o;
  o.scene = scene;
  o.test_samples_per_pixel = kDefaultTestSamplesPerPixel;
  if (scene == "photo") {
    o.train_views = 10;
    o.width = 2832, o.height = 2128;
    o.samples_per_pixel = 4;
    o.background = true;
    o.noise_sigma = 2.0f;
    o.format = ImageFormat::Jpeg;
    o.test_views = 4;
    o.test_width = 708, o.test_height = 532;
    o.test_samples_per_pixel = 256;
  }
  return o;
}

const char* imageExtension(ImageFormat format) { return format == ImageFormat::Jpeg ? "jpg" : "png"; }

}  // namespace lfm
