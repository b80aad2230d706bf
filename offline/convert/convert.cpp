#include "offline/convert/convert.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>

#include "lfmformat/layout.h"
#include "lfmformat/mesh_closure.h"
#include "offline/capture/parallel_for.h"
#include "offline/compress/compress_steps.h"
#include "offline/convert/capture_sanity.h"
#include "offline/convert/quality_auto.h"
#include "offline/convert/resource_estimate.h"
#include "offline/fit/map_assembly.h"
#include "offline/fit/surface_resolution.h"
#include "offline/fit/term_allocation.h"
#include "offline/fit/unseen_vertices.h"
#include "offline/fit/vertex_fit.h"
#include "offline/fit/vertex_fit_codec.h"
#include "offline/fit/visibility.h"

namespace lfm {
namespace {

Status validateOptions(const ConvertOptions& options, const std::vector<CaptureView>& views) {
  // The format's limit for both (TERM records); whether a tile fits an atlas is the atlas stage's.
  const int max_resolution = int(layout::kMaxMapResolution);
  if (options.max_terms < 0 || options.max_terms > 64) {
    return invalidArgument("terms must be 0 … 64, got " + std::to_string(options.max_terms));
  }
  if (options.view_resolution < 2 || options.view_resolution > max_resolution) {
    return invalidArgument("view resolution must be 2 … " + std::to_string(max_resolution) + ", got " +
                           std::to_string(options.view_resolution));
  }
  if (options.surface_resolution != 0 &&
      (options.surface_resolution < 2 || options.surface_resolution > max_resolution)) {
    return invalidArgument("surface resolution must be 2 … " + std::to_string(max_resolution) +
                           " (or 0 for automatic), got " + std::to_string(options.surface_resolution));
  }
  if (!(options.max_error >= 0) || !(options.min_term_gain >= 0) || !(options.min_term_gain < 1)) {
    return invalidArgument("max error must be ≥ 0 and min term gain in [0, 1)");
  }
  if (!(options.quality_db >= 0) || options.quality_db > 200) {
    return invalidArgument("quality must be 0 (thresholds) or a PSNR up to 200 dB");
  }
  if (!(options.min_seen_fraction >= 0 && options.min_seen_fraction <= 1)) {
    return invalidArgument("min seen fraction must be in [0, 1]");
  }
  if (views.empty()) return invalidArgument("the capture has no views");
  return Status::ok();
}

// The mesh after preparation and the input sizes, in the report.
void recordInputs(const ConversionMesh& mesh, const std::vector<CaptureView>& views, const ConvertOptions& options,
                  ConvertReport* rep) {
  rep->vertices = mesh.vertexCount();
  rep->triangles = mesh.triangleCount();
  rep->vertices_welded = mesh.vertices_welded;
  rep->triangles_dropped = mesh.triangles_dropped;
  rep->views = uint32_t(views.size());
  for (const CaptureView& view : views) {
    const uint64_t pixels = uint64_t(view.image.width) * view.image.height;
    rep->input_image_bytes += 3 * pixels;
    for (size_t p = 3; p < view.image.rgba.size(); p += 4)
      rep->input_foreground_bytes += 3 * (view.image.rgba[p] > 0.5f);
  }
  rep->view_resolution = options.view_resolution;
}

// Checks the mesh exactly as the file stores it (triangle order after segmentation, positions on
// the stored grid) and sets GEOM's closed_oriented flag from it, so that the validator's check of
// the decoded file reaches the same answer.
void recordClosure(LfmFile* file, ConvertReport* rep) {
  rep->closure = analyseClosure(file->geometry);
  file->geometry.closed_oriented = rep->closure.closed_oriented;
}

// S: the option, or automatic and rounded up to even when BC1 is used; BC1's evenness checked.
Result<int> resolveSurfaceResolution(const ConversionMesh& mesh, const std::vector<CaptureView>& views,
                                     const ConvertOptions& options, ConvertReport* rep) {
  int s = options.surface_resolution;
  rep->surface_resolution_auto = s == 0;
  double median = 0;
  const int automatic = autoSurfaceResolution(mesh, views, options.threads, &median);
  rep->median_projected_edge_px = median;
  if (s == 0) s = automatic;
  const bool uses_bc1 = options.compression.bc1 || options.compression.compare || options.rateMode();
  if (uses_bc1 && s % 2) {
    if (options.surface_resolution != 0)
      return invalidArgument("BC1 needs an even surface resolution (tiles of whole 4×4 blocks), got " +
                             std::to_string(s));
    ++s;
  }
  if (uses_bc1 && options.view_resolution % 2)
    return invalidArgument("BC1 needs an even view resolution (tiles of whole 4×4 blocks), got " +
                           std::to_string(options.view_resolution));
  rep->surface_resolution = s;
  return s;
}

VertexFitOptions vertexFitOptions(const ConvertOptions& options, int s) {
  VertexFitOptions fit;
  fit.method = options.method;
  fit.max_terms = options.max_terms;
  fit.max_error = options.max_error;
  fit.min_term_gain = options.min_term_gain;
  fit.surface_resolution = s;
  fit.view_resolution = options.view_resolution;
  fit.precision = options.precision;
  fit.threads = options.threads;
  fit.seed = options.seed;
  fit.baseline_svd = options.baseline_svd;
  fit.compare_methods = options.compare_methods;
  if (options.rateMode()) {  // every vertex keeps what the noise guard allows; allocateByRate cuts
    fit.max_error = 0;
    fit.keep_alternatives = true;
  }
  return fit;
}

ErrorPoint errorPoint(int terms, double energy, double entries) {
  ErrorPoint point;
  point.terms = terms;
  point.rms = entries > 0 ? std::sqrt(std::max(0.0, energy) / entries) : 0.0;
  point.psnr_db = point.rms > 0 ? 20.0 * std::log10(1.0 / point.rms) : INFINITY;
  return point;
}

// Statistics over vertices: view counts, term histogram, error curves (Fig. 4.4), sizes.
void summariseVertices(const ConversionMesh& mesh, const std::vector<VertexFit>& fits, const ConvertOptions& options,
                       int s, ConvertReport* rep) {
  const int grid = options.view_resolution * options.view_resolution;
  const uint32_t vertex_count = mesh.vertexCount();
  double total_views = 0;
  std::vector<double> energy(options.max_terms + 1, 0.0), other_energy(options.max_terms + 1, 0.0);
  double entries = 0, selected_energy = 0;
  rep->term_histogram.assign(options.max_terms + 1, 0);
  for (const VertexFit& r : fits) {
    total_views += double(r.view_count);
    if (r.view_count == 0) ++rep->vertices_without_views;
    if (r.view_count < 3) ++rep->vertices_under_three_views;
    ++rep->view_set_kinds[size_t(r.view_set)];
    if (!r.seen) continue;
    ++rep->term_histogram[r.terms];
    entries += r.entries;
    rep->vertex_matrix_bytes += uint64_t(3) * r.rows * grid;
    // NMF energies exist for every k too (one factorisation per k).
    for (int k = 0; k <= options.max_terms; ++k) energy[k] += r.energy[k];
    for (size_t k = 0; k < r.other_energy.size(); ++k) other_energy[k] += r.other_energy[k];
    selected_energy += r.energy[r.terms];
  }
  rep->mean_views_per_vertex = vertex_count ? total_views / vertex_count : 0;
  for (int k = 0; k <= options.max_terms; ++k) {
    rep->error_curve.push_back(errorPoint(k, energy[k], entries));
    if (options.compare_methods) rep->other_method_error_curve.push_back(errorPoint(k, other_energy[k], entries));
  }
  rep->selected = errorPoint(-1, selected_energy, entries);
  rep->factor_error_energy = selected_energy;
  rep->matrix_entries = entries;
  rep->resampled_bytes = uint64_t(3) * mesh.triangleCount() * surfaceNodeCount(s) * grid;
}

// Once S is known and before the long stages: the tiles fit an atlas and the run fits in memory.
Status checkResources(const ConversionMesh& mesh, const std::vector<CaptureView>& views, const ConvertOptions& options,
                      int s, ConvertReport* rep) {
  LFM_RETURN_IF_ERROR(checkTileSizes(options, s));
  ResourceInputs inputs{.vertices = mesh.vertexCount(), .triangles = mesh.triangleCount(), .surface_resolution = s};
  for (const CaptureView& view : views) inputs.image_pixels += uint64_t(view.image.width) * view.image.height;
  if (options.compression.test_views) {
    for (const CaptureView& view : *options.compression.test_views)
      inputs.image_pixels += uint64_t(view.image.width) * view.image.height;
  }
  const ResourceEstimate estimate = estimateConversion(inputs, options);
  rep->estimated_peak_bytes = estimate.peak;
  rep->memory_limit_bytes = memoryLimit(options);
  return checkMemory(estimate, rep->memory_limit_bytes, "at S = " + std::to_string(s) + ",");
}

constexpr double kReferenceBytes = 1.5;  // a table reference: a 12-bit index (compressed tables give back some)

// Per vertex, the triangles around it: what one of its terms costs in surface references.
std::vector<uint32_t> ringTriangleCounts(const ConversionMesh& mesh) {
  std::vector<uint32_t> ring(mesh.vertexCount());
  for (uint32_t v = 0; v < mesh.vertexCount(); ++v) ring[v] = mesh.ring_offsets[v + 1] - mesh.ring_offsets[v];
  return ring;
}

// Rate–distortion mode: the term counts that spend kTermShareOfBudget of the quality's error
// budget at the fewest table references, and the compression's target for the rest.
void allocateByRate(const ConversionMesh& mesh, const ConvertOptions& options, std::vector<VertexFit>* fits,
                    std::vector<double>* vertex_weight, CompressionOptions* compression, ConvertReport* rep) {
  double entries = 0, guard_energy = 0;
  for (const VertexFit& fit : *fits)
    if (fit.seen) {
      entries += fit.entries;
      guard_energy += fit.srgb_weight * fit.energy[size_t(fit.terms)];
    }
  rep->guard_psnr_db = guard_energy > 0 ? 10 * std::log10(entries / guard_energy) : 200.0;
  const double quality_db = options.quality_db;
  const double budget = entries * std::pow(10.0, -quality_db / 10.0);
  const std::vector<uint32_t> ring = ringTriangleCounts(mesh);
  const TermAllocation terms = allocateTerms(*fits, ring, kTermShareOfBudget * budget);
  for (uint32_t v = 0; v < fits->size(); ++v) truncateFit(&(*fits)[v], terms.terms[v], options.view_resolution);
  vertex_weight->resize(fits->size());
  for (uint32_t v = 0; v < fits->size(); ++v) (*vertex_weight)[v] = (*fits)[v].srgb_weight;
  rep->quality_db = quality_db;
  rep->max_bytes = options.max_bytes;
  rep->weighted_budget = budget;
  rep->weighted_factor_energy = terms.energy;
  // Compression gets what the terms left; when they could not meet their share (the quality is
  // out of reach), a small fraction of their error rather than a lossless file.
  compression->rate.energy_budget = terms.met ? budget - terms.energy : kCompressionShareOfUnmetError * terms.energy;
  compression->rate.max_bytes = options.max_bytes;
  compression->rate.vertex_weight = vertex_weight;
  compression->rate.factor_energy = terms.energy;
  compression->rate.entries = entries;
  // A table reference costs about 1.5 bytes (a 12-bit index): the terms' price in bytes starts
  // the compression's search where the equal-slope optimum would be.
  compression->rate.start_price = terms.price / kReferenceBytes;
}

// Threshold mode: the weights and the factorisation's weighted error, so that the report gives
// the --quality measure of each configuration too.
void recordSrgbMeasure(const std::vector<VertexFit>& fits, std::vector<double>* vertex_weight,
                       CompressionOptions* compression) {
  double entries = 0, energy = 0;
  vertex_weight->resize(fits.size());
  for (size_t v = 0; v < fits.size(); ++v) {
    const VertexFit& fit = fits[v];
    (*vertex_weight)[v] = fit.srgb_weight;
    if (!fit.seen) continue;
    entries += fit.entries;
    energy += fit.srgb_weight * fit.energy[size_t(fit.terms)];
  }
  compression->rate.vertex_weight = vertex_weight;
  compression->rate.factor_energy = energy;
  compression->rate.entries = entries;
}

// Stage 6: unseen vertices filled, then every vertex's factors gathered into map pools.
LightFieldMaps buildMaps(const ConversionMesh& mesh, std::vector<VertexFit> fits, const ConvertOptions& options, int s,
                         ConvertReport* rep) {
  rep->vertices_filled = fillUnseenVertices(mesh, s, &fits);
  const LightFieldMaps maps = assembleMaps(mesh, fits, {options.method, s, options.view_resolution, options.precision});
  rep->map_bytes =
      uint64_t(3) * (maps.diffuse.size() / 3 + maps.surface_texels.size() / 3 + maps.view_texels.size() / 3);
  return maps;
}

// --quality auto (quality_auto.h chooses the price): one allocation at price λ, weighted sRGB
// error energy per byte. Every term whose error removed per byte is at least λ is bought (a
// table reference costing kReferenceBytes), and every codebook and texel format trades at the
// same λ: one point of the capture's rate–distortion curve, where one more byte removes λ and
// so one more dB costs D / (10·log10(e)·λ) bytes.

struct PricedFile {
  std::vector<int> terms;
  double factor_energy = 0;
  CompressionReport compression;
  LfmFile file;
  AutoStep step;
};

// What every allocation of one set of fits shares.
struct PricingInputs {
  const ConversionMesh& mesh;
  const std::vector<VertexFit>& fits;
  std::vector<uint32_t> ring;
  std::vector<double> vertex_weight;
  double entries = 0;
  CompressionOptions compression;
};

PricingInputs pricingInputs(const ConversionMesh& mesh, const std::vector<VertexFit>& fits, CompressionOptions compression) {
  PricingInputs in{mesh, fits, ringTriangleCounts(mesh), std::vector<double>(fits.size()), 0, std::move(compression)};
  for (uint32_t v = 0; v < fits.size(); ++v) {
    in.vertex_weight[v] = fits[v].srgb_weight;
    if (fits[v].seen) in.entries += fits[v].entries;
  }
  in.compression.test_views = nullptr;  // the held-out figures are measured once, on the written file
  in.compression.rate.energy_budget = INFINITY;
  in.compression.rate.max_bytes = 0;  // quality_auto.h's searches hold --max-bytes
  return in;
}

// The first price to try: the price of the first term bought (the most weighted error a table
// reference removes, per byte). Above it the file keeps no term and a code vector must earn as
// much per byte: the small end of the curve, where allocations build in seconds. cost_per_db can
// cross the target more than once (a noisy capture's: cheap at the small end, dear in the middle,
// cheap again once every group is unquantised and the file is ~200× bigger, docs/lfmconvert.md
// "Quality"); the search comes down from here and so stops at the first crossing, the smallest
// file whose next dB is dear. 1 when no term removes anything.
double startPrice(const PricingInputs& in) {
  double none = 0, all = 0;  // weighted error with no terms and with every term the guard allows
  for (const VertexFit& fit : in.fits)
    if (fit.seen) {
      none += fit.srgb_weight * fit.energy.at(0);
      all += fit.srgb_weight * fit.energy.at(size_t(fit.terms));
    }
  if (!(none > all)) return 1.0;
  const TermAllocation first = allocateTerms(in.fits, in.ring, none - 1e-9 * (none - all));
  return first.price > 0 ? first.price / kReferenceBytes : 1.0;
}

Result<PricedFile> allocateAtPrice(const PricingInputs& in, const ConvertOptions& options, int s, double price,
                                   ConvertReport* rep, double* maps_seconds) {
  PricedFile out;
  const TermAllocation terms = allocateTermsAtPrice(in.fits, in.ring, price * kReferenceBytes);
  std::vector<VertexFit> truncated = in.fits;
  for (uint32_t v = 0; v < truncated.size(); ++v) truncateFit(&truncated[v], terms.terms[v], options.view_resolution);
  out.terms = terms.terms;
  out.factor_energy = terms.energy;
  StageClock clock;
  const LightFieldMaps maps = buildMaps(in.mesh, std::move(truncated), options, s, rep);
  *maps_seconds += clock.seconds();
  CompressionOptions compression = in.compression;
  compression.rate.vertex_weight = &in.vertex_weight;
  compression.rate.entries = in.entries;
  compression.rate.fixed_price = price;
  compression.rate.factor_energy = terms.energy;
  LFM_ASSIGN_OR_RETURN(out.file,
                       compressLightFieldMaps(in.mesh.geometry, in.mesh.frames, maps, compression, &out.compression));
  out.step = out.compression.rate_points.at(0);
  const double energy = terms.energy + out.step.added_energy;
  out.step.cost_per_db = energy / (10 * std::log10(std::exp(1.0)) * price * double(out.step.file_bytes));
  return out;
}

// The file at the price quality_auto.h's search chooses. The chosen point's terms are written
// back into fits, for the report's statistics.
Result<LfmFile> convertAuto(const ConversionMesh& mesh, std::vector<VertexFit>* fits, const ConvertOptions& options,
                            int s, const CompressionOptions& compression, ConvertReport* rep) {
  const PricingInputs in = pricingInputs(mesh, *fits, compression);
  double maps_seconds = 0;
  std::optional<PricedFile> last;
  size_t evaluations = 0;
  const AutoEvaluator evaluate = [&](double price) -> Result<AutoStep> {
    LFM_ASSIGN_OR_RETURN(last, allocateAtPrice(in, options, s, price, rep, &maps_seconds));
    ++evaluations;
    if (options.progress) {
      options.progress("quality auto: allocations", evaluations, std::max<size_t>(evaluations, kAutoEvaluations));
    }
    return last->step;
  };
  if (options.progress) options.progress("quality auto: allocations", 0, kAutoEvaluations);  // starts its clock
  StageClock clock;
  LFM_ASSIGN_OR_RETURN(AutoSearch search, searchCostPerDb(evaluate, startPrice(in), options.max_bytes));
  if (options.progress) options.progress("quality auto: allocations", evaluations, evaluations);  // the search ended
  const AutoStep& chosen = search.steps[search.chosen];
  if (!chosen.within_bytes)
    return invalidArgument("--max-bytes " + std::to_string(options.max_bytes) +
                           " is below the smallest file this capture makes (" + std::to_string(chosen.file_bytes) +
                           " bytes without META)");
  if (last->step.price != chosen.price) {  // the search ended elsewhere: the chosen allocation again (deterministic)
    LFM_RETURN_IF_ERROR(evaluate(chosen.price).status());
  }
  for (uint32_t v = 0; v < fits->size(); ++v) truncateFit(&(*fits)[v], last->terms[v], options.view_resolution);
  rep->compression = std::move(last->compression);
  rep->compression.rate_points = search.steps;
  rep->compression.chosen_point = int(search.chosen);
  rep->quality_db = last->step.psnr_db;
  rep->quality_auto = true;
  rep->max_bytes = options.max_bytes;
  rep->weighted_factor_energy = last->factor_energy;
  rep->auto_cost_per_db = last->step.cost_per_db;
  rep->auto_maps_seconds = maps_seconds;
  CompressionConfig& config = rep->compression.configs.at(0);
  config.seconds = clock.seconds() - maps_seconds;
  if (options.compression.test_views)
    LFM_RETURN_IF_ERROR(measureTestViews(last->file, *options.compression.test_views, &config));
  return std::move(last->file);
}

// The stages every rank runs at once share the machine's cores between its ranks (--threads 0);
// rank 0 runs the rest alone, on all of them.
unsigned threadsWhileRanksShare(const ConvertOptions& options) {
  if (options.threads != 0 || !options.processes || options.processes->localSize() < 2) return options.threads;
  return std::max(1u, resolveThreadCount(0) / unsigned(options.processes->localSize()));
}

// Rank 0 receives every other rank's share of the fits into its own vector; the others send theirs
// (rank 0's own share is already in place, so it sends nothing).
Status gatherFits(ProcessGroup* group, const VertexFitOptions& fit_options, std::vector<VertexFit>* fits) {
  const std::vector<uint8_t> mine =
      group->root() ? std::vector<uint8_t>{} : encodeVertexFits(*fits, fit_options.share, fit_options.shares);
  LFM_ASSIGN_OR_RETURN(std::vector<std::vector<uint8_t>> shares, group->gatherToRoot(mine));
  for (size_t rank = 1; rank < shares.size(); ++rank) {
    LFM_RETURN_IF_ERROR(decodeVertexFits(shares[rank], fits));
    std::vector<uint8_t>().swap(shares[rank]);  // a share's bytes go as soon as its fits are in place
  }
  return Status::ok();
}

}  // namespace

std::vector<std::string> progressStages(const ConvertOptions& options) {
  std::vector<std::string> stages = {"load images", "visibility", "resample and factorise"};
  if (options.quality_auto) {
    stages.push_back("quality auto: allocations");
  } else if (options.rateMode()) {
    stages.push_back("rate-distortion search");
  } else {
    if (options.compression.vq || options.compression.compare) stages.push_back("VQ");
    if (options.compression.bc1 || options.compression.compare) stages.push_back("BC1");
  }
  return stages;
}

Result<LfmFile> convertCapture(const TriangleMesh& input_mesh, const std::vector<CaptureView>& views,
                               const ConvertOptions& options, ConvertReport* report) {
  LFM_RETURN_IF_ERROR(validateOptions(options, views));
  ConvertReport local_report;
  ConvertReport& rep = report ? *report : local_report;
  auto progressOf = [&options](std::string stage) {
    return [&options, stage = std::move(stage)](size_t done, size_t total) {
      if (options.progress) options.progress(stage, done, total);
    };
  };

  StageClock clock;  // 1. Mesh preparation.
  const ConversionMesh mesh = prepareConversionMesh(input_mesh);
  if (mesh.triangleCount() == 0) return invalidData("the mesh has no triangle left after welding");
  recordInputs(mesh, views, options, &rep);
  LFM_ASSIGN_OR_RETURN(const int s, resolveSurfaceResolution(mesh, views, options, &rep));
  LFM_RETURN_IF_ERROR(checkResources(mesh, views, options, s, &rep));
  rep.stages.push_back(clock.lap("mesh preparation"));

  CompressionOptions compression = options.compression;
  compression.threads = options.threads;
  compression.vq_options.seed = options.seed;
  compression.progress = options.progress;

  VisibilityOptions visibility_options;  // 2. Visibility.
  visibility_options.surface_resolution = s;
  visibility_options.threads = threadsWhileRanksShare(options);
  LFM_ASSIGN_OR_RETURN(TriangleVisibility visibility,
                       computeTriangleVisibility(mesh, views, visibility_options, progressOf("visibility")));
  LFM_ASSIGN_OR_RETURN(rep.sanity, checkCaptureSanity({.mesh = &mesh,
                                                       .views = &views,
                                                       .visibility = &visibility,
                                                       .surface_resolution = s,
                                                       .median_projected_edge_px = rep.median_projected_edge_px,
                                                       .min_seen_fraction = options.min_seen_fraction}));
  if (options.warning) {
    for (const std::string& line : rep.sanity.warnings) options.warning(line);
  }
  rep.stages.push_back(clock.lap("visibility"));

  VertexFitCpu cpu;  // 3–5. Resampling and factorisation, vertex by vertex.
  VertexFitOptions fit_options = vertexFitOptions(options, s);
  ProcessGroup* const group = options.processes;
  if (group) {
    fit_options.share = uint32_t(group->rank());
    fit_options.shares = uint32_t(group->size());
    fit_options.threads = threadsWhileRanksShare(options);
    rep.ranks = group->size();
  }
  std::vector<VertexFit> fits =
      fitVertices(mesh, views, visibility, fit_options, progressOf("resample and factorise"), &cpu);
  if (group && group->size() > 1) {
    LFM_RETURN_IF_ERROR(gatherFits(group, fit_options, &fits));
    if (!group->root()) return LfmFile{};
  }
  rep.resample_cpu_seconds = cpu.resample_seconds;
  rep.factor_cpu_seconds = cpu.factor_seconds;
  rep.baseline_svd_cpu_seconds = cpu.baseline_svd_seconds;
  rep.stages.push_back(clock.lap("resample and factorise"));
  if (options.quality_auto) {  // 6–7 together: each allocation builds its own maps
    clock.restart();
    LFM_ASSIGN_OR_RETURN(LfmFile file, convertAuto(mesh, &fits, options, s, compression, &rep));
    const double seconds = clock.seconds();
    summariseVertices(mesh, fits, options, s, &rep);
    rep.stages.push_back({"maps", rep.auto_maps_seconds, peakRssBytes()});
    rep.stages.push_back({"compression", seconds - rep.auto_maps_seconds, peakRssBytes()});
    recordClosure(&file, &rep);
    return file;
  }
  std::vector<double> vertex_weight;
  if (options.rateMode()) {
    allocateByRate(mesh, options, &fits, &vertex_weight, &compression, &rep);
  } else {
    recordSrgbMeasure(fits, &vertex_weight, &compression);
  }
  summariseVertices(mesh, fits, options, s, &rep);

  clock.restart();  // 6. Maps (the per-vertex factors are freed once gathered).
  const LightFieldMaps maps = buildMaps(mesh, std::move(fits), options, s, &rep);
  rep.stages.push_back(clock.lap("maps"));

  // 7. Segmentation, VQ, BC1.
  LFM_ASSIGN_OR_RETURN(LfmFile file,
                       compressLightFieldMaps(mesh.geometry, mesh.frames, maps, compression, &rep.compression));
  rep.stages.push_back(clock.lap("compression"));
  recordClosure(&file, &rep);
  return file;
}

}  // namespace lfm
