#include "renderer/scene_tables.h"

#include <algorithm>
#include <cmath>
#include <span>
#include <string>

#include "lfmformat/validate.h"
#include "lfmformat/view_mapping.h"
#include "renderer/cull_clusters.h"
#include "renderer/term_stats.h"

namespace lfm::renderer {

namespace {

// The tile's node (0, 0) texel centre and its decoding: the atlas's per-tile scale/bias when it
// has them, else `fallback` (docs/light-field-maps.md; offline/reference_decoder.h).
gpu::GpuMapRef mapRef(const LfmFile& file, const TileRef& ref, float node_scale, const ScaleBias& fallback) {
  gpu::GpuMapRef out;
  if (ref.isNone()) {
    out.atlas = LFM_NO_ATLAS;
    return out;
  }
  const Atlas& atlas = file.atlases[ref.atlas];
  const uint32_t columns = atlas.tileColumns();
  out.origin.x = float((ref.tile % columns) * atlas.tile_width + atlas.gutter) + 0.5f;
  out.origin.y = float((ref.tile / columns) * atlas.tile_height + atlas.gutter) + 0.5f;
  out.atlas = ref.atlas;
  out.node_scale = node_scale;
  const ScaleBias& sb = atlas.tile_scale_bias.empty() ? fallback : atlas.tile_scale_bias[ref.tile];
  out.scale = {sb.scale[0], sb.scale[1], sb.scale[2], 1.0f};
  out.bias = {sb.bias[0], sb.bias[1], sb.bias[2], 0.0f};
  return out;
}

Status checkTile(const LfmFile& file, const TileRef& ref, uint32_t resolution, const char* table) {
  if (ref.isNone()) return Status::ok();
  const Atlas& a = file.atlases[ref.atlas];
  const uint64_t needed = uint64_t(resolution) + 2ull * a.gutter;
  if (a.tile_width >= needed && a.tile_height >= needed) return Status::ok();
  return {StatusCode::InvalidData, std::string(table) + " refers to atlas " + std::to_string(ref.atlas) +
                                       " whose tiles cannot hold a map of resolution " + std::to_string(resolution) +
                                       " with its gutter"};
}

void fillGeometry(const LfmFile& file, SceneTables* out) {
  const Geometry& g = file.geometry;
  out->closed_oriented = g.closed_oriented;
  out->vertices.resize(g.vertexCount());
  for (uint32_t v = 0; v < g.vertexCount(); ++v) {
    const float* p = &g.positions[size_t(v) * 3];
    const VertexFrame& f = file.frames[v];
    out->vertices[v] = {{p[0], p[1], p[2], 1.0f},
                        {f.tangent.x, f.tangent.y, f.tangent.z, 0.0f},
                        {f.bitangent.x, f.bitangent.y, f.bitangent.z, 0.0f}};
  }
  for (uint32_t v = 0; v < g.vertexCount(); ++v) {
    const float* p = &g.positions[size_t(v) * 3];
    if (v == 0) out->bounds_min = out->bounds_max = {p[0], p[1], p[2]};
    out->bounds_min = {std::min(out->bounds_min.x, p[0]), std::min(out->bounds_min.y, p[1]),
                       std::min(out->bounds_min.z, p[2])};
    out->bounds_max = {std::max(out->bounds_max.x, p[0]), std::max(out->bounds_max.y, p[1]),
                       std::max(out->bounds_max.z, p[2])};
  }
  out->triangles.resize(g.triangleCount());
  out->diffuse_refs.resize(g.triangleCount());
  for (uint32_t t = 0; t < g.triangleCount(); ++t) {
    out->triangles[t] = {g.indices[size_t(t) * 3], g.indices[size_t(t) * 3 + 1], g.indices[size_t(t) * 3 + 2], 0};
    const TileRef ref = file.diffuse.empty() ? TileRef{} : file.diffuse[t];
    // The diffuse tile says its own resolution (S = tile_width − 2g), as the reference decoder.
    const float nodes =
        ref.isNone() ? 0.0f : float(file.atlases[ref.atlas].tile_width - 2 * file.atlases[ref.atlas].gutter);
    out->diffuse_refs[t] = mapRef(file, ref, nodes - 1.0f, ScaleBias{});
  }
}

Status fillTerms(const LfmFile& file, SceneTables* out) {
  const uint32_t triangles = file.geometry.triangleCount(), vertices = file.geometry.vertexCount();
  out->term_count = uint32_t(file.terms.size());
  for (uint32_t k = 0; k < out->term_count; ++k) {
    const TermRecord& term = file.terms[k];
    if (term.view_parameterisation == ViewParameterisation::ReflectedAboutNormal) out->reflected_terms |= 1ull << k;
    const float surface_scale = float(term.surface_resolution) - 1.0f;
    const float view_scale = (float(term.view_resolution) - 1.0f) * 0.5f;
    for (uint32_t v = 0; v < vertices; ++v) {
      LFM_RETURN_IF_ERROR(checkTile(file, file.viewRef(k, v), term.view_resolution, "VREF"));
      out->view_refs.push_back(mapRef(file, file.viewRef(k, v), view_scale, term.view));
    }
    for (uint32_t t = 0; t < triangles; ++t)
      for (uint32_t c = 0; c < 3; ++c) {
        const TileRef& ref = file.surfaceRef(k, t, c);
        LFM_RETURN_IF_ERROR(checkTile(file, ref, term.surface_resolution, "SREF"));
        out->surface_refs.push_back(mapRef(file, ref, surface_scale, term.surface));
        if (!ref.isNone() && !file.viewRef(k, file.geometry.indices[size_t(t) * 3 + c]).isNone())
          out->triangles[t].term_count = k + 1;
      }
  }
  return Status::ok();
}

// The atlas pair of corner c of triangle t in term k; surface_atlas LFM_NO_ATLAS when either map
// is absent.
AtlasPair cornerPair(const SceneTables& tables, const LfmFile& file, uint32_t k, uint32_t t, uint32_t c) {
  const size_t triangles = tables.triangles.size(), vertices = tables.vertices.size();
  const gpu::GpuMapRef& sref = tables.surface_refs[(size_t(k) * triangles + t) * 3 + c];
  const gpu::GpuMapRef& vref = tables.view_refs[size_t(k) * vertices + file.geometry.indices[size_t(t) * 3 + c]];
  if (sref.atlas == LFM_NO_ATLAS || vref.atlas == LFM_NO_ATLAS) return {LFM_NO_ATLAS, LFM_NO_ATLAS};
  return {sref.atlas, vref.atlas};
}

void fillSegments(const LfmFile& file, SceneTables* out) {
  if (file.segments.empty()) {
    DrawSegment all;
    all.triangle_count = file.geometry.triangleCount();
    for (const gpu::GpuTriangle& t : out->triangles) all.term_count = std::max(all.term_count, t.term_count);
    const std::vector<float>& p = file.geometry.positions;
    if (!p.empty()) {
      all.bounds_min = all.bounds_max = {p[0], p[1], p[2]};
      for (size_t i = 0; i < p.size(); i += 3) {
        all.bounds_min = {std::min(all.bounds_min.x, p[i]), std::min(all.bounds_min.y, p[i + 1]),
                          std::min(all.bounds_min.z, p[i + 2])};
        all.bounds_max = {std::max(all.bounds_max.x, p[i]), std::max(all.bounds_max.y, p[i + 1]),
                          std::max(all.bounds_max.z, p[i + 2])};
      }
    }
    out->segments.push_back(all);
  } else {
    for (const Segment& s : file.segments)
      out->segments.push_back({s.first_triangle, s.triangle_count, s.term_count, s.bounds_min, s.bounds_max});
  }
  out->diffuse_atlases.resize(out->segments.size());
  for (size_t s = 0; s < out->segments.size(); ++s) {
    const DrawSegment& seg = out->segments[s];
    std::vector<uint32_t>& atlases = out->diffuse_atlases[s];
    for (uint32_t t = seg.first_triangle; t < seg.first_triangle + seg.triangle_count; ++t) {
      const uint32_t atlas = out->diffuse_refs[t].atlas;
      if (atlas != LFM_NO_ATLAS && std::find(atlases.begin(), atlases.end(), atlas) == atlases.end())
        atlases.push_back(atlas);
    }
  }
  out->atlas_pairs.assign(out->term_count, std::vector<std::vector<AtlasPair>>(out->segments.size()));
  for (uint32_t k = 0; k < out->term_count; ++k)
    for (size_t s = 0; s < out->segments.size(); ++s) {
      std::vector<AtlasPair>& pairs = out->atlas_pairs[k][s];
      const DrawSegment& seg = out->segments[s];
      for (uint32_t t = seg.first_triangle; t < seg.first_triangle + seg.triangle_count; ++t)
        for (uint32_t c = 0; c < 3; ++c) {
          const AtlasPair pair = cornerPair(*out, file, k, t, c);
          if (pair.surface_atlas == LFM_NO_ATLAS) continue;
          if (std::find(pairs.begin(), pairs.end(), pair) == pairs.end()) pairs.push_back(pair);
        }
    }
}

// Appends the triangles of `segment` that `covers` into draw_triangles and returns their range.
template <typename Covers>
DrawList appendList(const DrawSegment& segment, Covers covers, std::vector<uint32_t>* draw_triangles) {
  DrawList list{uint32_t(draw_triangles->size()), 0};
  for (uint32_t t = segment.first_triangle; t < segment.first_triangle + segment.triangle_count; ++t)
    if (covers(t)) draw_triangles->push_back(t);
  list.count = uint32_t(draw_triangles->size()) - list.first;
  return list;
}

void fillDrawLists(const LfmFile& file, SceneTables* out) {
  const size_t segments = out->segments.size();
  out->segment_lists.resize(segments);
  out->diffuse_lists.resize(segments);
  out->term_lists.assign(out->term_count, std::vector<std::vector<DrawList>>(segments));
  for (size_t s = 0; s < segments; ++s) {
    const DrawSegment& seg = out->segments[s];
    out->segment_lists[s] = appendList(
        seg, [](uint32_t) { return true; }, &out->draw_triangles);
    const std::vector<uint32_t>& atlases = out->diffuse_atlases[s];
    for (size_t i = 0; i < std::max<size_t>(atlases.size(), 1); ++i) {
      const uint32_t atlas = atlases.empty() ? LFM_NO_ATLAS : atlases[i];
      out->diffuse_lists[s].push_back(appendList(
          seg,
          [&](uint32_t t) {
            const uint32_t own = out->diffuse_refs[t].atlas;
            return own == atlas || (i == 0 && own == LFM_NO_ATLAS);
          },
          &out->draw_triangles));
    }
    for (uint32_t k = 0; k < out->term_count; ++k)
      for (const AtlasPair& pair : out->atlas_pairs[k][s])
        out->term_lists[k][s].push_back(appendList(
            seg,
            [&](uint32_t t) {
              for (uint32_t c = 0; c < 3; ++c)
                if (cornerPair(*out, file, k, t, c) == pair) return true;
              return false;
            },
            &out->draw_triangles));
  }
}

// Reorders every draw list as `order` says and cuts it into culling chunks (chunk_first).
// Clustered: the mesh's triangles are clustered once (clusterTriangles), every list is sorted by
// (cluster, id) and a chunk is a list's run within one cluster. Clustering each list on its own
// culls less (chess, half-out orbit, chunks of 256: 18 % of the drawn triangles against 23 %): a
// term or atlas-pair list holds a sparse subset spread over the object, whose own clusters of
// kCullChunkTriangles span more of it.
void fillChunks(const LfmFile& file, TriangleOrder order, SceneTables* out) {
  std::vector<DrawList> lists = out->segment_lists;
  for (const auto& segment : out->diffuse_lists) lists.insert(lists.end(), segment.begin(), segment.end());
  for (const auto& term : out->term_lists)
    for (const auto& segment : term) lists.insert(lists.end(), segment.begin(), segment.end());
  std::sort(lists.begin(), lists.end(), [](const DrawList& a, const DrawList& b) { return a.first < b.first; });
  std::vector<uint32_t> cluster_of(out->triangles.size(), 0);
  if (order == TriangleOrder::Clustered) {
    std::vector<uint32_t> all(out->triangles.size());
    for (uint32_t t = 0; t < all.size(); ++t) all[t] = t;
    const std::vector<uint32_t> starts =
        clusterTriangles(all, file.geometry.indices, file.geometry.positions, kCullChunkTriangles);
    for (size_t c = 0; c < starts.size(); ++c)
      for (size_t i = starts[c]; i < (c + 1 < starts.size() ? starts[c + 1] : all.size()); ++i)
        cluster_of[all[i]] = uint32_t(c);
  }
  out->chunk_first.clear();
  for (const DrawList& list : lists) {
    uint32_t* begin = out->draw_triangles.data() + list.first;
    std::sort(begin, begin + list.count, [&](uint32_t a, uint32_t b) {
      return cluster_of[a] < cluster_of[b] || (cluster_of[a] == cluster_of[b] && a < b);
    });
    // A new chunk where the cluster changes, and every kCullChunkTriangles (which only the
    // converter's order, all in "cluster" 0, reaches: a list holds a triangle once).
    for (uint32_t i = 0, in_chunk = 0; i < list.count; ++i, ++in_chunk) {
      if (i > 0 && cluster_of[begin[i]] == cluster_of[begin[i - 1]] && in_chunk < kCullChunkTriangles) continue;
      out->chunk_first.push_back(list.first + i);
      in_chunk = 0;
    }
  }
  out->chunk_first.push_back(uint32_t(out->draw_triangles.size()));
}

void fillChunkBounds(const LfmFile& file, SceneTables* out) {
  const std::vector<float>& p = file.geometry.positions;
  const size_t chunks = out->chunk_first.size() - 1;
  out->chunk_bounds_min.assign(chunks, Vec3{INFINITY, INFINITY, INFINITY});
  out->chunk_bounds_max.assign(chunks, Vec3{-INFINITY, -INFINITY, -INFINITY});
  for (size_t chunk = 0; chunk < chunks; ++chunk) {
    Vec3& lo = out->chunk_bounds_min[chunk];
    Vec3& hi = out->chunk_bounds_max[chunk];
    for (uint32_t i = out->chunk_first[chunk]; i < out->chunk_first[chunk + 1]; ++i)
      for (size_t c = 0; c < 3; ++c) {
        const float* v = &p[size_t(file.geometry.indices[size_t(out->draw_triangles[i]) * 3 + c]) * 3];
        lo = {std::min(lo.x, v[0]), std::min(lo.y, v[1]), std::min(lo.z, v[2])};
        hi = {std::max(hi.x, v[0]), std::max(hi.y, v[1]), std::max(hi.z, v[2])};
      }
  }
}

}  // namespace

std::vector<AtlasPair> boundAtlasPairs(const SceneTables& tables) {
  std::vector<AtlasPair> pairs;
  auto add = [&](AtlasPair pair) {
    if (std::find(pairs.begin(), pairs.end(), pair) == pairs.end()) pairs.push_back(pair);
  };
  for (const std::vector<uint32_t>& atlases : tables.diffuse_atlases) {
    if (atlases.empty()) add({LFM_NO_ATLAS, LFM_NO_ATLAS});
    for (uint32_t atlas : atlases) add({atlas, atlas});
  }
  for (const auto& term : tables.atlas_pairs)
    for (const auto& segment : term)
      for (const AtlasPair& pair : segment) add(pair);
  return pairs;
}

Result<SceneTables> buildSceneTables(const LfmFile& file, TriangleOrder order) {
  const Status valid = validateModel(file);
  if (!valid.isOk()) return valid;  // InvalidData, naming the field: the exit code of a bad file
  // The shaders look view maps up in XY maps (§5.1), by the view or the reflected direction.
  LFM_RETURN_IF_ERROR(checkRenderableViewMapping(file));
  if (file.frames.size() != file.geometry.vertexCount())
    return Status(StatusCode::InvalidData, "the file has no vertex frames (FRAM)");
  SceneTables out;
  fillGeometry(file, &out);
  LFM_RETURN_IF_ERROR(fillTerms(file, &out));
  if (out.reflected_terms != 0)  // the other files' shaders never read normals (SceneVariant::View)
    for (const VertexFrame& f : file.frames) out.normals.push_back({f.normal.x, f.normal.y, f.normal.z, 0.0f});
  fillSegments(file, &out);
  fillDrawLists(file, &out);
  fillChunks(file, order, &out);
  fillChunkBounds(file, &out);
  out.term_stats = measureSegmentTermStats(file, out);
  for (const Atlas& atlas : file.atlases)
    out.atlas_texel_size.push_back({1.0f / float(atlas.width), 1.0f / float(atlas.height)});
  return out;
}

}  // namespace lfm::renderer
