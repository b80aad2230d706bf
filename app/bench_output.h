#pragma once
// The benchmark's results and their three forms: a table for people (stdout), JSON and CSV for
// scripts. Plain data, no Vulkan: the benchmark fills a BenchmarkReport, these functions print it.

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

namespace lfm::app {

// One measured configuration: a term count, a render mode, a texture format.
// Times are milliseconds per frame over the timed frames of the orbit path; NaN where a value
// does not exist (no GPU timestamps, no reference, a ratio without a previous row).
// GPU time of one pass (renderer::framePassNames), median over the row's pass-timing frames.
struct PassMs {
  std::string pass;
  double ms = 0;
};

struct BenchmarkRow {
  uint32_t terms = 0;
  std::string mode;     // "multipass" | "fused"
  bool culling = true;  // frustum culling of segments (--culling)
  bool backface = true;          // back-face culling asked for (--backface); applies only to closed meshes
  double back_faces_culled = 0;  // fraction of the timed frames that culled back faces (0 for open meshes)
  // Terms by need (--term-lod; renderer/term_lod.h): mean_terms_drawn is the terms each drawn
  // segment draws, weighted by its triangles, mean over the timed frames (with LOD off:
  // min(terms, the segment's stored count)); segments_reduced the segments LOD drew with fewer,
  // mean likewise. psnr_vs_full_db: the LOD frames against the same frames with LOD off, pooled
  // over the pixels the full frames cover (the error LOD costs); NaN for LOD-off rows.
  bool term_lod = false;
  double mean_terms_drawn = 0;
  double segments_reduced = 0;
  double psnr_vs_full_db = NAN;
  std::string format;  // "bc1" | "rgba8" (BC1 decoded at upload) | a non-BC1 file's atlas format ("rgba16f")
  uint32_t frames = 0;
  double fps = 0;                                                  // 1000 / frame_ms_median
  double frame_ms_median = 0, frame_ms_p10 = 0, frame_ms_p90 = 0;  // wall clock around a fenced submit
  double gpu_ms_median = NAN;                                      // GPU timestamps; NaN: unsupported
  // The process's CPU time around each frame's render, median: on a software device (lavapipe)
  // the work done, which other jobs on the machine disturb far less than the wall clock.
  double cpu_ms_median = NAN;
  double segments_drawn = 0;                                       // mean over the timed frames, after culling
  double chunks_culled = 0;  // of the renderer's culling chunks (kCullChunkTriangles), mean likewise
  double draws = 0;          // draw calls per frame (one per visible run of a list's chunks), mean likewise
  // Per pass, from separate frames with a timestamp after each pass (those flush lavapipe between
  // passes, so their sum exceeds gpu_ms_median somewhat); empty without GPU timestamps.
  std::vector<PassMs> gpu_ms_per_pass;
  double covered_pixels = 0;  // mean over the path's coverage frames: output alpha > 0
  // Pixels this row's last layer shades, mean over the same frames: the covered pixels for 0 terms
  // (the diffuse pass), else the pixels term `terms` is drawn on (its segments' visible pixels).
  double layer_pixels = 0;
  double mpixel_terms_per_s = 0;  // covered_pixels × terms / frame time / 1e6 (0 for 0 terms)
  uint64_t gpu_bytes = 0;         // the scene's textures on the GPU, as uploaded
  uint64_t buffer_bytes = 0;      // the scene's storage buffers
  // Cost of this row's last layer: t(0) − t(baseline) for 0 terms, else t(k) − t(k − 1), medians.
  double layer_ms = NAN;
  // (layer_ms / (6 · layer_pixels)) / (diffuse layer_ms / covered pixels of the 0-term row):
  // a term's cost per texture fetch over the diffuse pass's (six fetches per pixel against one).
  double per_fetch_ratio = NAN;
  double psnr_db = NAN;  // pooled over every reference view's foreground; +inf when identical
  double ape = NAN;      // mean absolute 8-bit error over foreground R, G, B
};

struct BenchmarkReport {
  std::string device_name, device_driver, device_type;
  uint32_t width = 0, height = 0;
  std::string file;
  uint64_t file_bytes = 0;
  uint32_t term_count = 0;  // K of the file
  uint32_t frames = 0, warmup = 0;
  double baseline_ms = NAN;   // median clear + resolve frame (FrameSettings::draw_scene = false)
  double gpu_timeout_ms = 0;  // the fence timeout of each submission
  double fov_y_degrees = 0, elevation_degrees = 0;
  std::string up_axis = "+z";  // the orbit's axis ("+z", "-y", ...) and why it is that one
  std::string up_axis_source;
  uint32_t path_stops = 0;
  std::string orbit = "framed";      // --orbit: "framed" | "half-out" | "far"
  uint32_t pass_frames = 0;          // frames per row timed with a timestamp after every pass
  double orbit_distance = 0;         // eye to the orbit's centre, world units
  double orbit_coverage = 0;         // estimated mean fraction of the frame the object covers
  double orbit_sphere_fraction = 0;  // the bounding sphere's projected diameter / image height
  std::string reference;             // empty: no reference views
  uint32_t reference_views = 0;
  uint64_t reference_foreground_pixels = 0;
  uint64_t reference_pixels = 0;  // all pixels of all reference views
  // Views whose image has no alpha channel (JPEG, RGB or grey PNG) and no mask_path: every
  // pixel of theirs is foreground, background included.
  uint32_t reference_views_without_alpha = 0;
  std::vector<std::string> notes;  // skipped modes/formats and why
  std::vector<BenchmarkRow> rows;
  // False when a failure (a GPU timeout, a lost device) ended the run after some rows: `rows`
  // are those measured before it and `error` is the failure's message.
  bool complete = true;
  std::string error;
};

// Which pixels psnr_db and ape are pooled over: "all" when no reference pixel is background
// (references without alpha or mask, or an alpha that marks everything), else "foreground";
// "" without a reference.
const char* psnrPixels(const BenchmarkReport& report);

// Fills layer_ms and per_fetch_ratio of every row from the frame-time medians of the rows with
// the same mode and format and from report->baseline_ms.
void computeLayerCosts(BenchmarkReport* report);

// A fixed-width table with one line per row, then the notes and the per-fetch summary.
std::string formatTable(const BenchmarkReport& report);
// JSON text: top-level device {name, driver, type}, resolution {width, height}, file_bytes,
// complete (bool) and error (null when complete), rows [...] with the BenchmarkRow fields by name. JSON has no NaN or
// infinity: those values are null, and an infinite PSNR (identical foregrounds) is null with "psnr_infinite": true
// beside it.
std::string formatJson(const BenchmarkReport& report);
// CSV with a header line and the rows' fields; NaN is an empty field, infinity "inf". An
// incomplete report ends with one comment line "# incomplete: <error>" after the rows.
std::string formatCsv(const BenchmarkReport& report);

}  // namespace lfm::app
