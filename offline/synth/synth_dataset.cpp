#include "offline/synth/synth_dataset.h"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <system_error>

#include "offline/capture/cameras_nerf.h"
#include "offline/capture/image.h"
#include "offline/capture/mesh_gltf.h"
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
};

struct SplitContext {
  const RayTracer* tracer;
  const SynthDatasetOptions* options;
  std::ostream* progress;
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
  for (uint32_t i = 0; i < count; ++i) {
    RenderOptions render;
    render.samples_per_pixel = ctx.options->samples_per_pixel;
    render.seed = ctx.options->seed;
    render.view_index = job.first_view_index + i;
    render.threads = ctx.options->threads;
    RenderStats stats;
    LFM_ASSIGN_OR_RETURN(Image image, ctx.tracer->render(job.cameras[i], render, &stats));
    addStats(&ctx.report->rays, stats);
    CaptureFrame frame;
    frame.camera = job.cameras[i];
    frame.image_path = (out_dir / job.name / ("r_" + std::to_string(i) + ".png")).string();
    LFM_RETURN_IF_ERROR(writePngSrgb(frame.image_path, image));
    frames.push_back(std::move(frame));
    ++ctx.report->views;
    bool report_now = (i + 1) % std::max(ctx.options->progress_every, 1u) == 0 || i + 1 == count;
    if (ctx.progress && !ctx.options->quiet && report_now) {
      char line[160];
      std::snprintf(line, sizeof line, "lfmsynth: %s %u/%u (%.1f s)\n", job.name, i + 1, count,
                    secondsSince(ctx.start));
      *ctx.progress << line;
    }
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

Result<SynthDatasetReport> writeSynthDatasetForScene(const std::string& out_dir, const SynthScene& scene,
                                                     const SynthDatasetOptions& options, std::ostream* progress) {
  LFM_RETURN_IF_ERROR(checkOptions(options));
  Clock::time_point start = Clock::now();
  LFM_ASSIGN_OR_RETURN(std::unique_ptr<RayTracer> tracer, RayTracer::create(scene));
  fs::path root(out_dir);
  LFM_RETURN_IF_ERROR(makeFolder(root));
  LFM_RETURN_IF_ERROR(writeGlb((root / "mesh.glb").string(), scene.mesh));
  CameraRig rig = synthCameraRig(scene, options);
  SplitJob train{"train", layoutCameras(rig, options.layout, options.train_views), 0};
  NovelViewOptions novel;
  novel.count = options.test_views;
  novel.seed = options.seed;
  novel.domain = options.layout;
  SplitJob test{"test", randomNovelCameras(rig, novel, train.cameras), options.train_views};
  SynthDatasetReport report;
  SplitContext ctx{tracer.get(), &options, progress, start, &report};
  LFM_RETURN_IF_ERROR(writeSplit(root, train, ctx));
  LFM_RETURN_IF_ERROR(writeSplit(root, test, ctx));
  report.seconds = secondsSince(start);
  return report;
}

Result<SynthDatasetReport> writeSynthDataset(const std::string& out_dir, const SynthDatasetOptions& options,
                                             std::ostream* progress) {
  LFM_RETURN_IF_ERROR(checkOptions(options));
  LFM_ASSIGN_OR_RETURN(SynthScene scene, makeNamedScene(options.scene, options.detail));
  return writeSynthDatasetForScene(out_dir, scene, options, progress);
}

}  // namespace lfm
