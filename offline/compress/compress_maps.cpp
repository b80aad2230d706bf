#include "offline/compress/compress_maps.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "lfmformat/writer.h"
#include "offline/capture/image_error.h"
#include "offline/compress/compress_steps.h"
#include "offline/compress/map_atlas.h"
#include "offline/compress/map_error.h"
#include "offline/compress/segment_maps.h"
#include "offline/compress/segmentation.h"
#include "offline/decode/reference_decoder.h"
#include "offline/decode/reference_render.h"

namespace lfm {

namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

// The largest tile a map of this resolution takes in any configuration (BC1 rounds up to whole
// blocks), so that the segment budget holds whichever is built.
uint32_t largestTile(int resolution) { return (uint32_t(resolution) + 2 + 3) / 4 * 4; }

// The configurations to build: the one asked for first, then (compare) the other three.
std::vector<CompressionConfig> configurations(const CompressionOptions& options) {
  std::vector<CompressionConfig> all;
  for (const bool vq : {false, true})
    for (const bool bc1 : {false, true}) {
      CompressionConfig c;
      c.vq = vq;
      c.bc1 = bc1;
      c.name = vq && bc1 ? "VQ+BC1" : vq ? "VQ" : bc1 ? "BC1" : "maps";
      all.push_back(c);
    }
  std::stable_partition(all.begin(), all.end(),
                        [&](const CompressionConfig& c) { return c.vq == options.vq && c.bc1 == options.bc1; });
  if (!options.compare) all.resize(1);
  return all;
}

// Every atlas to BC1 with per-tile scale/bias; records each atlas's PSNR against its input.
Status compressAtlases(LfmFile* file, const CompressionOptions& options, CompressionConfig* config) {
  std::vector<double> psnr;
  size_t done = 0;
  for (Atlas& atlas : file->atlases) {
    if (options.progress) options.progress("BC1", done++, file->atlases.size());
    Bc1AtlasStats stats;
    // Packed atlases decode with the TERM's identity scale/bias until they get their own.
    LFM_ASSIGN_OR_RETURN(atlas, compressAtlasBc1(atlas, ScaleBias{}, options.bc1_quality, options.threads, &stats));
    psnr.push_back(stats.psnr_db);
  }
  if (options.progress) options.progress("BC1", done, file->atlases.size());
  if (psnr.empty()) return Status::ok();
  std::sort(psnr.begin(), psnr.end());
  config->bc1_min_psnr_db = psnr.front();
  config->bc1_median_psnr_db = psnr[psnr.size() / 2];
  return Status::ok();
}

// The maps' own texels at 24-bit RGB, no gutters: how the dissertation sizes uncompressed maps.
uint64_t rgb8MapBytes(const LightFieldMaps& read_back) {
  return read_back.diffuse.size() + read_back.surface_texels.size() + read_back.view_texels.size();
}

}  // namespace

uint64_t storedAtlasBytes(const LfmFile& file) {
  uint64_t bytes = 0;
  for (const Atlas& a : file.atlases) bytes += a.texels.size() + 24 * a.tile_scale_bias.size();
  return bytes;
}

// Rendered error against the test views, all terms, pooled over their foreground pixels
// (offline/capture/image_error.h: the viewer's benchmark reports the same figure).
Status measureTestViews(const LfmFile& file, const std::vector<CaptureView>& views, CompressionConfig* config) {
  LFM_ASSIGN_OR_RETURN(ReferenceDecoder decoder, ReferenceDecoder::create(file));
  ImageErrorSums pooled;
  for (const CaptureView& view : views) {
    LFM_ASSIGN_OR_RETURN(Image image, renderReferenceView(decoder, view.camera, decoder.termCount()));
    LFM_ASSIGN_OR_RETURN(ImageErrorSums sums, foregroundError(image, view.image));
    pooled += sums;
  }
  config->test_psnr_db = views.empty() ? 0 : psnrDb(pooled);
  config->test_ape = views.empty() ? 0 : averagePixelError(pooled);
  return Status::ok();
}

Result<SegmentedMesh> segmentMeshUnlessItFits(const Geometry& geometry, const SegmentationOptions& options) {
  if (geometry.triangleCount() > options.max_triangles || geometry.vertexCount() > options.max_vertices)
    return segmentMesh(geometry, options);
  SegmentedMesh whole;
  whole.geometry = geometry;
  whole.source_triangle.resize(geometry.triangleCount());
  whole.source_vertex.resize(geometry.vertexCount());
  for (uint32_t t = 0; t < geometry.triangleCount(); ++t) whole.source_triangle[t] = t;
  for (uint32_t v = 0; v < geometry.vertexCount(); ++v) whole.source_vertex[v] = v;
  Segment segment;
  segment.triangle_count = geometry.triangleCount();
  whole.segments = {segment};  // bounds are filled in by the packer
  return whole;
}

SegmentBudget segmentBudget(uint32_t max_atlas_size, int surface_resolution, int view_resolution) {
  const uint64_t surface_columns = max_atlas_size / largestTile(surface_resolution);
  const uint64_t view_columns = max_atlas_size / largestTile(view_resolution);
  SegmentBudget budget;
  budget.max_triangles = uint32_t(std::clamp<uint64_t>(surface_columns * surface_columns / 3, 1, 1u << 26));
  budget.max_vertices = uint32_t(std::clamp<uint64_t>(view_columns * view_columns, 3, 1u << 26));
  return budget;
}

Result<LfmFile> compressLightFieldMaps(const Geometry& geometry, const std::vector<VertexFrame>& frames,
                                       const LightFieldMaps& maps, const CompressionOptions& options,
                                       CompressionReport* report) {
  CompressionReport local;
  CompressionReport& rep = report ? *report : local;
  const SegmentBudget budget = segmentBudget(options.max_atlas_size, maps.surface_resolution, maps.view_resolution);
  SegmentationOptions segmentation;
  segmentation.max_triangles = budget.max_triangles;
  segmentation.max_vertices = budget.max_vertices;
  LFM_ASSIGN_OR_RETURN(SegmentedMesh segmented, segmentMeshUnlessItFits(geometry, segmentation));
  rep.segments = uint32_t(segmented.segments.size());
  rep.vertices_after_segmentation = segmented.geometry.vertexCount();
  rep.max_triangles_per_segment = budget.max_triangles;
  rep.max_vertices_per_segment = budget.max_vertices;
  const std::vector<VertexFrame> segmented_frames = segmentFrames(frames, segmented);
  const uint32_t triangles = geometry.triangleCount(), vertices = geometry.vertexCount();
  // What every configuration's error is measured against: the maps as factorised.
  const LightFieldMaps reference = segmentMaps(maps, segmented, triangles, vertices);
  if (options.rate.energy_budget > 0)
    return compressToBudget(segmented, segmented_frames, geometry, maps, reference, options, &rep);

  std::vector<CompressionConfig> configs = configurations(options);
  std::vector<double> segmented_weight;
  if (options.rate.vertex_weight && options.rate.vertex_weight->size() == vertices)
    for (const uint32_t v : segmented.source_vertex) segmented_weight.push_back((*options.rate.vertex_weight)[v]);
  LightFieldMaps quantized;
  double vq_seconds = 0;
  if (std::any_of(configs.begin(), configs.end(), [](const CompressionConfig& c) { return c.vq; })) {
    const Clock::time_point start = Clock::now();
    MapVqOptions vq = options.vq_options;
    vq.threads = options.threads;
    if (options.progress) vq.progress = [&](size_t done, size_t total) { options.progress("VQ", done, total); };
    LFM_ASSIGN_OR_RETURN(LightFieldMaps q, quantizeMaps(maps, triangles, vertices, vq, &rep.vq));
    quantized = segmentMaps(q, segmented, triangles, vertices);
    vq_seconds = secondsSince(start);
  }

  LfmFile chosen;
  for (size_t i = 0; i < configs.size(); ++i) {
    CompressionConfig& config = configs[i];
    const Clock::time_point start = Clock::now();
    AtlasOptions atlas_options;
    atlas_options.max_atlas_size = options.max_atlas_size;
    atlas_options.tile_alignment = config.bc1 ? 4 : 1;
    atlas_options.segments = segmented.segments;
    atlas_options.atlases_per_segment = !config.vq;  // codebooks serve every segment
    LFM_ASSIGN_OR_RETURN(LfmFile file, packLightFieldMaps(segmented.geometry, segmented_frames,
                                                          config.vq ? quantized : reference, atlas_options));
    if (config.bc1) LFM_RETURN_IF_ERROR(compressAtlases(&file, options, &config));
    config.seconds = secondsSince(start) + (config.vq ? vq_seconds : 0);
    config.atlases = uint32_t(file.atlases.size());
    config.atlas_bytes = storedAtlasBytes(file);
    LFM_ASSIGN_OR_RETURN(LightFieldMaps read_back, readLightFieldMaps(file));
    config.map_texel_bytes = config.bc1 ? config.atlas_bytes : rgb8MapBytes(read_back);
    const MapDifference diff = compareMaps(segmented.geometry, reference, read_back, options.threads,
                                           segmented_weight.empty() ? nullptr : &segmented_weight);
    config.compression_energy = diff.term_energy + diff.diffuse_energy;
    if (!segmented_weight.empty() && options.rate.entries > 0) {
      const double total = options.rate.factor_energy + diff.weighted_term_energy + diff.weighted_diffuse_energy;
      config.srgb_psnr_db = total > 0 ? 10 * std::log10(options.rate.entries / total) : 200.0;
    }
    rep.entries = diff.entries;
    LFM_ASSIGN_OR_RETURN(std::vector<uint8_t> bytes, serializeLfm(file));
    config.file_bytes = bytes.size();
    if (options.test_views) LFM_RETURN_IF_ERROR(measureTestViews(file, *options.test_views, &config));
    if (i == 0) chosen = std::move(file);
  }
  rep.configs = std::move(configs);
  return chosen;
}

}  // namespace lfm
