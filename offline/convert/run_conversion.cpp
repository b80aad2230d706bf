#include "offline/convert/run_conversion.h"

#include <filesystem>
#include <span>

#include <nlohmann/json.hpp>

#include "lfmformat/atomic_file.h"
#include "lfmformat/writer.h"
#include "offline/capture/cameras_colmap.h"
#include "offline/capture/cameras_nerf.h"
#include "offline/capture/capture_views.h"
#include "offline/capture/mesh_loader.h"

namespace lfm {
namespace {

// The options as lfmconvert names them: the META chunk's "settings".
nlohmann::json settingsJson(const ConvertOptions& o) {
  return {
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
nlohmann::json metadataJson(const ConvertInputs& in, const ConvertOptions& options, const ConvertReport& report) {
  nlohmann::json metadata = {
      {"provenance",
       {{"tool", "lfmconvert"}, {"mesh", in.mesh}, {"cameras", in.cameras.empty() ? in.colmap : in.cameras}}},
      {"settings", settingsJson(options)}};
  metadata["stats"] = convertReportJson(report, ConvertTotals{}, /*timings=*/false);
  return metadata;
}

Result<std::vector<CaptureFrame>> loadFrames(const ConvertInputs& in) {
  LFM_ASSIGN_OR_RETURN(std::vector<CaptureFrame> frames,
                       in.cameras.empty() ? loadColmapText(in.colmap, in.images) : loadNerfTransforms(in.cameras));
  if (frames.empty()) return invalidData("the camera file lists no frames");
  return frames;
}

Result<std::vector<CaptureView>> loadViews(const std::vector<CaptureFrame>& frames, const ConvertOptions& options,
                                           CaptureLoadStats* stats) {
  LFM_ASSIGN_OR_RETURN(std::vector<CaptureView> views,
                       loadCaptureViews(frames, options.threads, stats, [&](size_t done, size_t total) {
                         if (options.progress) options.progress("load images", done, total);
                       }));
  if (stats->non_finite_pixels && options.warning) {
    options.warning("warning: masked " + std::to_string(stats->non_finite_pixels) + " NaN/infinite pixels in " +
                    std::to_string(stats->images_with_non_finite) + " images");
  }
  return views;
}

Result<std::vector<CaptureView>> loadTestViews(const std::string& test_cameras, unsigned threads) {
  LFM_ASSIGN_OR_RETURN(std::vector<CaptureFrame> frames, loadNerfTransforms(test_cameras));
  CaptureLoadStats stats;
  return loadCaptureViews(frames, threads, &stats);
}

Status writeReport(const std::string& path, const ConvertRun& run) {
  const std::string text = convertReportJson(run.report, run.totals).dump(2) + "\n";
  return writeFileAtomically(path, std::span(reinterpret_cast<const uint8_t*>(text.data()), text.size()));
}

}  // namespace

Result<ConvertRun> runConversion(const ConvertInputs& inputs, const ConvertOptions& caller_options) {
  const StageClock whole;
  ConvertOptions options = caller_options;
  ConvertRun run;
  LFM_ASSIGN_OR_RETURN(const TriangleMesh mesh, loadMesh(inputs.mesh));
  LFM_ASSIGN_OR_RETURN(const std::vector<CaptureFrame> frames, loadFrames(inputs));

  StageClock clock;  // The images, and the test views with them.
  LFM_ASSIGN_OR_RETURN(std::vector<CaptureView> views, loadViews(frames, options, &run.report.load));
  std::vector<CaptureView> test_views;
  if (!inputs.test_cameras.empty()) {
    LFM_ASSIGN_OR_RETURN(test_views, loadTestViews(inputs.test_cameras, options.threads));
    options.compression.test_views = &test_views;
  }
  run.report.stages.push_back(clock.lap("load images"));

  LFM_ASSIGN_OR_RETURN(LfmFile file, convertCapture(mesh, views, options, &run.report));
  std::vector<CaptureView>().swap(views);  // free the images before writing

  clock.restart();
  file.metadata_json = metadataJson(inputs, options, run.report).dump();
  LFM_RETURN_IF_ERROR(writeLfmFile(inputs.out, file));
  std::error_code ec;
  run.totals.lfm_file_bytes = std::filesystem::file_size(inputs.out, ec);
  run.report.stages.push_back(clock.lap("write .lfm"));
  run.totals.total_seconds = whole.seconds();

  if (!inputs.report.empty()) LFM_RETURN_IF_ERROR(writeReport(inputs.report, run));
  return run;
}

}  // namespace lfm
