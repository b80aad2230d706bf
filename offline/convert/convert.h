#pragma once
// lfmconvert's pipeline as a library: mesh + loaded photographs → renderable .lfm model, with a
// report of what each stage cost and what error it left (issue: converter core).

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "lfmformat/mesh_closure.h"
#include "lfmformat/model.h"
#include "lfmformat/status.h"
#include "offline/capture/capture_views.h"
#include "offline/capture/mesh.h"
#include "offline/compress/compress_maps.h"
#include "offline/convert/capture_sanity.h"
#include "offline/convert/stage_clock.h"
#include "offline/distribute/process_group.h"
#include "offline/fit/conversion_mesh.h"
#include "offline/fit/light_field.h"
#include "offline/fit/vertex_fit.h"
#include "offline/fit/view_interpolation.h"

namespace lfm {

// Fewest vertices, as a fraction, that some view must see for a conversion to be of any use: below
// it the mesh and the cameras cannot be in one frame, and the file would be black. Below the
// warning fraction the run goes on but says so. The capture sanity checks use the same two.
inline constexpr double kDefaultMinSeenFraction = 0.05;
inline constexpr double kWarnSeenFraction = 0.5;

// The most terms a vertex may get under --quality unless --terms says otherwise: a cap, not a
// count — the allocator gives each vertex only the terms the quality needs.
inline constexpr int kQualityMaxTerms = 8;
// When the terms cannot meet their share (the cap or the noise guard stops them), compression
// may still add this fraction of their error (0.5 dB more in all).
inline constexpr double kCompressionShareOfUnmetError = 0.122;
// Of the quality's error budget, the share the per-vertex term counts may spend; compression
// gets the rest.
inline constexpr double kTermShareOfBudget = 0.5;

// The fitting fields mirror VertexFitOptions (what convertCapture hands the per-vertex fit), and
// take their defaults from it so that each default is written once.
struct ConvertOptions {
  // Rate–distortion mode (quality_db > 0): the stored light field's PSNR against the resampled
  // one, in 8-bit sRGB units (squared linear errors weighted by the sRGB curve's slope at each
  // vertex's radiance), at least quality_db at the fewest bytes — term counts, codebooks and
  // texel formats all chosen by one allocation (max_error, the compression choice and the VQ
  // targets are then unused; min_term_gain still caps the terms a vertex may get). max_bytes:
  // the serialised model (without META) at most this; when both cannot hold, bytes win.
  // quality_db 0 and quality_auto false (the library's default; lfmconvert's is auto): the fixed
  // thresholds below.
  double quality_db = 0;
  bool quality_auto = false;  // the point of the capture's own curve (quality_auto.h); quality_db unused
  uint64_t max_bytes = 0;
  bool rateMode() const { return quality_db > 0 || quality_auto; }
  TermMethod method = VertexFitOptions{}.method;
  int max_terms = VertexFitOptions{}.max_terms;  // K: the most terms any vertex gets
  // A vertex gets the fewest terms (0 … K) whose RMS error over its light-field matrix (linear
  // radiance, all three channels) is at most max_error, and a term is added only while it
  // removes at least min_term_gain of the vertex's remaining error energy (a term that removes
  // less is fitting noise). max_error 0 and min_term_gain 0: every vertex gets K terms.
  double max_error = VertexFitOptions{}.max_error;
  double min_term_gain = VertexFitOptions{}.min_term_gain;
  int surface_resolution = 0;  // S; 0 = from the images' sampling rate (autoSurfaceResolution)
  int view_resolution = VertexFitOptions{}.view_resolution;  // N
  MapPrecision precision = VertexFitOptions{}.precision;
  unsigned threads = 0;  // 0 = all cores
  // An MPI job's ranks (offline/distribute/): each fits its share of the vertices, rank 0 gathers
  // them and does the rest alone. Null or one rank: this process does everything.
  ProcessGroup* processes = nullptr;
  uint64_t seed = VertexFitOptions{}.seed;
  bool baseline_svd = false;     // also time a randomised truncated SVD of every dense matrix
  bool compare_methods = false;  // also factorise with the other method, for its error curve only
  // Fewer vertices than this fraction seen by any view: InvalidData, nothing written (0 = never).
  double min_seen_fraction = kDefaultMinSeenFraction;
  // The memory the run may use; a run whose estimate (resource_estimate.h) is above it is refused
  // before the work. 0 = the machine's memory.
  uint64_t max_memory_bytes = 0;
  // Segmentation, VQ and BC1 (threads and seed are the converter's). BC1 needs even map
  // resolutions: an automatic S is rounded up to even when any configuration uses BC1.
  CompressionOptions compression;
  // progress(stage, done, total): called as work completes, from one thread at a time.
  std::function<void(const std::string&, size_t, size_t)> progress;
  // warning(text): something the user should know that does not stop the conversion (e.g. masked
  // NaN pixels, runConversion); called from the calling thread. May be empty.
  std::function<void(const std::string&)> warning;
};

struct ErrorPoint {
  int terms = 0;
  double rms = 0;      // linear radiance units
  double psnr_db = 0;  // 20·log10(1 / rms): peak 1 = the white of an 8-bit image
};

struct ConvertReport {
  std::vector<StageReport> stages;
  // Mesh preparation.
  uint32_t vertices = 0, triangles = 0, vertices_welded = 0, triangles_dropped = 0;
  MeshClosure closure;  // of the mesh as stored; its verdict is GEOM's closed_oriented flag
  int surface_resolution = 0;
  bool surface_resolution_auto = false;
  double median_projected_edge_px = 0;
  int view_resolution = 0;
  // Visibility.
  uint32_t views = 0;
  uint32_t vertices_without_views = 0;       // no usable view: no terms, diffuse filled from neighbours
  uint32_t vertices_filled = 0;              // of those, how many got their neighbours' colour
  uint32_t vertices_under_three_views = 0;   // 0, 1 or 2 usable views
  std::array<uint32_t, 4> view_set_kinds{};  // by ViewSetKind
  double mean_views_per_vertex = 0;
  CaptureSanity sanity;  // the capture sanity checks' figures and warnings
  CaptureLoadStats load;
  // Memory: the up-front estimate of the peak (resource_estimate.h) and the limit it was checked against.
  uint64_t estimated_peak_bytes = 0, memory_limit_bytes = 0;
  // Sizes, bytes, in the dissertation's convention of 3 bytes per RGB sample (§6.3).
  uint64_t input_image_bytes = 0;       // every pixel of every image
  uint64_t input_foreground_bytes = 0;  // foreground pixels only ("effective image size")
  uint64_t resampled_bytes = 0;         // each triangle's nodes × N² view directions
  uint64_t vertex_matrix_bytes = 0;     // Σ over vertices of M × N² (each node counted per corner)
  uint64_t map_bytes = 0;               // texels of every light-field map (diffuse, surface, view)
  // Errors over all vertex light-field matrices (Fig. 4.4): every vertex with k terms, k = 0 … K,
  // and with the per-vertex term counts chosen.
  std::vector<ErrorPoint> error_curve;
  std::vector<ErrorPoint> other_method_error_curve;  // with compare_methods: the other method's
  ErrorPoint selected;
  std::vector<uint32_t> term_histogram;  // vertices with 0 … K terms
  double factor_error_energy = 0;        // of the chosen term counts, over matrix_entries
  double matrix_entries = 0;
  // Rate–distortion mode: the target, the sRGB-weighted error budget and what the terms left.
  double quality_db = 0;     // the target, resolved when automatic
  bool quality_auto = false;
  double guard_psnr_db = 0;  // every vertex with all the terms the noise guard allows
  double auto_cost_per_db = 0;  // --quality auto: what one more dB costs at the chosen point, fraction of the bytes
  double auto_maps_seconds = 0;
  uint64_t max_bytes = 0;
  double weighted_budget = 0, weighted_factor_energy = 0;
  CompressionReport compression;
  // CPU seconds summed over threads (of rank 0 alone in a distributed run).
  double resample_cpu_seconds = 0, factor_cpu_seconds = 0, baseline_svd_cpu_seconds = 0;
  int ranks = 1;  // the processes that shared the fitting
};

// The stages options.progress will name, in order, for a progress printer's "[i/n]" (stages that
// run inside another, such as VQ inside each --quality auto allocation, are not in it).
std::vector<std::string> progressStages(const ConvertOptions& options);

// Builds the .lfm model (metadata_json left for the caller): mesh preparation, visibility,
// resampling and factorisation, maps, compression, each timed into report->stages (report may be
// null). Bad options are InvalidArgument; a mesh with no triangle left, InvalidData. On a rank
// other than 0 of options.processes the result is an empty model, returned once that rank's
// share of the fits has been handed to rank 0.
Result<LfmFile> convertCapture(const TriangleMesh& mesh, const std::vector<CaptureView>& views,
                               const ConvertOptions& options, ConvertReport* report);

}  // namespace lfm
