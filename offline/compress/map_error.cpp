#include "offline/compress/map_error.h"

#include <Eigen/Core>
#include <string>

#include "lfmformat/atlas_texels.h"
#include "lfmformat/validate.h"
#include "offline/capture/parallel_for.h"

namespace lfm {

namespace {

// Reads maps of one kind back into a pool, one map per distinct tile.
class PoolReader {
 public:
  PoolReader(const LfmFile& file, const std::vector<std::vector<float>>& decoded, bool triangular, int resolution)
      : file_(file), decoded_(decoded), triangular_(triangular), resolution_(resolution) {
    tile_ids_.resize(file.atlases.size());
  }

  // The pool id of ref's map (read on first use), or -1 for "no map".
  Result<int32_t> read(const TileRef& ref, const ScaleBias& fallback, std::vector<float>* pool) {
    if (ref.isNone()) return -1;
    std::vector<int32_t>& ids = tile_ids_[ref.atlas];
    const Atlas& atlas = file_.atlases[ref.atlas];
    if (ids.empty()) ids.assign(atlas.tile_count, -1);
    if (ids[ref.tile] >= 0) return ids[ref.tile];
    if (atlas.tile_width < uint32_t(resolution_) + 2 * atlas.gutter ||
        atlas.tile_height < uint32_t(resolution_) + 2 * atlas.gutter)
      return invalidData("readLightFieldMaps: atlas " + std::to_string(ref.atlas) +
                         " has tiles too small for maps of " + std::to_string(resolution_) + " texels");
    const ScaleBias& sb = tileScaleBias(atlas, ref.tile, fallback);
    const uint32_t columns = atlas.tileColumns();
    const uint32_t x0 = (ref.tile % columns) * atlas.tile_width + atlas.gutter;
    const uint32_t y0 = (ref.tile / columns) * atlas.tile_height + atlas.gutter;
    const std::vector<float>& rgb = decoded_[ref.atlas];
    ids[ref.tile] = int32_t(pool->size() / (valuesPerMap()));
    for (int j = 0; j < resolution_; ++j)
      for (int i = 0; i < resolution_; ++i) {
        if (triangular_ && i + j >= resolution_) continue;  // nodes only, in surfaceNodeIndex order
        const float* texel = &rgb[((size_t(y0) + size_t(j)) * atlas.width + x0 + size_t(i)) * 3];
        for (int c = 0; c < 3; ++c) pool->push_back(texel[c] * sb.scale[c] + sb.bias[c]);
      }
    return ids[ref.tile];
  }

 private:
  size_t valuesPerMap() const {
    return (triangular_ ? size_t(surfaceNodeCount(resolution_)) : size_t(resolution_) * resolution_) * 3;
  }

  const LfmFile& file_;
  const std::vector<std::vector<float>>& decoded_;
  bool triangular_;
  int resolution_;
  std::vector<std::vector<int32_t>> tile_ids_;
};

int diffuseResolution(const LfmFile& file) {
  if (!file.terms.empty()) return int(file.terms[0].surface_resolution);
  for (const TileRef& ref : file.diffuse)
    if (!ref.isNone()) return int(file.atlases[ref.atlas].tile_width - 2 * file.atlases[ref.atlas].gutter);
  return 2;
}

}  // namespace

Result<LightFieldMaps> readLightFieldMaps(const LfmFile& file) {
  LFM_RETURN_IF_ERROR(validateModel(file));
  std::vector<std::vector<float>> decoded;
  for (const Atlas& atlas : file.atlases) decoded.push_back(decodeAtlasRgb(atlas));
  LightFieldMaps maps;
  maps.term_count = int(file.terms.size());
  maps.method = file.terms.empty() ? TermMethod::Pca : file.terms[0].method;
  maps.surface_resolution = diffuseResolution(file);
  maps.view_resolution = file.terms.empty() ? 2 : int(file.terms[0].view_resolution);
  for (const TermRecord& term : file.terms)
    if (int(term.surface_resolution) != maps.surface_resolution || int(term.view_resolution) != maps.view_resolution)
      return Status(StatusCode::Unsupported, "readLightFieldMaps: terms with different map resolutions");
  const uint32_t triangles = file.geometry.triangleCount(), vertices = file.geometry.vertexCount();

  PoolReader diffuse(file, decoded, true, maps.surface_resolution);
  maps.diffuse_map.assign(triangles, -1);
  for (uint32_t t = 0; t < triangles && !file.diffuse.empty(); ++t) {
    LFM_ASSIGN_OR_RETURN(maps.diffuse_map[t], diffuse.read(file.diffuse[t], ScaleBias{}, &maps.diffuse));
  }
  PoolReader surface(file, decoded, true, maps.surface_resolution);
  PoolReader view(file, decoded, false, maps.view_resolution);
  maps.surface_map.resize(file.surface_refs.size());
  maps.view_map.resize(file.view_refs.size());
  for (uint32_t k = 0; k < file.terms.size(); ++k) {
    for (size_t i = 0; i < size_t(triangles) * 3; ++i) {
      const size_t at = size_t(k) * triangles * 3 + i;
      LFM_ASSIGN_OR_RETURN(maps.surface_map[at],
                           surface.read(file.surface_refs[at], file.terms[k].surface, &maps.surface_texels));
    }
    for (uint32_t v = 0; v < vertices; ++v) {
      const size_t at = size_t(k) * vertices + v;
      LFM_ASSIGN_OR_RETURN(maps.view_map[at], view.read(file.view_refs[at], file.terms[k].view, &maps.view_texels));
    }
  }
  return maps;
}

namespace {

// One vertex's ring corners: (triangle, corner) pairs whose corner is the vertex.
struct VertexCorners {
  std::vector<uint32_t> offsets;  // #V + 1
  std::vector<uint32_t> corners;  // triangle · 3 + corner
};

VertexCorners vertexCorners(const Geometry& geometry) {
  VertexCorners vc;
  vc.offsets.assign(geometry.vertexCount() + 1, 0);
  for (const uint32_t v : geometry.indices) ++vc.offsets[v + 1];
  for (size_t v = 0; v < geometry.vertexCount(); ++v) vc.offsets[v + 1] += vc.offsets[v];
  vc.corners.resize(geometry.indices.size());
  std::vector<uint32_t> next(vc.offsets.begin(), vc.offsets.end() - 1);
  for (uint32_t i = 0; i < geometry.indices.size(); ++i) vc.corners[next[geometry.indices[i]]++] = i;
  return vc;
}

// ‖Σ_k u_k v_kᵀ − Σ_k u'_k v'_kᵀ‖² for one vertex and channel, as ‖X Yᵀ‖² = trace(XᵀX · YᵀY)
// with X = [U − U', U'] and Y = [V, V − V'] (2K columns; X Yᵀ = U Vᵀ − U' V'ᵀ). Built from the
// differences, the form has no cancellation of large terms: equal maps give exactly 0.
double vertexTermEnergy(const Geometry& geometry, const LightFieldMaps& a, const LightFieldMaps& b,
                        const VertexCorners& vc, uint32_t vertex) {
  const int k_count = a.term_count;
  const int s_values = surfaceNodeCount(a.surface_resolution), n2 = a.view_resolution * a.view_resolution;
  const uint32_t triangles = geometry.triangleCount(), vertices = geometry.vertexCount();
  auto surface = [&](const LightFieldMaps& m, int k, uint32_t corner, int p, int c) {
    const int32_t id = m.surface_map[size_t(k) * triangles * 3 + corner];
    return id < 0 ? 0.0 : double(m.surface_texels[(size_t(id) * s_values + p) * 3 + c]);
  };
  auto view = [&](const LightFieldMaps& m, int k, int q, int c) {
    const int32_t id = m.view_map[size_t(k) * vertices + vertex];
    return id < 0 ? 0.0 : double(m.view_texels[(size_t(id) * n2 + q) * 3 + c]);
  };
  double energy = 0;
  Eigen::MatrixXd x(s_values, 2 * k_count), y(n2, 2 * k_count);
  for (int c = 0; c < 3; ++c) {
    Eigen::MatrixXd gram_x = Eigen::MatrixXd::Zero(2 * k_count, 2 * k_count);
    for (uint32_t i = vc.offsets[vertex]; i < vc.offsets[vertex + 1]; ++i) {
      const uint32_t corner = vc.corners[i];
      for (int k = 0; k < k_count; ++k)
        for (int p = 0; p < s_values; ++p) {
          const double ub = surface(b, k, corner, p, c);
          x(p, k) = surface(a, k, corner, p, c) - ub;
          x(p, k_count + k) = ub;
        }
      gram_x += x.transpose() * x;
    }
    for (int k = 0; k < k_count; ++k)
      for (int q = 0; q < n2; ++q) {
        const double va = view(a, k, q, c);
        y(q, k) = va;
        y(q, k_count + k) = va - view(b, k, q, c);
      }
    const Eigen::MatrixXd gram_y = y.transpose() * y;
    energy += gram_x.cwiseProduct(gram_y).sum();  // trace(G_x · G_y), both symmetric
  }
  return std::max(energy, 0.0);
}

const float* diffuseMap(const LightFieldMaps& m, uint32_t triangle, size_t values) {
  const int32_t id = m.diffuse_map.empty() ? int32_t(triangle) : m.diffuse_map[triangle];
  return id < 0 ? nullptr : &m.diffuse[size_t(id) * values];
}

}  // namespace

MapDifference compareMaps(const Geometry& geometry, const LightFieldMaps& a, const LightFieldMaps& b,
                          unsigned threads, const std::vector<double>* vertex_weight) {
  MapDifference d;
  const VertexCorners vc = vertexCorners(geometry);
  const uint32_t vertices = geometry.vertexCount(), triangles = geometry.triangleCount();
  const double n2 = double(a.view_resolution) * a.view_resolution;
  const size_t s_values = size_t(surfaceNodeCount(a.surface_resolution));
  std::vector<double> per_vertex(vertices, 0.0);
  if (a.term_count > 0)
    parallelFor(vertices, threads,
                [&](size_t v) { per_vertex[v] = vertexTermEnergy(geometry, a, b, vc, uint32_t(v)); });
  auto weight = [&](uint32_t v) { return vertex_weight ? (*vertex_weight)[v] : 1.0; };
  for (uint32_t v = 0; v < vertices; ++v) {
    d.term_energy += per_vertex[v];
    d.weighted_term_energy += per_vertex[v] * weight(v);
    d.entries += double(vc.offsets[v + 1] - vc.offsets[v]) * double(s_values) * n2 * 3;
  }
  for (uint32_t t = 0; t < triangles; ++t) {
    const float* da = diffuseMap(a, t, s_values * 3);
    const float* db = diffuseMap(b, t, s_values * 3);
    double sum = 0;
    for (size_t i = 0; i < s_values * 3; ++i) {
      const double diff = double(da ? da[i] : 0.0f) - double(db ? db[i] : 0.0f);
      sum += diff * diff;
    }
    d.diffuse_energy += sum * n2;
    const uint32_t* corner = &geometry.indices[size_t(t) * 3];
    d.weighted_diffuse_energy += sum * n2 * (weight(corner[0]) + weight(corner[1]) + weight(corner[2])) / 3.0;
  }
  return d;
}

}  // namespace lfm
