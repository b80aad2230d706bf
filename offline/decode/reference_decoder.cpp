#include "offline/decode/reference_decoder.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "lfmformat/atlas_texels.h"
#include "lfmformat/validate.h"
#include "lfmformat/view_mapping.h"

namespace lfm {

namespace {

// An atlas as float RGB texels (alpha is not part of the approximation).
struct DecodedAtlas {
  AtlasUsage usage = AtlasUsage::Surface;
  uint32_t width = 0, height = 0, tile_width = 0, tile_height = 0, columns = 0, gutter = 0;
  std::vector<float> rgb;                  // width × height × 3, rows top to bottom
  std::vector<ScaleBias> tile_scale_bias;  // empty: the caller's fallback applies

  const float* texel(int x, int y) const {  // clamp-to-edge over the whole atlas, as the sampler does
    x = std::clamp(x, 0, int(width) - 1);
    y = std::clamp(y, 0, int(height) - 1);
    return &rgb[(size_t(y) * width + size_t(x)) * 3];
  }

  // VK_FILTER_LINEAR at texel coordinates (x, y), texel centres at + 0.5.
  Rgb bilinear(float x, float y) const {
    const float xs = x - 0.5f, ys = y - 0.5f;
    const float x0 = std::floor(xs), y0 = std::floor(ys);
    const float fx = xs - x0, fy = ys - y0;
    const int i0 = int(x0), j0 = int(y0);
    const float *t00 = texel(i0, j0), *t10 = texel(i0 + 1, j0), *t01 = texel(i0, j0 + 1), *t11 = texel(i0 + 1, j0 + 1);
    Rgb out;
    for (int c = 0; c < 3; ++c) {
      const float top = t00[c] + fx * (t10[c] - t00[c]);
      const float bottom = t01[c] + fx * (t11[c] - t01[c]);
      out[c] = top + fy * (bottom - top);
    }
    return out;
  }

  // Filters the map of `tile` at map coordinates (u, v) in [0, resolution − 1] (node units) and
  // decodes it with the tile's scale/bias, or `fallback` when the atlas has none.
  Rgb sample(uint32_t tile, float u, float v, const ScaleBias& fallback) const {
    const float x = float((tile % columns) * tile_width + gutter) + 0.5f + u;
    const float y = float((tile / columns) * tile_height + gutter) + 0.5f + v;
    const ScaleBias& sb = tile_scale_bias.empty() ? fallback : tile_scale_bias[tile];
    Rgb value = bilinear(x, y);
    for (int c = 0; c < 3; ++c) value[c] = value[c] * sb.scale[c] + sb.bias[c];
    return value;
  }
};

DecodedAtlas decodeAtlas(const Atlas& atlas) {
  DecodedAtlas out;
  out.usage = atlas.usage;
  out.width = atlas.width;
  out.height = atlas.height;
  out.tile_width = atlas.tile_width;
  out.tile_height = atlas.tile_height;
  out.columns = atlas.tileColumns();
  out.gutter = atlas.gutter;
  out.tile_scale_bias = atlas.tile_scale_bias;
  out.rgb = decodeAtlasRgb(atlas);
  return out;
}

// Every tile a term's reference reaches must hold the term's map with its gutter, or lookups
// would read a neighbouring tile.
Status checkTileSizes(const LfmFile& file) {
  auto check = [&](const TileRef& ref, uint32_t resolution, const char* table) -> Status {
    if (ref.isNone()) return Status::ok();
    const Atlas& a = file.atlases[ref.atlas];
    const uint64_t needed = uint64_t(resolution) + 2ull * a.gutter;
    if (a.tile_width < needed || a.tile_height < needed)
      return invalidData(std::string("ReferenceDecoder: ") + table + " refers to atlas " + std::to_string(ref.atlas) +
                         " whose " + std::to_string(a.tile_width) + "x" + std::to_string(a.tile_height) +
                         " tiles cannot hold a map of resolution " + std::to_string(resolution) + " with gutter " +
                         std::to_string(a.gutter));
    return Status::ok();
  };
  const uint32_t triangles = file.geometry.triangleCount(), vertices = file.geometry.vertexCount();
  for (uint32_t k = 0; k < file.terms.size(); ++k) {
    for (uint32_t t = 0; t < triangles; ++t)
      for (uint32_t c = 0; c < 3; ++c)
        LFM_RETURN_IF_ERROR(check(file.surfaceRef(k, t, c), file.terms[k].surface_resolution, "SREF"));
    for (uint32_t v = 0; v < vertices; ++v)
      LFM_RETURN_IF_ERROR(check(file.viewRef(k, v), file.terms[k].view_resolution, "VREF"));
  }
  return Status::ok();
}

Vec3 vertexPosition(const Geometry& g, uint32_t vertex) {
  const float* p = &g.positions[size_t(vertex) * 3];
  return {p[0], p[1], p[2]};
}

float dot(const Vec3& a, const Vec3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }

// The direction a term's view maps are addressed by at a triangle vertex, from the unit direction
// to the eye there and the vertex's frame normal (docs/light-field-maps.md, "Reflected view
// maps"): the direction itself, or its mirror image 2 (n · d) n − d about the normal the point's
// interpolated normal equals at that vertex. Like the direction, it is projected into every corner's
// frame and interpolated, whatever side of that frame's horizon it falls on.
Vec3 viewMapDirection(ViewParameterisation parameterisation, const Vec3& to_eye, const Vec3& normal) {
  if (parameterisation != ViewParameterisation::ReflectedAboutNormal) return to_eye;
  const float twice = 2.0f * dot(normal, to_eye);
  return {twice * normal.x - to_eye.x, twice * normal.y - to_eye.y, twice * normal.z - to_eye.z};
}

}  // namespace

struct ReferenceDecoder::Impl {
  Geometry geometry;
  std::vector<VertexFrame> frames;
  std::vector<TermRecord> terms;
  std::vector<TileRef> diffuse, surface_refs, view_refs;
  std::vector<DecodedAtlas> atlases;
};

Result<ReferenceDecoder> ReferenceDecoder::create(const LfmFile& file) {
  LFM_RETURN_IF_ERROR(validateModel(file));
  // evaluateTerm looks view maps up in XY maps (§5.1), by the view or the reflected direction.
  LFM_RETURN_IF_ERROR(checkRenderableViewMapping(file));
  auto impl = std::make_shared<Impl>();
  for (size_t i = 0; i < file.atlases.size(); ++i) {
    impl->atlases.push_back(decodeAtlas(file.atlases[i]));
  }
  LFM_RETURN_IF_ERROR(checkTileSizes(file));
  impl->geometry = file.geometry;
  impl->frames = file.frames;
  impl->terms = file.terms;
  impl->diffuse = file.diffuse;
  impl->surface_refs = file.surface_refs;
  impl->view_refs = file.view_refs;
  ReferenceDecoder decoder;
  decoder.impl_ = std::move(impl);
  return decoder;
}

Rgb ReferenceDecoder::evaluate(uint32_t triangle, float b1, float b2, const Vec3& eye, uint32_t term_count) const {
  Rgb sum = evaluateDiffuse(triangle, b1, b2);
  const uint32_t terms = std::min(term_count, termCount());
  for (uint32_t k = 0; k < terms; ++k) {
    const Rgb term = evaluateTerm(triangle, b1, b2, eye, k);
    for (int c = 0; c < 3; ++c) sum[c] += term[c];
  }
  return sum;
}

Rgb ReferenceDecoder::evaluateDiffuse(uint32_t triangle, float b1, float b2) const {
  if (impl_->diffuse.empty()) return {0, 0, 0};
  const TileRef& ref = impl_->diffuse[triangle];
  if (ref.isNone()) return {0, 0, 0};
  const DecodedAtlas& atlas = impl_->atlases[ref.atlas];
  // The diffuse tile says its own resolution, so a file without terms still decodes.
  const float nodes_minus_one = float(atlas.tile_width - 2 * atlas.gutter) - 1.0f;
  return atlas.sample(ref.tile, b1 * nodes_minus_one, b2 * nodes_minus_one, ScaleBias{});
}

Rgb ReferenceDecoder::evaluateTerm(uint32_t triangle, float b1, float b2, const Vec3& eye, uint32_t term) const {
  Rgb sum{0, 0, 0};
  if (term >= termCount()) return sum;
  const Impl& d = *impl_;
  const TermRecord& record = d.terms[term];
  const uint32_t triangles = d.geometry.triangleCount(), vertices = d.geometry.vertexCount();
  const uint32_t* corner_vertex = &d.geometry.indices[size_t(triangle) * 3];
  const float b[3] = {1.0f - b1 - b2, b1, b2};

  // Step 1: the direction at each vertex, as TERM's view_parameterisation says
  // (viewMapDirection); the eye sitting on a vertex gives it the direction 0 (XY = 0) instead of
  // a NaN.
  Vec3 direction[3];
  for (int i = 0; i < 3; ++i) {
    const Vec3 p = vertexPosition(d.geometry, corner_vertex[i]);
    Vec3 e{eye.x - p.x, eye.y - p.y, eye.z - p.z};
    const float length = std::sqrt(dot(e, e));
    const Vec3 to_eye = length > 0 ? Vec3{e.x / length, e.y / length, e.z / length} : Vec3{};
    direction[i] = viewMapDirection(record.view_parameterisation, to_eye, d.frames[corner_vertex[i]].normal);
  }

  const float surface_scale = float(record.surface_resolution) - 1.0f;
  const float view_scale = (float(record.view_resolution) - 1.0f) * 0.5f;
  for (int j = 0; j < 3; ++j) {
    const TileRef& sref = d.surface_refs[(size_t(term) * triangles + triangle) * 3 + size_t(j)];
    const TileRef& vref = d.view_refs[size_t(term) * vertices + corner_vertex[j]];
    if (sref.isNone() || vref.isNone()) continue;
    // Step 2: corner j's XY point, interpolated from the three vertices' directions.
    const VertexFrame& frame = d.frames[corner_vertex[j]];
    float x = 0, y = 0;
    for (int i = 0; i < 3; ++i) {
      x += b[i] * dot(direction[i], frame.tangent);
      y += b[i] * dot(direction[i], frame.bitangent);
    }
    x = std::clamp(x, -1.0f, 1.0f);
    y = std::clamp(y, -1.0f, 1.0f);
    // Step 3.
    const Rgb s = d.atlases[sref.atlas].sample(sref.tile, b1 * surface_scale, b2 * surface_scale, record.surface);
    const Rgb v =
        d.atlases[vref.atlas].sample(vref.tile, (x + 1.0f) * view_scale, (y + 1.0f) * view_scale, record.view);
    for (int c = 0; c < 3; ++c) sum[c] += s[c] * v[c];
  }
  return sum;
}

uint32_t ReferenceDecoder::termCount() const { return uint32_t(impl_->terms.size()); }

const Geometry& ReferenceDecoder::geometry() const { return impl_->geometry; }

}  // namespace lfm
