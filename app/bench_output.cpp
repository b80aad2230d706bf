#include "app/bench_output.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <nlohmann/json.hpp>

#include "app/bench_orbit.h"

namespace lfm::app {
namespace {

using nlohmann::json;

json numberOrNull(double value) { return std::isfinite(value) ? json(value) : json(nullptr); }

const BenchmarkRow* findRow(const BenchmarkReport& report, const BenchmarkRow& like, uint32_t terms) {
  for (const BenchmarkRow& row : report.rows) {
    if (row.mode == like.mode && row.format == like.format && row.culling == like.culling &&
        row.term_lod == like.term_lod && row.backface == like.backface && row.terms == terms)
      return &row;
  }
  return nullptr;
}

// "%.*f" of a value, or "-" for NaN, "inf" for infinity.
std::string fixed(double value, int decimals) {
  if (std::isnan(value)) return "-";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", decimals, value);
  return text;
}

// A message on one line: a CSV comment must not spill into a row.
std::string oneLine(std::string text) {
  std::replace(text.begin(), text.end(), '\n', ' ');
  std::replace(text.begin(), text.end(), '\r', ' ');
  return text;
}

std::string csvNumber(double value) {
  if (std::isnan(value)) return "";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  char text[64];
  std::snprintf(text, sizeof text, "%.9g", value);
  return text;
}

// "multipass/bc1", with "/nocull" for rows measured without frustum culling, "/lod" for rows
// with term LOD and "/nobf" for rows without back-face culling.
std::string seriesName(const BenchmarkRow& row) {
  return row.mode + "/" + row.format + (row.culling ? "" : "/nocull") + (row.term_lod ? "/lod" : "") +
         (row.backface ? "" : "/nobf");
}

json passesJson(const BenchmarkRow& row) {
  json out = json::array();
  for (const PassMs& p : row.gpu_ms_per_pass) out.push_back({{"pass", p.pass}, {"ms", numberOrNull(p.ms)}});
  return out;
}

// "diffuse=1.25;term1=2.5;resolve=0.5": one CSV field, so that the column count stays fixed.
std::string passesCsv(const BenchmarkRow& row) {
  std::string out;
  for (const PassMs& p : row.gpu_ms_per_pass) out += (out.empty() ? "" : ";") + p.pass + "=" + csvNumber(p.ms);
  return out;
}

json rowJson(const BenchmarkRow& row) {
  json out = {{"terms", row.terms},
              {"mode", row.mode},
              {"format", row.format},
              {"culling", row.culling},
              {"segments_drawn", row.segments_drawn},
              {"chunks_culled", row.chunks_culled},
              {"term_lod", row.term_lod},
              {"mean_terms_drawn", row.mean_terms_drawn},
              {"segments_reduced", row.segments_reduced},
              {"psnr_vs_full_db", numberOrNull(row.psnr_vs_full_db)},
              {"draws", row.draws},
              {"backface", row.backface},
              {"back_faces_culled", row.back_faces_culled},
              {"gpu_ms_per_pass", passesJson(row)},
              {"frames", row.frames},
              {"fps", numberOrNull(row.fps)},
              {"frame_ms_median", numberOrNull(row.frame_ms_median)},
              {"frame_ms_p10", numberOrNull(row.frame_ms_p10)},
              {"frame_ms_p90", numberOrNull(row.frame_ms_p90)},
              {"gpu_ms_median", numberOrNull(row.gpu_ms_median)},
              {"cpu_ms_median", numberOrNull(row.cpu_ms_median)},
              {"covered_pixels", row.covered_pixels},
              {"layer_pixels", row.layer_pixels},
              {"mpixel_terms_per_s", numberOrNull(row.mpixel_terms_per_s)},
              {"gpu_bytes", row.gpu_bytes},
              {"buffer_bytes", row.buffer_bytes},
              {"layer_ms", numberOrNull(row.layer_ms)},
              {"per_fetch_ratio", numberOrNull(row.per_fetch_ratio)},
              {"psnr_db", numberOrNull(row.psnr_db)},
              {"ape", numberOrNull(row.ape)}};
  if (std::isinf(row.psnr_db)) out["psnr_infinite"] = true;
  if (std::isinf(row.psnr_vs_full_db)) out["psnr_vs_full_infinite"] = true;
  return out;
}

// One line per mode/format: the terms' per-fetch ratios against the 1.5 limit.
std::string perFetchSummary(const BenchmarkReport& report) {
  std::string out;
  std::vector<std::string> seen;
  for (const BenchmarkRow& first : report.rows) {
    const std::string name = seriesName(first);
    if (std::find(seen.begin(), seen.end(), name) != seen.end()) continue;
    seen.push_back(name);
    std::string ratios;
    double worst = NAN;
    for (const BenchmarkRow& row : report.rows) {
      if (seriesName(row) != name || row.terms == 0) continue;
      ratios += (ratios.empty() ? "" : ", ") + fixed(row.per_fetch_ratio, 2);
      if (std::isfinite(row.per_fetch_ratio))
        worst = std::isnan(worst) ? row.per_fetch_ratio : std::max(worst, row.per_fetch_ratio);
    }
    if (ratios.empty()) continue;
    out += "per-fetch cost ratio " + name + " (terms 1...K): " + ratios + "; worst " + fixed(worst, 2) +
           (std::isnan(worst) ? ""
            : worst <= 1.5    ? " (within 1.5x)"
                              : " (above 1.5x)") +
           "\n";
  }
  return out;
}

// One line per row with per-pass times: each pass's median and their sum beside the frame's.
std::string passTable(const BenchmarkReport& report) {
  std::string out;
  for (const BenchmarkRow& row : report.rows) {
    if (row.gpu_ms_per_pass.empty()) continue;
    double sum = 0;
    std::string passes;
    for (const PassMs& p : row.gpu_ms_per_pass) {
      passes += " " + p.pass + " " + fixed(p.ms, 3);
      sum += p.ms;
    }
    out += "  " + seriesName(row) + " " + std::to_string(row.terms) + " terms:" + passes + "; sum " + fixed(sum, 3) +
           " (frame gpu_ms " + fixed(row.gpu_ms_median, 3) + ")\n";
  }
  if (out.empty()) return out;
  return "\nGPU ms per pass (median of " + std::to_string(report.pass_frames) +
         " frames per row with a timestamp after every pass; on lavapipe each one flushes the binned work, so "
         "the sum exceeds the frame's gpu_ms):\n" +
         out;
}

}  // namespace

const char* psnrPixels(const BenchmarkReport& report) {
  if (report.reference.empty()) return "";
  return report.reference_foreground_pixels == report.reference_pixels ? "all" : "foreground";
}

void computeLayerCosts(BenchmarkReport* report) {
  for (BenchmarkRow& row : report->rows) {
    const BenchmarkRow* diffuse = findRow(*report, row, 0);
    const BenchmarkRow* previous = row.terms == 0 ? nullptr : findRow(*report, row, row.terms - 1);
    const double previous_ms = row.terms == 0 ? report->baseline_ms : previous ? previous->frame_ms_median : NAN;
    row.layer_ms = row.frame_ms_median - previous_ms;
    row.per_fetch_ratio = NAN;
    if (row.terms == 0 || !diffuse || !(diffuse->covered_pixels > 0) || !(row.layer_pixels > 0)) continue;
    const double diffuse_per_fetch = diffuse->layer_ms / diffuse->covered_pixels;  // one fetch per pixel
    const double term_per_fetch = row.layer_ms / (6.0 * row.layer_pixels);         // 3 surface + 3 view maps
    row.per_fetch_ratio = term_per_fetch / diffuse_per_fetch;
  }
}

std::string formatTable(const BenchmarkReport& report) {
  std::string out;
  char line[1024];
  std::snprintf(line, sizeof line, "device: %s (%s, %s)\nfile: %s (%llu bytes, %u terms)\n", report.device_name.c_str(),
                report.device_driver.c_str(), report.device_type.c_str(), report.file.c_str(),
                (unsigned long long)report.file_bytes, report.term_count);
  out += line;
  std::snprintf(line, sizeof line,
                "%ux%u, %u timed frames after %u warm-up frames per row on an orbit of %u stops around %s "
                "(%s; %.0f deg above the plane across it, %.0f deg vertical field of view, the object covering "
                "%.0f %% of the frame); baseline (clear + resolve) %s ms\n",
                report.width, report.height, report.frames, report.warmup, report.path_stops, report.up_axis.c_str(),
                report.up_axis_source.empty() ? "up axis" : report.up_axis_source.c_str(), report.elevation_degrees,
                report.fov_y_degrees, 100 * report.orbit_coverage, fixed(report.baseline_ms, 3).c_str());
  out += line;
  if (!report.reference.empty()) {
    const bool all = std::string(psnrPixels(report)) == "all";
    std::snprintf(line, sizeof line, "reference: %s (%u views at their own size; PSNR/APE pooled over all %llu %s)\n",
                  report.reference.c_str(), report.reference_views,
                  (unsigned long long)report.reference_foreground_pixels,
                  all ? "pixels, background included: the references mark no background" : "foreground pixels");
    out += line;
  }
  std::snprintf(line, sizeof line,
                "\n%-8s %-9s %4s %4s %5s %3s %5s %6s %8s %9s %9s %9s %9s %9s %9s %9s %8s %9s %7s %9s\n", "format",
                "mode", "cull", "bf", "segs", "lod", "terms", "drawn", "fps", "median_ms", "p10_ms", "p90_ms", "gpu_ms",
                "covered", "Mpx*t/s", "tex_MiB", "layer_ms", "fetch_rat", "psnr_db", "psnr_full");
  out += line;
  for (const BenchmarkRow& row : report.rows) {
    std::snprintf(line, sizeof line,
                  "%-8s %-9s %4s %4s %5.0f %3s %5u %6.2f %8s %9s %9s %9s %9s %9.0f %9s %9s %8s %9s %7s %9s  ape %s\n",
                  row.format.c_str(), row.mode.c_str(), row.culling ? "on" : "off",
                  !row.backface               ? "off"
                  : row.back_faces_culled > 0 ? "on"
                                              : "n/a",
                  row.segments_drawn, row.term_lod ? "on" : "off", row.terms, row.mean_terms_drawn,
                  fixed(row.fps, 2).c_str(), fixed(row.frame_ms_median, 3).c_str(), fixed(row.frame_ms_p10, 3).c_str(),
                  fixed(row.frame_ms_p90, 3).c_str(), fixed(row.gpu_ms_median, 3).c_str(), row.covered_pixels,
                  fixed(row.mpixel_terms_per_s, 2).c_str(), fixed(double(row.gpu_bytes) / (1 << 20), 2).c_str(),
                  fixed(row.layer_ms, 3).c_str(), fixed(row.per_fetch_ratio, 2).c_str(), fixed(row.psnr_db, 2).c_str(),
                  fixed(row.psnr_vs_full_db, 2).c_str(), fixed(row.ape, 3).c_str());
    out += line;
  }
  out +=
      "\nfetch_rat: a term pass's cost per texture fetch (6 per pixel) over the diffuse pass's (1 per pixel);\n"
      "layer_ms: t(k) - t(k-1), for 0 terms t(0) - t(baseline). Mpx*t/s: covered pixels x terms per second.\n"
      "lod: terms by need; drawn: mean terms drawn per segment (by triangles); psnr_full: the LOD frames\n"
      "against the same frames without LOD (dB, over the pixels they cover).\n";
  out += perFetchSummary(report);
  out += passTable(report);
  for (const std::string& note : report.notes) out += "note: " + note + "\n";
  if (!report.complete)
    out += "INCOMPLETE: the run ended after " + std::to_string(report.rows.size()) + " rows: " + report.error + "\n";
  return out;
}

std::string formatJson(const BenchmarkReport& report) {
  json rows = json::array();
  for (const BenchmarkRow& row : report.rows) rows.push_back(rowJson(row));
  json root = {
      {"device", {{"name", report.device_name}, {"driver", report.device_driver}, {"type", report.device_type}}},
      {"resolution", {{"width", report.width}, {"height", report.height}}},
      {"file", report.file},
      {"file_bytes", report.file_bytes},
      {"term_count", report.term_count},
      {"frames", report.frames},
      {"warmup", report.warmup},
      {"pass_frames", report.pass_frames},
      {"baseline_ms", numberOrNull(report.baseline_ms)},
      {"gpu_timeout_ms", report.gpu_timeout_ms},
      {"camera_path",
       {{"stops", report.path_stops},
        {"orbit", report.orbit},
        {"up_axis", report.up_axis},
        {"up_axis_source", report.up_axis_source},
        {"elevation_deg", report.elevation_degrees},
        {"fov_y_deg", report.fov_y_degrees},
        {"distance", report.orbit_distance},
        {"target_coverage", kOrbitTargetCoverage},
        {"coverage", report.orbit_coverage},
        {"bounding_sphere_diameter_of_height", report.orbit_sphere_fraction}}},
      {"complete", report.complete},
      {"error", report.complete ? json(nullptr) : json(report.error)},
      {"notes", report.notes},
      {"null_values",
       "JSON has no NaN or infinity: null is a value that does not exist (gpu_ms_median without GPU "
       "timestamps, per_fetch_ratio of 0 terms, psnr_db/ape/psnr_pixels without --reference, error of a "
       "complete run); psnr_db is also null when infinite (identical foregrounds), with psnr_infinite: true; "
       "psnr_vs_full_db "
       "is null for rows without term LOD, and when infinite with psnr_vs_full_infinite: true"},
      {"rows", std::move(rows)}};
  if (!report.reference.empty()) {
    const bool all = std::string(psnrPixels(report)) == "all";
    root["reference"] = {{"path", report.reference},
                         {"views", report.reference_views},
                         {"foreground_pixels", report.reference_foreground_pixels},
                         {"pixels", report.reference_pixels},
                         {"views_without_alpha", report.reference_views_without_alpha},
                         {"pooling", all ? "PSNR and APE over all pixels of all views (no reference pixel is "
                                           "background: no alpha channel or mask, or an opaque one), sRGB 8-bit"
                                         : "PSNR and APE over all foreground pixels (alpha or mask > 0.5) of all "
                                           "views, sRGB 8-bit"}};
  }
  root["psnr_pixels"] = report.reference.empty() ? json(nullptr) : json(psnrPixels(report));
  return root.dump(2) + "\n";
}

std::string formatCsv(const BenchmarkReport& report) {
  std::string out =
      "terms,mode,format,frames,fps,frame_ms_median,frame_ms_p10,frame_ms_p90,gpu_ms_median,covered_pixels,"
      "layer_pixels,mpixel_terms_per_s,gpu_bytes,buffer_bytes,layer_ms,per_fetch_ratio,psnr_db,ape,culling,"
      "segments_drawn,chunks_culled,gpu_ms_per_pass,draws,cpu_ms_median,term_lod,mean_terms_drawn,segments_reduced,"
      "psnr_vs_full_db,backface,back_faces_culled\n";
  for (const BenchmarkRow& row : report.rows) {
    out += std::to_string(row.terms) + "," + row.mode + "," + row.format + "," + std::to_string(row.frames);
    for (double value : {row.fps, row.frame_ms_median, row.frame_ms_p10, row.frame_ms_p90, row.gpu_ms_median,
                         row.covered_pixels, row.layer_pixels, row.mpixel_terms_per_s}) {
      out += "," + csvNumber(value);
    }
    out += "," + std::to_string(row.gpu_bytes) + "," + std::to_string(row.buffer_bytes);
    for (double value : {row.layer_ms, row.per_fetch_ratio, row.psnr_db, row.ape}) out += "," + csvNumber(value);
    out += std::string(",") + (row.culling ? "on" : "off") + "," + csvNumber(row.segments_drawn) + "," +
           csvNumber(row.chunks_culled) + "," + passesCsv(row) + "," + csvNumber(row.draws) + "," +
           csvNumber(row.cpu_ms_median) + "," + (row.term_lod ? "on" : "off") + "," + csvNumber(row.mean_terms_drawn) +
           "," + csvNumber(row.segments_reduced) + "," + csvNumber(row.psnr_vs_full_db) + "," +
           (row.backface ? "on" : "off") + "," + csvNumber(row.back_faces_culled) + "\n";
  }
  // After the rows, so that a reader that skips '#' lines (or stops at the first short line) keeps them.
  if (!report.complete) out += "# incomplete: " + oneLine(report.error) + "\n";
  return out;
}

}  // namespace lfm::app
