#include "renderer/term_stats.h"

#include <algorithm>
#include <cmath>

#include "lfmformat/atlas_texels.h"

namespace lfm::renderer {

namespace {

// Per channel, the mean of the stored values and of their squares over one tile's map texels.
struct TileMoments {
  double mean[3] = {0, 0, 0};
  double mean_square[3] = {0, 0, 0};
};

std::vector<TileMoments> tileMoments(const Atlas& atlas) {
  std::vector<TileMoments> out(atlas.tile_count);
  const uint32_t columns = atlas.tileColumns();
  if (columns == 0 || atlas.tile_width <= 2 * atlas.gutter || atlas.tile_height <= 2 * atlas.gutter) return out;
  const std::vector<float> rgb = decodeAtlasRgb(atlas);
  for (uint32_t tile = 0; tile < atlas.tile_count; ++tile) {
    const uint32_t x0 = (tile % columns) * atlas.tile_width + atlas.gutter;
    const uint32_t y0 = (tile / columns) * atlas.tile_height + atlas.gutter;
    const uint32_t w = atlas.tile_width - 2 * atlas.gutter, h = atlas.tile_height - 2 * atlas.gutter;
    TileMoments& m = out[tile];
    for (uint32_t y = y0; y < std::min(y0 + h, atlas.height); ++y)
      for (uint32_t x = x0; x < std::min(x0 + w, atlas.width); ++x)
        for (int c = 0; c < 3; ++c) {
          const double v = rgb[(size_t(y) * atlas.width + x) * 3 + size_t(c)];
          m.mean[c] += v;
          m.mean_square[c] += v * v;
        }
    for (int c = 0; c < 3; ++c) m.mean[c] /= double(w) * h, m.mean_square[c] /= double(w) * h;
  }
  return out;
}

class MapSizes {
 public:
  explicit MapSizes(const LfmFile& file) : file_(file) {
    for (const Atlas& atlas : file.atlases) moments_.push_back(tileMoments(atlas));
  }
  // RMS over channels of the decoded map (0 for no map).
  double rms(const TileRef& ref, const ScaleBias& fallback) const {
    if (ref.isNone()) return 0;
    const TileMoments& m = moments_[ref.atlas][ref.tile];
    const ScaleBias& sb = scaleBias(ref, fallback);
    double sum = 0;
    for (int c = 0; c < 3; ++c) {
      const double s = sb.scale[c], b = sb.bias[c];  // E[(s x + b)²] = s² E[x²] + 2 s b E[x] + b²
      sum += s * s * m.mean_square[c] + 2 * s * b * m.mean[c] + b * b;
    }
    return std::sqrt(std::max(sum / 3, 0.0));
  }
  double mean(const TileRef& ref, const ScaleBias& fallback) const {
    if (ref.isNone()) return 0;
    const TileMoments& m = moments_[ref.atlas][ref.tile];
    const ScaleBias& sb = scaleBias(ref, fallback);
    double sum = 0;
    for (int c = 0; c < 3; ++c) sum += sb.scale[c] * m.mean[c] + sb.bias[c];
    return sum / 3;
  }

 private:
  const ScaleBias& scaleBias(const TileRef& ref, const ScaleBias& fallback) const {
    const Atlas& atlas = file_.atlases[ref.atlas];
    return atlas.tile_scale_bias.empty() ? fallback : atlas.tile_scale_bias[ref.tile];
  }
  const LfmFile& file_;
  std::vector<std::vector<TileMoments>> moments_;
};

double triangleArea(const Geometry& g, uint32_t t) {
  const float* p[3];
  for (int c = 0; c < 3; ++c) p[c] = &g.positions[size_t(g.indices[size_t(t) * 3 + size_t(c)]) * 3];
  const double e1[3] = {p[1][0] - p[0][0], p[1][1] - p[0][1], p[1][2] - p[0][2]};
  const double e2[3] = {p[2][0] - p[0][0], p[2][1] - p[0][1], p[2][2] - p[0][2]};
  const double n[3] = {e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]};
  return 0.5 * std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
}

}  // namespace

std::vector<SegmentTermStats> measureSegmentTermStats(const LfmFile& file, const SceneTables& tables) {
  const MapSizes sizes(file);
  const Geometry& g = file.geometry;
  std::vector<SegmentTermStats> out(tables.segments.size());
  for (size_t s = 0; s < tables.segments.size(); ++s) {
    const DrawSegment& seg = tables.segments[s];
    const uint32_t first = seg.first_triangle, end = seg.first_triangle + seg.triangle_count;
    // Area-weighted; a segment of degenerate triangles only weighs each triangle equally.
    double area_sum = 0;
    for (uint32_t t = first; t < end; ++t) area_sum += triangleArea(g, t);
    const bool by_area = area_sum > 0;
    std::vector<double> amplitude(tables.term_count, 0.0);
    double level = 0, weight_sum = 0;
    for (uint32_t t = first; t < end; ++t) {
      const double weight = by_area ? triangleArea(g, t) : 1.0;
      weight_sum += weight;
      if (!file.diffuse.empty()) level += weight * sizes.mean(file.diffuse[t], ScaleBias{});
      for (uint32_t k = 0; k < tables.term_count; ++k)
        for (uint32_t c = 0; c < 3; ++c) {
          const TileRef& view = file.viewRef(k, g.indices[size_t(t) * 3 + c]);
          amplitude[k] +=
              weight * sizes.rms(file.surfaceRef(k, t, c), file.terms[k].surface) * sizes.rms(view, file.terms[k].view);
        }
    }
    const double norm = weight_sum > 0 ? 1.0 / weight_sum : 0.0;
    out[s].diffuse_level = float(level * norm);
    for (double a : amplitude) out[s].amplitude.push_back(float(a * norm));
  }
  return out;
}

}  // namespace lfm::renderer
