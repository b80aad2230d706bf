#include "offline/convert/run_conversion.h"

#include <filesystem>
#include <span>

#include <nlohmann/json.hpp>

#include "lfmformat/atomic_file.h"
#include "lfmformat/cli/output_paths.h"
#include "lfmformat/writer.h"
#include "offline/capture/cameras_nerf.h"
#include "offline/capture/capture_views.h"
#include "offline/capture/colmap_folder.h"
#include "offline/capture/image_resize.h"
#include "offline/capture/mask_folder.h"
#include "offline/capture/mesh_loader.h"
#include "offline/capture/up_axis.h"
#include "offline/convert/resource_estimate.h"

namespace lfm {
namespace {

// The options as lfmconvert names them: the META chunk's "settings".
nlohmann::json settingsJson(const ConvertOptions& o) {
  return {
      {"quality", o.quality_auto ? nlohmann::json("auto") : nlohmann::json(o.quality_db)},
      {"max_bytes", o.max_bytes},
      {"method", o.method == TermMethod::Pca ? "pca" : "nmf"},
      {"terms", o.max_terms},
      {"max_error", o.max_error},
      {"min_term_gain", o.min_term_gain},
      {"surface_resolution", o.surface_resolution == 0 ? nlohmann::json("auto") : nlohmann::json(o.surface_resolution)},
      {"view_resolution", o.view_resolution},
      {"map_precision", "float16"},
      {"compression", o.compression.vq && o.compression.bc1 ? "vq+bc1"
                      : o.compression.vq                    ? "vq"
                      : o.compression.bc1                   ? "bc1"
                                                            : "none"},
      {"vq_distortion", o.compression.vq_options.target_rms},
      {"vq_ratio", o.compression.vq_options.ratio},
      {"vq_max_codewords", o.compression.vq_options.max_codewords},
      {"bc1_quality", o.compression.bc1_quality == Bc1Quality::ClusterFit ? "cluster"
                      : o.compression.bc1_quality == Bc1Quality::RangeFit ? "range"
                                                                          : "stb"},
      {"max_atlas_size", o.compression.max_atlas_size},
      {"seed", o.seed}};
}

// Deterministic: no timings, memory or file size, so the file is the same bytes at any thread count.
nlohmann::json metadataJson(const ConvertInputs& in, const ConvertOptions& options, const ConvertReport& report,
                            const std::vector<CaptureFrame>& frames) {
  nlohmann::json metadata = {
      {"provenance",
       {{"tool", "lfmconvert"}, {"mesh", in.mesh}, {"cameras", in.cameras.empty() ? in.colmap : in.cameras}}},
      {"settings", settingsJson(options)}};
  // The training cameras' mean up, for viewers' orbits (lfmview --up auto); none when they cancel.
  if (const std::optional<UpAxis> up = meanCameraUpAxis(frames)) metadata["capture"] = {{"up_axis", upAxisName(*up)}};
  metadata["stats"] = convertReportJson(report, ConvertTotals{}, /*timings=*/false);
  return metadata;
}

// A COLMAP folder with both encodings is read as binary; options.warning is told so.
Result<std::vector<CaptureFrame>> loadFrames(const ConvertInputs& in, const ConvertOptions& options) {
  std::string note;
  std::string images = in.images;
  if (in.cameras.empty() && images.empty()) {  // the model's own errors first, then where its images are
    LFM_RETURN_IF_ERROR(findColmapModel(in.colmap).status());
    LFM_ASSIGN_OR_RETURN(images, defaultColmapImageFolder(in.colmap, true));
  }
  LFM_ASSIGN_OR_RETURN(std::vector<CaptureFrame> frames,
                       in.cameras.empty() ? loadColmapModel(in.colmap, {images, true}, &note)
                                          : loadNerfTransforms(in.cameras, in.pose_keys));
  if (!note.empty() && options.warning) options.warning("note: " + note);
  if (frames.empty()) return invalidData("the camera file lists no frames");
  if (!in.masks.empty()) LFM_RETURN_IF_ERROR(assignMaskFolder(in.masks, images, &frames));
  return frames;
}

Result<std::vector<CaptureView>> loadViews(const std::vector<CaptureFrame>& frames, uint32_t max_image_size,
                                           const ConvertOptions& options, CaptureLoadStats* stats) {
  const CaptureLoadOptions load{.threads = options.threads, .max_image_size = max_image_size};
  LFM_ASSIGN_OR_RETURN(std::vector<CaptureView> views,
                       loadCaptureViews(frames, load, stats, [&](size_t done, size_t total) {
                         if (options.progress) options.progress("load images", done, total);
                       }));
  if (stats->non_finite_pixels && options.warning) {
    options.warning("warning: masked " + std::to_string(stats->non_finite_pixels) + " NaN/infinite pixels in " +
                    std::to_string(stats->images_with_non_finite) + " images");
  }
  return views;
}

std::vector<cli::NamedPath> outputsOf(const ConvertInputs& in) {
  std::vector<cli::NamedPath> outputs{{"--out", in.out}};
  if (!in.report.empty()) outputs.push_back({"--report", in.report});
  return outputs;
}

// The input files named on the command line (the images come later, from the camera files).
std::vector<cli::NamedPath> commandLineInputsOf(const ConvertInputs& in) {
  std::vector<cli::NamedPath> inputs{{"--mesh", in.mesh}};
  if (!in.cameras.empty()) inputs.push_back({"--cameras", in.cameras});
  if (!in.test_cameras.empty()) inputs.push_back({"--test-cameras", in.test_cameras});
  if (!in.colmap.empty()) {
    for (const std::string& file : colmapModelFiles(in.colmap)) inputs.push_back({"--colmap", file});
  }
  return inputs;
}

void appendImagesOf(const std::vector<CaptureFrame>& frames, const std::string& role,
                    std::vector<cli::NamedPath>* inputs) {
  for (size_t i = 0; i < frames.size(); ++i) {
    inputs->push_back({role + " " + std::to_string(i) + "'s image", frames[i].image_path});
    if (!frames[i].mask_path.empty())
      inputs->push_back({role + " " + std::to_string(i) + "'s mask", frames[i].mask_path});
  }
}

// The images alone, before they are loaded (the whole run is estimated once S is known, in convertCapture):
// the training images at the size they will be loaded at, the test views at theirs.
Status checkImageMemory(const std::vector<CaptureFrame>& frames, const std::vector<CaptureFrame>& test_frames,
                        uint32_t max_image_size, const ConvertOptions& options) {
  uint64_t pixels = 0;
  for (const std::vector<CaptureFrame>* list : {&frames, &test_frames}) {
    for (const CaptureFrame& frame : *list) {
      const ImageSize stored{frame.camera.intrinsics.width, frame.camera.intrinsics.height};
      const ImageSize loaded = list == &frames ? limitedImageSize(stored, max_image_size) : stored;
      pixels += uint64_t(loaded.width) * loaded.height;
    }
  }
  return checkMemory(estimateImages(pixels), memoryLimit(options), "before loading the images:");
}

std::vector<uint8_t> reportBytes(const ConvertRun& run) {
  const std::string text = convertReportJson(run.report, run.totals).dump(2) + "\n";
  return {text.begin(), text.end()};
}

}  // namespace

Result<ConvertRun> runConversion(const ConvertInputs& inputs, const ConvertOptions& caller_options) {
  const StageClock whole;
  ConvertOptions options = caller_options;
  ConvertRun run;
  // Every output path is checked before any work, and again against the images once they are known.
  const std::vector<cli::NamedPath> outputs = outputsOf(inputs);
  LFM_RETURN_IF_ERROR(cli::checkOutputPaths(outputs, commandLineInputsOf(inputs)));
  LFM_RETURN_IF_ERROR(checkTileSizes(options, options.surface_resolution));
  const bool root = !options.processes || options.processes->root();  // only rank 0 writes
  if (root) {
    for (const std::string& line : cli::removeOrphanTempsOf(outputs)) {
      if (options.warning) options.warning(line);
    }
  }
  LFM_ASSIGN_OR_RETURN(const TriangleMesh mesh, loadMesh(inputs.mesh));
  LFM_ASSIGN_OR_RETURN(const std::vector<CaptureFrame> frames, loadFrames(inputs, options));
  std::vector<CaptureFrame> test_frames;
  if (!inputs.test_cameras.empty()) {
    LFM_ASSIGN_OR_RETURN(test_frames, loadNerfTransforms(inputs.test_cameras, inputs.pose_keys));
  }
  std::vector<cli::NamedPath> images;
  appendImagesOf(frames, "frame", &images);
  appendImagesOf(test_frames, "test frame", &images);
  LFM_RETURN_IF_ERROR(cli::checkOutputPaths(outputs, images));
  LFM_RETURN_IF_ERROR(checkImageMemory(frames, test_frames, inputs.max_image_size, options));

  StageClock clock;  // The images, and the test views with them.
  LFM_ASSIGN_OR_RETURN(std::vector<CaptureView> views,
                       loadViews(frames, inputs.max_image_size, options, &run.report.load));
  std::vector<CaptureView> test_views;
  if (!test_frames.empty()) {
    CaptureLoadStats test_stats;
    // References for the rendered PSNR: at their own size, whatever max_image_size is.
    LFM_ASSIGN_OR_RETURN(test_views, loadCaptureViews(test_frames, {.threads = options.threads}, &test_stats));
    options.compression.test_views = &test_views;
  }
  run.report.stages.push_back(clock.lap("load images"));

  LFM_ASSIGN_OR_RETURN(LfmFile file, convertCapture(mesh, views, options, &run.report));
  std::vector<CaptureView>().swap(views);  // free the images before writing
  if (!root) return run;

  // The .lfm and the report commit together: a failure on either leaves both old files as they were.
  clock.restart();
  file.metadata_json = metadataJson(inputs, options, run.report, frames).dump();
  LFM_ASSIGN_OR_RETURN(const std::vector<uint8_t> lfm_bytes, serializeLfm(file));
  OutputBatch batch(inputs.write_fault);
  LFM_RETURN_IF_ERROR(batch.add(inputs.out, lfm_bytes));
  run.totals.lfm_file_bytes = lfm_bytes.size();
  run.report.stages.push_back(clock.lap("write .lfm"));
  run.totals.total_seconds = whole.seconds();
  if (!inputs.report.empty()) LFM_RETURN_IF_ERROR(batch.add(inputs.report, reportBytes(run)));
  LFM_RETURN_IF_ERROR(batch.commit());
  return run;
}

}  // namespace lfm
