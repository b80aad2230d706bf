#include "offline/convert/convert_report.h"

#include <cmath>
#include <cstdio>
#include <string>

#include "offline/convert/quality_auto.h"

namespace lfm {
namespace {

double ratio(uint64_t numerator, uint64_t denominator) {
  return denominator ? double(numerator) / double(denominator) : 0.0;
}

// JSON has no infinity: an error-free figure (PSNR +inf) is written as null.
nlohmann::json finiteOrNull(double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr); }

nlohmann::json errorJson(const ErrorPoint& point) {
  nlohmann::json j = {{"rms", point.rms}};
  j["psnr_db"] = finiteOrNull(point.psnr_db);
  if (point.terms >= 0) j["terms"] = point.terms;
  return j;
}

std::string mib(uint64_t bytes) {
  char text[32];
  std::snprintf(text, sizeof text, "%.2f MiB", double(bytes) / (1024.0 * 1024.0));
  return text;
}

// Matrix error after compression: the factorisation's and the compression's squared errors
// added (their cross term neglected), over the factorisation's matrix entries.
ErrorPoint compressedError(const ConvertReport& r, const CompressionConfig& c) {
  const double energy = r.factor_error_energy + c.compression_energy;
  const double rms = r.matrix_entries > 0 ? std::sqrt(energy / r.matrix_entries) : 0.0;
  return {-1, rms, rms > 0 ? 20 * std::log10(1.0 / rms) : INFINITY};
}

nlohmann::json compressionJson(const ConvertReport& r, bool timings) {
  const CompressionReport& c = r.compression;
  nlohmann::json groups = nlohmann::json::array();
  for (const MapVqGroup& g : c.vq.groups) {
    nlohmann::json j = {{"name", g.name},
                        {"maps", g.maps},
                        {"codewords", g.codewords},
                        {"rms", g.rms},
                        {"weighted_rms", g.weighted_rms},
                        {"lloyd_iterations", g.lloyd_iterations}};
    if (timings) {
      j["lloyd_seconds"] = g.lloyd_seconds;
      j["lloyd_iterations_per_second"] = g.lloyd_seconds > 0 ? g.lloyd_iterations / g.lloyd_seconds : 0.0;
    }
    groups.push_back(j);
  }
  nlohmann::json configs = nlohmann::json::array();
  for (const CompressionConfig& k : c.configs) {
    const ErrorPoint e = compressedError(r, k);
    nlohmann::json j = {
        {"name", k.name},
        {"vq", k.vq},
        {"bc1", k.bc1},
        {"atlases", k.atlases},
        {"atlas_bytes", k.atlas_bytes},
        {"bytes", k.map_texel_bytes},
        {"ratio_resampled", ratio(r.resampled_bytes, k.map_texel_bytes)},
        {"ratio_images", ratio(r.input_image_bytes, k.map_texel_bytes)},
        {"file_bytes_without_meta", k.file_bytes},
        {"ratio_resampled_to_file", ratio(r.resampled_bytes, k.file_bytes)},
        {"compression_rms", r.matrix_entries > 0 ? std::sqrt(k.compression_energy / r.matrix_entries) : 0.0},
        {"matrix_error", errorJson(e)},
        {"srgb_psnr_db", k.srgb_psnr_db}};
    if (k.bc1) j["bc1_atlas_psnr_db"] = {{"min", k.bc1_min_psnr_db}, {"median", k.bc1_median_psnr_db}};
    if (k.test_psnr_db != 0) j["test_views"] = {{"psnr_db", finiteOrNull(k.test_psnr_db)}, {"ape", k.test_ape}};
    if (timings) j["seconds"] = k.seconds;
    configs.push_back(j);
  }
  return {{"segments", c.segments},
          {"vertices_after_segmentation", c.vertices_after_segmentation},
          {"max_triangles_per_segment", c.max_triangles_per_segment},
          {"max_vertices_per_segment", c.max_vertices_per_segment},
          {"bytes_convention",
           "bytes: RGB8 map texels without gutters for uncompressed maps (the dissertation's "
           "Table 6.2), stored atlas bytes with scale/bias tables for BC1"},
          {"matrix_error_convention",
           "factorisation and compression squared errors added over the vertex "
           "light-field matrices (cross term neglected)"},
          {"vq_groups", groups},
          {"configurations", configs},
          {"written", c.configs.empty() ? "" : c.configs.front().name}};
}

std::string compressionTable(const ConvertReport& r) {
  const CompressionReport& c = r.compression;
  std::string out;
  char line[320];
  auto add = [&](const char* format, auto... values) {
    std::snprintf(line, sizeof line, format, values...);
    out += line;
  };
  add("\ncompression: %u segments (budget %u triangles, %u vertices each); %u vertices with border copies\n",
      c.segments, c.max_triangles_per_segment, c.max_vertices_per_segment, c.vertices_after_segmentation);
  if (!c.vq.groups.empty()) {
    out += "VQ codebooks: ";
    for (size_t i = 0; i < c.vq.groups.size(); ++i) {
      const MapVqGroup& g = c.vq.groups[i];
      add("%s%s %u→%u", i ? ", " : "", g.name.c_str(), g.maps, g.codewords);
    }
    out += "\n";
  }
  const bool tests = !c.configs.empty() && c.configs.front().test_psnr_db != 0;
  out += "configuration       bytes        :1 resampled  :1 images  matrix PSNR  sRGB PSNR  file (no META)";
  out += tests ? "  test PSNR   APE\n" : "\n";
  for (size_t i = 0; i < c.configs.size(); ++i) {
    const CompressionConfig& k = c.configs[i];
    const std::string name = k.name + (i == 0 ? " (written)" : "");
    add("%-18s  %-11s  %12.1f  %10.2f  %11.2f  %9.2f  %s", name.c_str(), mib(k.map_texel_bytes).c_str(),
        ratio(r.resampled_bytes, k.map_texel_bytes), ratio(r.input_image_bytes, k.map_texel_bytes),
        compressedError(r, k).psnr_db, k.srgb_psnr_db, mib(k.file_bytes).c_str());
    if (tests) add("  %9.2f  %5.2f", k.test_psnr_db, k.test_ape);
    out += "\n";
  }
  return out;
}

const char* formatName(TexelFormat f) {
  return f == TexelFormat::Bc1Rgb ? "BC1" : f == TexelFormat::Rgba8 ? "RGBA8" : "RGBA16F";
}

// Rate–distortion mode: the target, every allocation the search built, the chosen one, the
// form of each map group.
nlohmann::json rateJson(const ConvertReport& r) {
  const CompressionReport& c = r.compression;
  nlohmann::json points = nlohmann::json::array();
  for (size_t i = 0; i < c.rate_points.size(); ++i) {
    const RatePoint& p = c.rate_points[i];
    points.push_back({{"price", p.price},
                      {"file_bytes_without_meta", p.file_bytes},
                      {"psnr_db", p.psnr_db},
                      {"meets_quality", p.meets_quality},
                      {"within_bytes", p.within_bytes},
                      {"chosen", int(i) == c.chosen_point}});
    if (p.cost_per_db > 0) points.back()["cost_per_db"] = p.cost_per_db;
  }
  nlohmann::json forms = nlohmann::json::array();
  for (const GroupForm& f : c.forms)
    forms.push_back({{"name", f.name},
                     {"vq", f.vq},
                     {"format", formatName(f.format)},
                     {"maps", f.maps},
                     {"codewords", f.codewords},
                     {"atlas_bytes", f.atlas_bytes},
                     {"why", f.why}});
  const RatePoint chosen = c.chosen_point >= 0 ? c.rate_points[size_t(c.chosen_point)] : RatePoint{};
  nlohmann::json j = {{"quality_db", r.quality_db},
                      {"quality_auto", r.quality_auto},
                      {"guard_psnr_db", r.guard_psnr_db},
                      {"auto_cost_per_db", r.auto_cost_per_db},
                      {"psnr_db", chosen.psnr_db},
                      {"quality_met", chosen.psnr_db >= r.quality_db - 0.1},
                      {"quality_missed_by_db", std::max(0.0, r.quality_db - chosen.psnr_db)},
                      {"max_bytes", r.max_bytes},
                      {"psnr_convention",
                       "stored light field against the resampled one, 8-bit sRGB units: squared linear errors "
                       "weighted by the sRGB curve's slope at each vertex's mean radiance, factorisation and "
                       "compression errors added"},
                      {"term_psnr_db", r.weighted_factor_energy > 0 && r.matrix_entries > 0
                                           ? nlohmann::json(10 * std::log10(r.matrix_entries / r.weighted_factor_energy))
                                           : nlohmann::json(nullptr)},
                      {"curve", points},
                      {"groups", forms}};
  return j;
}

std::string rateTable(const ConvertReport& r) {
  const CompressionReport& c = r.compression;
  std::string out;
  char line[400];
  auto add = [&](const char* format, auto... values) {
    std::snprintf(line, sizeof line, format, values...);
    out += line;
  };
  const RatePoint chosen = c.chosen_point >= 0 ? c.rate_points[size_t(c.chosen_point)] : RatePoint{};
  if (r.quality_auto)
    add("\nquality: auto, %.2f dB (8-bit sRGB, against the resampled light field): one more dB would cost %.0f %% "
        "more bytes here (target %.0f %%)",
        r.quality_db, 100 * r.auto_cost_per_db, 100 * kAutoCostPerDb);
  else
    add("\nquality: target %.2f dB (8-bit sRGB, against the resampled light field)", r.quality_db);
  add("; reached %.2f dB in %s", chosen.psnr_db, mib(chosen.file_bytes).c_str());
  if (r.max_bytes) add(" (budget %s)", mib(r.max_bytes).c_str());
  out += "\n";
  if (chosen.psnr_db < r.quality_db - 0.1)
    add("warning: the quality is missed by %.2f dB%s\n", r.quality_db - chosen.psnr_db,
        chosen.within_bytes && r.max_bytes ? ": the byte budget wins" : "");
  out += r.quality_auto ? "rate-distortion: allocations considered (bytes without META, PSNR dB, cost of one more dB)\n"
                        : "rate-distortion: allocations considered (bytes without META, PSNR dB)\n";
  for (size_t i = 0; i < c.rate_points.size(); ++i) {
    const RatePoint& p = c.rate_points[i];
    char cost[32] = "";
    if (p.cost_per_db > 0) std::snprintf(cost, sizeof cost, "  %6.0f %%", 100 * p.cost_per_db);
    add("  %-11s  %6.2f%s%s%s\n", mib(p.file_bytes).c_str(), p.psnr_db, cost,
        int(i) == c.chosen_point ? "  <- chosen" : "", !p.within_bytes ? "  (over the budget)" : "");
  }
  out += "map groups: form, code vectors, atlas bytes, why\n";
  for (const GroupForm& f : c.forms)
    add("  %-10s %-3s %-5s %5u/%-6u %9llu  %s\n", f.name.c_str(), f.vq ? "VQ" : "-", formatName(f.format), f.codewords,
        f.maps, (unsigned long long)f.atlas_bytes, f.why.c_str());
  return out;
}

// The training images as stored and as loaded (--max-image-size). The limit is written only when it
// resized an image: one above every image changes nothing, so the .lfm (whose META holds this)
// stays the same bytes as without it.
nlohmann::json imagesJson(const CaptureLoadStats& load) {
  nlohmann::json sizes = nlohmann::json::array();
  for (const ImageSizeGroup& g : load.sizes) {
    sizes.push_back({{"images", g.images},
                     {"width", g.original.width},
                     {"height", g.original.height},
                     {"loaded_width", g.loaded.width},
                     {"loaded_height", g.loaded.height}});
  }
  nlohmann::json j = {{"count", load.images}, {"resized", load.images_resized}, {"sizes", sizes}};
  if (load.images_resized) j["max_image_size"] = load.max_image_size;
  return j;
}

// "images: 10 at 2832x2128 loaded at 1024x769 (--max-image-size 1024)"; a capture of many sizes
// lists the first few.
std::string imagesLine(const CaptureLoadStats& load) {
  constexpr size_t kListed = 3;
  std::string line = "images: ";
  for (size_t i = 0; i < load.sizes.size() && i < kListed; ++i) {
    const ImageSizeGroup& g = load.sizes[i];
    if (i) line += ", ";
    line +=
        std::to_string(g.images) + " at " + std::to_string(g.original.width) + "x" + std::to_string(g.original.height);
    if (g.loaded.width != g.original.width || g.loaded.height != g.original.height)
      line += " loaded at " + std::to_string(g.loaded.width) + "x" + std::to_string(g.loaded.height);
  }
  if (load.sizes.size() > kListed) line += " and " + std::to_string(load.sizes.size() - kListed) + " more sizes";
  if (load.images_resized) line += " (--max-image-size " + std::to_string(load.max_image_size) + ")";
  return line + "\n";
}

}  // namespace

nlohmann::json convertReportJson(const ConvertReport& r, const ConvertTotals& totals, bool timings) {
  nlohmann::json j;
  if (timings) {
    nlohmann::json stages = nlohmann::json::array();
    for (const StageReport& s : r.stages) {
      stages.push_back({{"name", s.name}, {"seconds", s.seconds}, {"peak_rss_bytes", s.peak_rss_bytes}});
    }
    j["stages"] = stages;
    j["total_seconds"] = totals.total_seconds;
    // With the timings: the limit depends on the machine, and META must not.
    j["memory"] = {{"estimated_peak_bytes", r.estimated_peak_bytes}, {"limit_bytes", r.memory_limit_bytes}};
    j["processes"] = r.ranks;  // MPI ranks that shared the fitting; with the timings, as META must not vary with it
    j["cpu_seconds"] = {{"resample", r.resample_cpu_seconds},
                        {"factorise", r.factor_cpu_seconds},
                        {"baseline_randomized_svd", r.baseline_svd_cpu_seconds}};
  }
  if (r.load.images) j["images"] = imagesJson(r.load);
  j["mesh"] = {{"vertices", r.vertices},
               {"triangles", r.triangles},
               {"vertices_welded", r.vertices_welded},
               {"triangles_dropped", r.triangles_dropped},
               {"surface_resolution", r.surface_resolution},
               {"surface_resolution_auto", r.surface_resolution_auto},
               {"median_projected_edge_px", r.median_projected_edge_px},
               {"view_resolution", r.view_resolution},
               {"closed_oriented", r.closure.closed_oriented},
               {"closure",
                {{"boundary_edges", r.closure.boundary_edges},
                 {"non_manifold_edges", r.closure.non_manifold_edges},
                 {"misoriented_edges", r.closure.misoriented_edges},
                 {"degenerate_triangles", r.closure.degenerate_triangles},
                 {"pieces", r.closure.components},
                 {"non_positive_pieces", r.closure.non_positive_components},
                 {"signed_volume", r.closure.signed_volume},
                 {"why_not", r.closure.reason}}}};
  j["visibility"] = {{"views", r.views},
                     {"vertices_without_views", r.vertices_without_views},
                     {"vertices_filled_from_neighbours", r.vertices_filled},
                     {"vertices_under_three_views", r.vertices_under_three_views},
                     {"mean_views_per_vertex", r.mean_views_per_vertex},
                     {"view_sets",
                      {{"empty", r.view_set_kinds[0]},
                       {"single", r.view_set_kinds[1]},
                       {"collinear", r.view_set_kinds[2]},
                       {"delaunay", r.view_set_kinds[3]}}},
                     {"non_finite_pixels_masked", r.load.non_finite_pixels},
                     {"images_with_non_finite_pixels", r.load.images_with_non_finite}};
  j["sanity"] = {{"vertices_seen", r.sanity.vertices_seen},
                 {"seen_fraction", r.sanity.seen_fraction},
                 {"few_vertices_seen", r.sanity.few_vertices_seen},
                 {"cameras_inside_mesh", r.sanity.cameras_inside_mesh},
                 {"first_camera_inside", r.sanity.first_camera_inside},
                 {"image_oversize", r.sanity.image_oversize},
                 {"images_oversized", r.sanity.images_oversized},
                 {"warnings", r.sanity.warnings}};
  j["sizes"] = {{"input_image_bytes", r.input_image_bytes},
                {"input_foreground_bytes", r.input_foreground_bytes},
                {"resampled_bytes", r.resampled_bytes},
                {"vertex_matrix_bytes", r.vertex_matrix_bytes},
                {"map_bytes", r.map_bytes},
                {"ratio_resampled_to_maps", ratio(r.resampled_bytes, r.map_bytes)},
                {"ratio_images_to_maps", ratio(r.input_image_bytes, r.map_bytes)},
                {"ratio_foreground_to_maps", ratio(r.input_foreground_bytes, r.map_bytes)}};
  if (timings) {
    j["sizes"]["lfm_file_bytes"] = totals.lfm_file_bytes;
    j["sizes"]["ratio_resampled_to_file"] = ratio(r.resampled_bytes, totals.lfm_file_bytes);
    j["sizes"]["ratio_images_to_file"] = ratio(r.input_image_bytes, totals.lfm_file_bytes);
  }
  nlohmann::json curve = nlohmann::json::array();
  for (const ErrorPoint& p : r.error_curve) curve.push_back(errorJson(p));
  j["errors"] = {{"convention", "RMS over all vertex light-field matrices, linear radiance; PSNR peak 1"},
                 {"every_vertex_k_terms", curve},
                 {"selected_term_counts", errorJson(r.selected)}};
  if (!r.other_method_error_curve.empty()) {
    nlohmann::json other = nlohmann::json::array();
    for (const ErrorPoint& p : r.other_method_error_curve) other.push_back(errorJson(p));
    j["errors"]["other_method_every_vertex_k_terms"] = other;
  }
  j["term_histogram"] = r.term_histogram;
  if (r.quality_db > 0) j["rate_distortion"] = rateJson(r);
  if (!r.compression.configs.empty()) j["compression"] = compressionJson(r, timings);
  return j;
}

std::string convertReportTable(const ConvertReport& r, const ConvertTotals& totals) {
  std::string out;
  char line[256];
  auto add = [&](const char* format, auto... values) {
    std::snprintf(line, sizeof line, format, values...);
    out += line;
  };
  add("mesh: %u vertices, %u triangles; surface resolution %d%s (median longest projected edge %.1f px), view grid "
      "%dx%d\n",
      r.vertices, r.triangles, r.surface_resolution, r.surface_resolution_auto ? " (auto)" : "",
      r.median_projected_edge_px, r.view_resolution, r.view_resolution);
  out += r.closure.closed_oriented
             ? "mesh is closed and outward-oriented: back faces may be culled\n"
             : "mesh is not closed and outward-oriented (" + r.closure.reason + "): back faces are drawn\n";
  add("views: %u; %.1f usable per vertex; %u vertices with none (%u given their neighbours' colour, the rest "
      "black), %u with fewer than 3\n",
      r.views, r.mean_views_per_vertex, r.vertices_without_views, r.vertices_filled, r.vertices_under_three_views);
  if (r.load.images) out += imagesLine(r.load);
  for (const std::string& warning : r.sanity.warnings) out += warning + "\n";
  if (r.load.non_finite_pixels) {
    add("warning: %llu non-finite pixels in %u images were masked out\n", (unsigned long long)r.load.non_finite_pixels,
        r.load.images_with_non_finite);
  }
  out += "\nstage                      wall s   peak RSS\n";
  for (const StageReport& s : r.stages)
    add("%-24s %8.2f   %s\n", s.name.c_str(), s.seconds, mib(s.peak_rss_bytes).c_str());
  add("%-24s %8.2f\n", "total", totals.total_seconds);
  add("memory: estimated peak %s (worst case the options allow), limit %s\n", mib(r.estimated_peak_bytes).c_str(),
      mib(r.memory_limit_bytes).c_str());
  if (r.ranks > 1) add("processes: %d MPI ranks shared the fitting; rank 0's figures\n", r.ranks);
  add("cpu s: resample %.2f, factorise %.2f", r.resample_cpu_seconds, r.factor_cpu_seconds);
  if (r.baseline_svd_cpu_seconds > 0) {
    add(", randomised SVD baseline %.2f (factorise / baseline = %.2f)", r.baseline_svd_cpu_seconds,
        r.factor_cpu_seconds / r.baseline_svd_cpu_seconds);
  }
  const bool other = !r.other_method_error_curve.empty();
  out += other ? "\n\nterms  matrix RMS   PSNR dB   other method: RMS   PSNR dB   (every vertex with k terms)\n"
               : "\n\nterms  matrix RMS   PSNR dB   (every vertex with k terms)\n";
  for (size_t k = 0; k < r.error_curve.size(); ++k) {
    const ErrorPoint& p = r.error_curve[k];
    add("%5d  %10.6f  %8.2f", p.terms, p.rms, p.psnr_db);
    if (other) add("   %17.6f  %8.2f", r.other_method_error_curve[k].rms, r.other_method_error_curve[k].psnr_db);
    out += "\n";
  }
  add("chosen %10.6f  %8.2f   per-vertex term counts:", r.selected.rms, r.selected.psnr_db);
  for (size_t k = 0; k < r.term_histogram.size(); ++k) add(" %zu:%u", k, r.term_histogram[k]);
  out += "\n\nsizes (3 bytes per RGB sample)\n";
  add("input images        %s  (foreground %s)\n", mib(r.input_image_bytes).c_str(),
      mib(r.input_foreground_bytes).c_str());
  add("resampled           %s  (vertex matrices %s)\n", mib(r.resampled_bytes).c_str(),
      mib(r.vertex_matrix_bytes).c_str());
  add("light-field maps    %s  = %.1f:1 of resampled, %.1f:1 of images\n", mib(r.map_bytes).c_str(),
      ratio(r.resampled_bytes, r.map_bytes), ratio(r.input_image_bytes, r.map_bytes));
  add(".lfm file           %s  = %.1f:1 of resampled, %.1f:1 of images\n", mib(totals.lfm_file_bytes).c_str(),
      ratio(r.resampled_bytes, totals.lfm_file_bytes), ratio(r.input_image_bytes, totals.lfm_file_bytes));
  if (!r.compression.configs.empty()) out += compressionTable(r);
  if (r.quality_db > 0) out += rateTable(r);
  return out;
}

}  // namespace lfm
