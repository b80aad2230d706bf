// lfmconvert: mesh + calibrated photographs → .lfm light-field maps.

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <string>

#include "lfmformat/atomic_file.h"
#include "lfmformat/cli/exit_codes.h"
#include "lfmformat/writer.h"
#include "offline/capture/cameras_colmap.h"
#include "offline/capture/cameras_nerf.h"
#include "offline/capture/capture_views.h"
#include "offline/capture/mesh_loader.h"
#include "offline/convert/convert.h"
#include "offline/convert/convert_report.h"
#include "offline/tools/lfmconvert_args.h"
#include "offline/tools/progress.h"

namespace {

using lfm::tools::Arguments;

int fail(const lfm::Status& status) {
  std::cerr << "lfmconvert: " << status.toString() << "\n";
  return lfm::exitCodeFor(status);
}

std::string settingsJson(const Arguments& args) {
  const lfm::ConvertOptions& o = args.options;
  nlohmann::json j = {
      {"method", o.method == lfm::TermMethod::Pca ? "pca" : "nmf"},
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
      {"bc1_quality", o.compression.bc1_quality == lfm::Bc1Quality::ClusterFit ? "cluster"
                      : o.compression.bc1_quality == lfm::Bc1Quality::RangeFit ? "range"
                                                                               : "stb"},
      {"max_atlas_size", o.compression.max_atlas_size},
      {"seed", o.seed}};
  return j.dump();
}

}  // namespace

int main(int argc, char** argv) {
  const auto start = std::chrono::steady_clock::now();
  Arguments args;
  if (std::optional<int> exit =
          lfm::cli::answer("lfmconvert", lfm::tools::parseArguments(lfm::cli::arguments(argc, argv), &args)))
    return *exit;
  lfm::ProgressPrinter printer("lfmconvert", args.quiet);
  args.options.progress = [&](const std::string& stage, size_t done, size_t total) {
    printer.update(stage, done, total);
  };

  lfm::Result<lfm::TriangleMesh> mesh = lfm::loadMesh(args.mesh);
  if (!mesh.isOk()) return fail(mesh.status());
  lfm::Result<std::vector<lfm::CaptureFrame>> frames =
      args.cameras.empty() ? lfm::loadColmapText(args.colmap, args.images) : lfm::loadNerfTransforms(args.cameras);
  if (!frames.isOk()) return fail(frames.status());
  if (frames.value().empty()) return fail(lfm::invalidData("the camera file lists no frames"));

  lfm::ConvertReport report;
  const auto load_start = std::chrono::steady_clock::now();
  lfm::Result<std::vector<lfm::CaptureView>> views =
      lfm::loadCaptureViews(frames.value(), args.options.threads, &report.load,
                            [&](size_t done, size_t total) { printer.update("load images", done, total); });
  if (!views.isOk()) return fail(views.status());
  if (report.load.non_finite_pixels) {
    printer.message("warning: masked " + std::to_string(report.load.non_finite_pixels) + " NaN/infinite pixels in " +
                    std::to_string(report.load.images_with_non_finite) + " images");
  }
  std::vector<lfm::CaptureView> test_views;
  if (!args.test_cameras.empty()) {
    lfm::Result<std::vector<lfm::CaptureFrame>> test_frames = lfm::loadNerfTransforms(args.test_cameras);
    if (!test_frames.isOk()) return fail(test_frames.status());
    lfm::CaptureLoadStats test_stats;
    lfm::Result<std::vector<lfm::CaptureView>> loaded =
        lfm::loadCaptureViews(test_frames.value(), args.options.threads, &test_stats);
    if (!loaded.isOk()) return fail(loaded.status());
    test_views = std::move(loaded).value();
    args.options.compression.test_views = &test_views;
  }
  const double load_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - load_start).count();
  const uint64_t load_peak_rss = lfm::peakRssBytes();

  lfm::Result<lfm::LfmFile> file = lfm::convertCapture(mesh.value(), views.value(), args.options, &report);
  if (!file.isOk()) return fail(file.status());
  report.stages.insert(report.stages.begin(), {"load images", load_seconds, load_peak_rss});
  views = lfm::Result<std::vector<lfm::CaptureView>>(std::vector<lfm::CaptureView>{});  // free the images

  const auto write_start = std::chrono::steady_clock::now();
  lfm::ConvertTotals totals;
  nlohmann::json metadata = {
      {"provenance",
       {{"tool", "lfmconvert"}, {"mesh", args.mesh}, {"cameras", args.cameras.empty() ? args.colmap : args.cameras}}},
      {"settings", nlohmann::json::parse(settingsJson(args))}};
  metadata["stats"] = lfm::convertReportJson(report, totals, /*timings=*/false);
  file.value().metadata_json = metadata.dump();
  if (lfm::Status written = lfm::writeLfmFile(args.out, file.value()); !written.isOk()) return fail(written);
  std::error_code ec;
  totals.lfm_file_bytes = std::filesystem::file_size(args.out, ec);
  report.stages.push_back({"write .lfm",
                           std::chrono::duration<double>(std::chrono::steady_clock::now() - write_start).count(),
                           lfm::peakRssBytes()});
  totals.total_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  if (!args.report.empty()) {
    const std::string text = lfm::convertReportJson(report, totals).dump(2) + "\n";
    if (lfm::Status written = lfm::writeFileAtomically(
            args.report, std::span(reinterpret_cast<const uint8_t*>(text.data()), text.size()));
        !written.isOk()) {
      return fail(written);
    }
  }
  std::cout << lfm::convertReportTable(report, totals) << "wrote " << args.out << "\n";
  return lfm::kExitOk;
}
