// compressLightFieldMaps' rate–distortion mode (compress_maps.h, CompressionOptions::rate): one
// price — bytes per unit of weighted error — decides every group's codebook size, VQ or not,
// and BC1 or RGBA8; the price is searched for the fewest bytes within the error budget.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <deque>
#include <memory>
#include <optional>

#include "lfmformat/writer.h"
#include "offline/compress/compress_steps.h"
#include "offline/compress/map_atlas.h"
#include "offline/compress/map_error.h"
#include "offline/compress/rgba8_encode.h"
#include "offline/compress/segment_maps.h"

namespace lfm {

namespace {

constexpr int kMaxEvaluations = 6;    // allocations built per search (each a VQ, pack and BC1 run)
constexpr double kPriceStep = 8.0;    // the bracketing step before bisection, in price
constexpr double kCloseEnough = 0.8;  // an allocation using ≥ 80 % of the budget (≤ 1 dB of slack) ends it
constexpr double kBracketEnd = 1.5;   // … as does a bracket this narrow in price

struct Candidate {
  LfmFile file;
  RatePoint point;
  std::vector<GroupForm> forms;
  MapVqReport vq;
};

// Group index of every atlas: 0 diffuse, 2k − 1 surface k, 2k view k (k from 1), as the
// quantiser reports its groups; −1 for an atlas nothing references.
std::vector<int> atlasGroups(const LfmFile& file) {
  std::vector<int> group(file.atlases.size(), -1);
  for (const TileRef& r : file.diffuse)
    if (r.atlas != TileRef{}.atlas) group[r.atlas] = 0;
  const size_t triangles = file.geometry.triangleCount(), vertices = file.geometry.vertexCount();
  for (size_t k = 0; k < file.terms.size(); ++k) {
    for (size_t i = 0; i < triangles * 3; ++i) {
      const TileRef& r = file.surface_refs[k * triangles * 3 + i];
      if (r.atlas != TileRef{}.atlas) group[r.atlas] = int(2 * k + 1);
    }
    for (size_t v = 0; v < vertices; ++v) {
      const TileRef& r = file.view_refs[k * vertices + v];
      if (r.atlas != TileRef{}.atlas) group[r.atlas] = int(2 * k + 2);
    }
  }
  return group;
}

double sum(const std::vector<double>& values) {
  double total = 0;
  for (const double v : values) total += v;
  return total;
}

// An atlas's two candidate encodings, with the summed squared error each adds over its tiles.
struct EncodedAtlas {
  Atlas source, bc1, rgba8;
  double bc1_error = 0, rgba8_error = 0;
  size_t bytes() const { return source.texels.size() + bc1.texels.size() + rgba8.texels.size(); }
};

// Atlases encoded at earlier prices. The packer builds the same atlas again wherever a group's
// codebook is the same at two prices (a group unquantised at both, a reused VQ run), and
// encoding is what choosing the formats costs; the latest ones are kept, within kKeptBytes.
class AtlasEncodings {
 public:
  Result<std::shared_ptr<const EncodedAtlas>> encode(const Atlas& atlas, const CompressionOptions& options) {
    for (const std::shared_ptr<const EncodedAtlas>& e : kept_)
      if (e->source == atlas) return e;
    auto e = std::make_shared<EncodedAtlas>();
    e->source = atlas;
    LFM_ASSIGN_OR_RETURN(e->bc1, compressAtlasBc1(atlas, ScaleBias{}, options.bc1_quality, options.threads, nullptr));
    LFM_ASSIGN_OR_RETURN(e->rgba8, compressAtlasRgba8(atlas, ScaleBias{}));
    LFM_ASSIGN_OR_RETURN(std::vector<double> e_bc1, tileSquaredErrors(atlas, e->bc1, ScaleBias{}));
    LFM_ASSIGN_OR_RETURN(std::vector<double> e_rgba8, tileSquaredErrors(atlas, e->rgba8, ScaleBias{}));
    e->bc1_error = sum(e_bc1);
    e->rgba8_error = sum(e_rgba8);
    kept_.push_back(e);
    kept_bytes_ += e->bytes();
    while (kept_.size() > 1 && kept_bytes_ > kKeptBytes) {
      kept_bytes_ -= kept_.front()->bytes();
      kept_.pop_front();
    }
    return std::shared_ptr<const EncodedAtlas>(std::move(e));
  }

 private:
  static constexpr size_t kKeptBytes = size_t(256) << 20;
  std::deque<std::shared_ptr<const EncodedAtlas>> kept_;
  size_t kept_bytes_ = 0;
};

// Per group, BC1 or RGBA8 for all its atlases: BC1 when the error it adds over RGBA8 (the
// atlases' mean squared texel error × the group's weight per unit map error, × components per
// map) costs less than price × the bytes it saves.
Status chooseTexelFormats(LfmFile* file, const MapVqReport& vq, size_t surface_dim, size_t view_dim, double price,
                          const CompressionOptions& options, AtlasEncodings* encodings, std::vector<GroupForm>* forms) {
  const std::vector<int> group_of = atlasGroups(*file);
  const size_t groups = vq.groups.size();
  std::vector<double> bc1_error(groups, 0), rgba8_error(groups, 0), components(groups, 0);
  std::vector<uint64_t> bc1_bytes(groups, 0), rgba8_bytes(groups, 0);
  std::vector<std::shared_ptr<const EncodedAtlas>> encoded(file->atlases.size());
  for (size_t a = 0; a < file->atlases.size(); ++a) {
    const Atlas& atlas = file->atlases[a];
    LFM_ASSIGN_OR_RETURN(encoded[a], encodings->encode(atlas, options));
    const int g = group_of[a];
    if (g < 0 || size_t(g) >= groups) continue;
    const EncodedAtlas& e = *encoded[a];
    bc1_error[size_t(g)] += e.bc1_error;
    rgba8_error[size_t(g)] += e.rgba8_error;
    components[size_t(g)] += double(atlas.tile_count) * atlas.tile_width * atlas.tile_height * 3;
    bc1_bytes[size_t(g)] += e.bc1.texels.size() + 24 * e.bc1.tile_scale_bias.size();
    rgba8_bytes[size_t(g)] += e.rgba8.texels.size() + 24 * e.rgba8.tile_scale_bias.size();
  }
  std::vector<bool> use_bc1(groups, true);
  for (size_t g = 0; g < groups; ++g) {
    GroupForm& form = (*forms)[g];
    if (components[g] == 0) continue;
    const double dim = double(g == 0 || g % 2 == 1 ? surface_dim : view_dim);
    const double added = (bc1_error[g] - rgba8_error[g]) / components[g] * dim * vq.groups[g].weight_sum;
    const double saved = double(rgba8_bytes[g]) - double(bc1_bytes[g]);
    use_bc1[g] = added <= price * saved;
    char why[160];
    std::snprintf(why, sizeof why, "; %s: BC1 adds %.3g of error for %.0f bytes saved (price %.3g per byte)",
                  use_bc1[g] ? "BC1" : "RGBA8", added, saved, price);
    form.why += why;
    form.format = use_bc1[g] ? TexelFormat::Bc1Rgb : TexelFormat::Rgba8;
    form.atlas_bytes = use_bc1[g] ? bc1_bytes[g] : rgba8_bytes[g];
  }
  for (size_t a = 0; a < file->atlases.size(); ++a) {
    const int g = group_of[a];
    const bool b = g < 0 || size_t(g) >= groups || use_bc1[size_t(g)];
    file->atlases[a] = b ? encoded[a]->bc1 : encoded[a]->rgba8;
  }
  return Status::ok();
}

struct Inputs {
  const SegmentedMesh& segmented;
  const std::vector<VertexFrame>& frames;
  const Geometry& geometry;
  const LightFieldMaps& maps;
  const LightFieldMaps& reference;
  const CompressionOptions& options;
  std::vector<double> segmented_weight;  // per segmented vertex
  // Every evaluation quantises the same maps at another price: runs a later price would repeat
  // exactly are kept and reused (a capped diffuse group often is, at every low price).
  VqRunCache* vq_runs;
  AtlasEncodings* encodings;
};

Result<Candidate> evaluate(const Inputs& in, double price) {
  const CompressionOptions& options = in.options;
  Candidate c;
  c.point.price = price;
  MapVqOptions vq = options.vq_options;
  vq.price = price;
  vq.vertex_weight = options.rate.vertex_weight;
  vq.indices = &in.geometry.indices;
  vq.threads = options.threads;
  vq.run_cache = in.vq_runs;
  vq.texel_bytes = 0.5;  // what a code vector costs in BC1; RGBA8 groups pay more, decided below
  const uint32_t triangles = in.geometry.triangleCount(), vertices = in.geometry.vertexCount();
  LFM_ASSIGN_OR_RETURN(LightFieldMaps q, quantizeMaps(in.maps, triangles, vertices, vq, &c.vq));
  const LightFieldMaps quantized = segmentMaps(q, in.segmented, triangles, vertices);
  AtlasOptions atlas;
  atlas.max_atlas_size = options.max_atlas_size;
  atlas.tile_alignment = 4;  // BC1 blocks; RGBA8 atlases keep the same layout
  atlas.segments = in.segmented.segments;
  atlas.atlases_per_segment = false;
  LFM_ASSIGN_OR_RETURN(c.file, packLightFieldMaps(in.segmented.geometry, in.frames, quantized, atlas));
  for (const MapVqGroup& g : c.vq.groups) {
    GroupForm form;
    form.name = g.name;
    form.vq = g.quantized;
    form.codewords = g.codewords;
    form.maps = g.maps;
    form.why = g.choice;
    c.forms.push_back(form);
  }
  const size_t surface_dim = size_t(surfaceNodeCount(in.maps.surface_resolution)) * 3;
  const size_t view_dim = size_t(in.maps.view_resolution) * in.maps.view_resolution * 3;
  LFM_RETURN_IF_ERROR(chooseTexelFormats(&c.file, c.vq, surface_dim, view_dim, price, options, in.encodings, &c.forms));
  LFM_ASSIGN_OR_RETURN(LightFieldMaps read_back, readLightFieldMaps(c.file));
  const MapDifference diff =
      compareMaps(in.segmented.geometry, in.reference, read_back, options.threads, &in.segmented_weight);
  c.point.added_energy = diff.weighted_term_energy + diff.weighted_diffuse_energy;
  LFM_ASSIGN_OR_RETURN(std::vector<uint8_t> bytes, serializeLfm(c.file));
  c.point.file_bytes = bytes.size();
  const double total = options.rate.factor_energy + c.point.added_energy;
  c.point.psnr_db = total > 0 && options.rate.entries > 0 ? 10.0 * std::log10(options.rate.entries / total) : 200.0;
  c.point.meets_quality = c.point.added_energy <= options.rate.energy_budget;
  c.point.within_bytes = options.rate.max_bytes == 0 || c.point.file_bytes <= options.rate.max_bytes;
  return c;
}

// Which of two candidates to keep: within the byte limit first, then meeting the quality, then
// (both meeting it) fewer bytes, (neither) less error.
bool better(const RatePoint& a, const RatePoint& b) {
  if (a.within_bytes != b.within_bytes) return a.within_bytes;
  if (a.meets_quality != b.meets_quality) return a.meets_quality;
  if (a.meets_quality) return a.file_bytes < b.file_bytes;
  return a.added_energy < b.added_energy;
}

}  // namespace

Result<LfmFile> compressToBudget(const SegmentedMesh& segmented, const std::vector<VertexFrame>& segmented_frames,
                                 const Geometry& geometry, const LightFieldMaps& maps, const LightFieldMaps& reference,
                                 const CompressionOptions& options, CompressionReport* report) {
  if (!options.rate.vertex_weight || options.rate.vertex_weight->size() != geometry.vertexCount())
    return invalidArgument("compressLightFieldMaps: the rate target needs one weight per vertex");
  const auto start = std::chrono::steady_clock::now();
  VqRunCache vq_runs;
  AtlasEncodings encodings;
  Inputs in{segmented, segmented_frames, geometry, maps, reference, options, {}, &vq_runs, &encodings};
  for (const uint32_t v : segmented.source_vertex) in.segmented_weight.push_back((*options.rate.vertex_weight)[v]);

  // Error grows with the price and bytes fall. Below `lower` a price buys more bytes for nothing
  // the limits ask for (or misses the byte limit); above `upper` it misses the quality. Bracket
  // by steps of kPriceStep, then bisect geometrically.
  const double budget = options.rate.energy_budget;
  double price = options.rate.fixed_price > 0   ? options.rate.fixed_price
                 : options.rate.start_price > 0 ? options.rate.start_price
                                                : budget / 1e6;
  double lower = 0, upper = 0;
  std::optional<Candidate> best;
  // The byte limit is never exceeded: past kMaxEvaluations the search goes on raising the price
  // while no allocation fits it, up to kMaxEvaluations + kMaxByteSteps in all.
  constexpr int kMaxByteSteps = 12;
  for (int i = 0;; ++i) {
    const bool any_within = best && best->point.within_bytes;
    if (i >= kMaxEvaluations + (any_within ? 0 : kMaxByteSteps)) break;
    if (i >= kMaxEvaluations) price = std::max(price, lower) * kPriceStep;
    LFM_ASSIGN_OR_RETURN(Candidate c, evaluate(in, price));
    if (options.progress && options.rate.fixed_price <= 0)  // one allocation is a step of the caller's search
      options.progress("rate-distortion search", size_t(i + 1), size_t(std::max(i + 1, kMaxEvaluations)));
    const RatePoint point = c.point;
    report->rate_points.push_back(point);
    if (!best || better(point, best->point)) {
      best = std::move(c);
      report->chosen_point = int(report->rate_points.size()) - 1;
    }
    if (options.rate.fixed_price > 0) break;
    if (!point.within_bytes || point.meets_quality)
      lower = std::max(lower, price);
    else
      upper = upper > 0 ? std::min(upper, price) : price;
    const bool settled = best->point.within_bytes;
    if (point.within_bytes && point.meets_quality && point.added_energy >= kCloseEnough * budget) break;
    if (settled && lower > 0 && upper > 0 && upper / lower < kBracketEnd) break;
    // The same allocation twice: the price no longer changes anything (everything is as small,
    // or as exact, as it gets).
    if (report->rate_points.size() >= 2) {
      const RatePoint& before = report->rate_points[report->rate_points.size() - 2];
      if (settled && before.file_bytes == point.file_bytes && before.added_energy == point.added_energy) break;
    }
    price = lower > 0 && upper > 0 ? std::sqrt(lower * upper) : upper > 0 ? upper / kPriceStep : lower * kPriceStep;
  }
  if (!best->point.within_bytes)
    return invalidArgument("--max-bytes " + std::to_string(options.rate.max_bytes) +
                           " is below the smallest file this capture makes (" + std::to_string(best->point.file_bytes) +
                           " bytes without META, every map group at one code vector)");
  report->forms = best->forms;
  report->vq = best->vq;
  CompressionConfig config;
  config.name = "rate-distortion";
  config.vq = true;
  config.bc1 = true;
  config.atlases = uint32_t(best->file.atlases.size());
  config.atlas_bytes = storedAtlasBytes(best->file);
  config.map_texel_bytes = config.atlas_bytes;
  config.file_bytes = best->point.file_bytes;
  config.compression_energy = best->point.added_energy;
  config.srgb_psnr_db = best->point.psnr_db;
  config.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (options.test_views) LFM_RETURN_IF_ERROR(measureTestViews(best->file, *options.test_views, &config));
  report->configs = {config};
  return std::move(best->file);
}

}  // namespace lfm
