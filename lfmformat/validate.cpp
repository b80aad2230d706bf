#include "lfmformat/validate.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>

#include "lfmformat/layout.h"
#include "lfmformat/mesh_closure.h"

namespace lfm {
namespace {

// Names a place for an error: "SREF at offset 1234" or "SREF (in memory, byte 56)".
struct Place {
  const ChunkOffsets& offsets;
  std::string at(const char* chunk, uint64_t chunk_offset, uint64_t byte) const {
    if (offsets.from_file) return std::string(chunk) + " at offset " + std::to_string(chunk_offset + byte);
    return std::string(chunk) + " (in memory, byte " + std::to_string(byte) + ")";
  }
};

float dot(const Vec3& a, const Vec3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

Status validateGeometry(const Geometry& g, const Place& place) {
  const uint64_t base = place.offsets.geometry;
  if (g.positions.size() % 3 || g.indices.size() % 3)
    return invalidData(place.at("GEOM", base, 0) + ": positions and indices must come in threes");
  if (g.vertexCount() < 1 || g.vertexCount() > layout::kMaxVertices || g.triangleCount() < 1 ||
      g.triangleCount() > layout::kMaxTriangles)
    return invalidData(place.at("GEOM", base, 0) + ": vertex_count " + std::to_string(g.vertexCount()) +
                       " and triangle_count " + std::to_string(g.triangleCount()) + ", expected 1 … 2^26 each");
  if (g.position_quantization_bits > layout::kMaxQuantizationBits)
    return invalidData(place.at("GEOM", base, 12) + ": position_quantization_bits above " +
                       std::to_string(layout::kMaxQuantizationBits));
  for (size_t i = 0; i < g.positions.size(); ++i)
    if (!std::isfinite(g.positions[i]))
      return invalidData(place.at("GEOM", base, 0) + ": vertex " + std::to_string(i / 3) + " is not finite");
  for (size_t i = 0; i < g.indices.size(); ++i)
    if (g.indices[i] >= g.vertexCount())
      return invalidData(place.at("GEOM", base, 0) + ": triangle " + std::to_string(i / 3) + " index " +
                         std::to_string(g.indices[i]) + " is not below vertex_count " +
                         std::to_string(g.vertexCount()));
  // A flag that does not hold would make a renderer cull faces that are visible.
  if (g.closed_oriented) {
    const MeshClosure closure = analyseClosure(g);
    if (!closure.closed_oriented)
      return invalidData(place.at("GEOM", base, layout::kGeometryOffFlags) +
                         ": flags say closed_oriented, but the decoded mesh is not: " + closure.reason);
  }
  return Status::ok();
}

Status validateFrames(const LfmFile& f, const Place& place) {
  const uint64_t base = place.offsets.frames;
  if (f.frames.empty()) {
    if (!f.terms.empty()) return invalidData("FRAM: missing, but the file has terms whose view maps need frames");
    return Status::ok();
  }
  if (f.frames.size() != f.geometry.vertexCount())
    return invalidData(place.at("FRAM", base, 0) + ": vertex_count " + std::to_string(f.frames.size()) +
                       ", expected GEOM's " + std::to_string(f.geometry.vertexCount()));
  const float tol = layout::kFrameTolerance;
  for (size_t v = 0; v < f.frames.size(); ++v) {
    const VertexFrame& fr = f.frames[v];
    const Vec3* axes[3] = {&fr.tangent, &fr.bitangent, &fr.normal};
    bool ok = true;
    for (int i = 0; i < 3; ++i) ok = ok && std::fabs(dot(*axes[i], *axes[i]) - 1.0f) <= 2 * tol;
    ok = ok && std::fabs(dot(fr.tangent, fr.bitangent)) <= tol && std::fabs(dot(fr.tangent, fr.normal)) <= tol &&
         std::fabs(dot(fr.bitangent, fr.normal)) <= tol && dot(cross(fr.tangent, fr.bitangent), fr.normal) > 0;
    if (!ok)
      return invalidData(place.at("FRAM", base, layout::kTableHeaderSize + v * 36) + ": vertex " + std::to_string(v) +
                         ": frame is not a right-handed orthonormal basis (tolerance 1e-3)");
  }
  return Status::ok();
}

Status validateSegments(const LfmFile& f, const Place& place) {
  const uint64_t base = place.offsets.segments;
  const Geometry& g = f.geometry;
  // Bounds must contain the decoded vertices; Draco quantisation moves them by up to one step
  // (measured in geometry_codec_test), so the slack is one and a half.
  const float slack = std::max(positionExtent(g) * 1e-5f, positionTolerance(g));

  uint64_t next = 0;
  for (size_t s = 0; s < f.segments.size(); ++s) {
    const Segment& seg = f.segments[s];
    const std::string where = place.at("SEGM", base, layout::kTableHeaderSize + s * layout::kSegmentRecordSize) +
                              ": segment " + std::to_string(s);
    if (seg.first_triangle != next)
      return invalidData(where + ": first_triangle " + std::to_string(seg.first_triangle) + ", expected " +
                         std::to_string(next) + " (segments tile the triangles in order)");
    next = uint64_t(seg.first_triangle) + seg.triangle_count;
    if (seg.triangle_count == 0 || next > g.triangleCount())
      return invalidData(where + ": triangles " + std::to_string(seg.first_triangle) + " + " +
                         std::to_string(seg.triangle_count) + " run past triangle_count " +
                         std::to_string(g.triangleCount()));
    if (seg.term_count > f.terms.size())
      return invalidData(where + ": term_count " + std::to_string(seg.term_count) + " exceeds the file's " +
                         std::to_string(f.terms.size()) + " terms");
    const float smin[3] = {seg.bounds_min.x, seg.bounds_min.y, seg.bounds_min.z};
    const float smax[3] = {seg.bounds_max.x, seg.bounds_max.y, seg.bounds_max.z};
    for (int c = 0; c < 3; ++c)
      if (!std::isfinite(smin[c]) || !std::isfinite(smax[c]) || smin[c] > smax[c])
        return invalidData(where + ": bounds are not finite with min <= max");
    for (uint32_t t = seg.first_triangle; t < next; ++t) {
      for (uint32_t k = seg.term_count; k < f.terms.size(); ++k)
        for (uint32_t c = 0; c < 3; ++c)
          if (!f.surfaceRef(k, t, c).isNone())
            return invalidData(where + ": triangle " + std::to_string(t) + " has maps for term " +
                               std::to_string(k + 1) + " beyond the segment's term_count " +
                               std::to_string(seg.term_count));
      for (uint32_t c = 0; c < 3; ++c) {
        const float* p = &g.positions[size_t(g.indices[size_t(t) * 3 + c]) * 3];
        for (int a = 0; a < 3; ++a)
          if (p[a] < smin[a] - slack || p[a] > smax[a] + slack)
            return invalidData(where + ": bounds do not contain vertex " +
                               std::to_string(g.indices[size_t(t) * 3 + c]) + " of triangle " + std::to_string(t));
      }
    }
  }
  if (!f.segments.empty() && next != g.triangleCount())
    return invalidData(place.at("SEGM", base, 0) + ": segments cover " + std::to_string(next) + " of " +
                       std::to_string(g.triangleCount()) + " triangles");
  return Status::ok();
}

bool finiteScaleBias(const ScaleBias& sb) {
  for (int c = 0; c < 3; ++c)
    if (!std::isfinite(sb.scale[c]) || !std::isfinite(sb.bias[c])) return false;
  return true;
}

Status validateTerms(const LfmFile& f, const Place& place) {
  if (f.terms.size() > layout::kMaxTerms)
    return invalidData(place.at("TERM", place.offsets.terms, 0) + ": more than 64 terms");
  for (size_t k = 0; k < f.terms.size(); ++k) {
    const TermRecord& t = f.terms[k];
    const std::string where =
        place.at("TERM", place.offsets.terms, layout::kTableHeaderSize + k * layout::kTermRecordSize) + ": term " +
        std::to_string(k + 1);
    if (uint32_t(t.method) > 1 || uint32_t(t.view_parameterisation) > 1 || uint32_t(t.view_projection) > 2)
      return invalidData(where + ": method, view_parameterisation or view_projection out of range");
    if (t.view_resolution < 1 || t.view_resolution > layout::kMaxMapResolution || t.surface_resolution < 1 ||
        t.surface_resolution > layout::kMaxMapResolution)
      return invalidData(where + ": view_resolution and surface_resolution must be 1 … " +
                         std::to_string(layout::kMaxMapResolution));
    if (!finiteScaleBias(t.surface) || !finiteScaleBias(t.view))
      return invalidData(where + ": scale/bias must be finite");
  }
  return Status::ok();
}

bool isFiniteHalf(uint16_t h) { return (h & 0x7C00) != 0x7C00; }

Status validateAtlas(const Atlas& a, size_t index, const Place& place) {
  const uint64_t base = index < place.offsets.atlases.size() ? place.offsets.atlases[index] : 0;
  const std::string where = place.at("ATLS", base, 0) + ": atlas " + std::to_string(index);
  if (uint32_t(a.usage) > 2 || uint32_t(a.format) < 1 || uint32_t(a.format) > 3)
    return invalidData(where + ": usage or format out of range");
  if (a.width < 1 || a.height < 1 || a.width > layout::kMaxAtlasDimension || a.height > layout::kMaxAtlasDimension)
    return invalidData(where + ": size " + std::to_string(a.width) + "x" + std::to_string(a.height) +
                       ", expected 1 … 16384 each");
  if (a.tile_width < 1 || a.tile_height < 1 || a.tile_width > a.width || a.tile_height > a.height)
    return invalidData(where + ": tile size must be 1 … the atlas size");
  if (a.format == TexelFormat::Bc1Rgb && (a.width % 4 || a.height % 4 || a.tile_width % 4 || a.tile_height % 4))
    return invalidData(where + ": BC1 atlas and tile sizes must be multiples of 4");
  const uint64_t capacity = uint64_t(a.tileColumns()) * (a.height / a.tile_height);
  if (a.tile_count < 1 || a.tile_count > capacity)
    return invalidData(where + ": tile_count " + std::to_string(a.tile_count) + ", expected 1 … " +
                       std::to_string(capacity));
  if (2ull * a.gutter >= a.tile_width || 2ull * a.gutter >= a.tile_height)
    return invalidData(where + ": gutter " + std::to_string(a.gutter) + " leaves no texels inside a tile");
  if (a.texels.size() != texelBytes(a.format, a.width, a.height))
    return invalidData(where + ": " + std::to_string(a.texels.size()) + " texel bytes, expected " +
                       std::to_string(texelBytes(a.format, a.width, a.height)));
  if (!a.tile_scale_bias.empty() && a.tile_scale_bias.size() != a.tile_count)
    return invalidData(where + ": per-tile scale/bias count must be 0 or tile_count");
  for (const ScaleBias& sb : a.tile_scale_bias)
    if (!finiteScaleBias(sb)) return invalidData(where + ": per-tile scale/bias must be finite");
  if (a.format == TexelFormat::Rgba16f) {
    for (size_t i = 0; i + 1 < a.texels.size(); i += 2) {
      uint16_t h;
      std::memcpy(&h, &a.texels[i], 2);
      if (!isFiniteHalf(h))
        return invalidData(place.at("ATLS", base, layout::kAtlasHeaderSize + i) + ": atlas " + std::to_string(index) +
                           ": texel value is NaN or infinite");
    }
  }
  return Status::ok();
}

// One table of tile references: each entry is "none" or an existing tile of an atlas of usage.
Status validateRefs(const LfmFile& f, const std::vector<TileRef>& refs, uint64_t expected, AtlasUsage usage,
                    const char* chunk, uint64_t chunk_offset, const Place& place) {
  if (refs.size() != expected)
    return invalidData(place.at(chunk, chunk_offset, 0) + ": " + std::to_string(refs.size()) +
                       " references, expected " + std::to_string(expected));
  for (size_t i = 0; i < refs.size(); ++i) {
    const TileRef& r = refs[i];
    if (r.isNone() && r.tile == TileRef::kNone) continue;
    const std::string where = place.at(chunk, chunk_offset, layout::kTableHeaderSize + i * layout::kTileRefSize) +
                              ": reference " + std::to_string(i);
    if (r.atlas >= f.atlases.size())
      return invalidData(where + ": atlas " + std::to_string(r.atlas) + " is not below the atlas count " +
                         std::to_string(f.atlases.size()));
    const Atlas& a = f.atlases[r.atlas];
    if (a.usage != usage)
      return invalidData(where + ": atlas " + std::to_string(r.atlas) + " holds the wrong kind of map");
    if (r.tile >= a.tile_count)
      return invalidData(where + ": tile " + std::to_string(r.tile) + " is not below atlas " + std::to_string(r.atlas) +
                         "'s tile_count " + std::to_string(a.tile_count));
  }
  return Status::ok();
}

}  // namespace

Status validateModel(const LfmFile& f, const ChunkOffsets& offsets) {
  const Place place{offsets};
  LFM_RETURN_IF_ERROR(validateGeometry(f.geometry, place));
  LFM_RETURN_IF_ERROR(validateTerms(f, place));
  LFM_RETURN_IF_ERROR(validateFrames(f, place));
  for (size_t i = 0; i < f.atlases.size(); ++i) LFM_RETURN_IF_ERROR(validateAtlas(f.atlases[i], i, place));
  const uint64_t terms = f.terms.size(), triangles = f.geometry.triangleCount();
  if (!f.diffuse.empty())
    LFM_RETURN_IF_ERROR(validateRefs(f, f.diffuse, triangles, AtlasUsage::Diffuse, "DIFF", offsets.diffuse, place));
  LFM_RETURN_IF_ERROR(
      validateRefs(f, f.surface_refs, terms * triangles * 3, AtlasUsage::Surface, "SREF", offsets.surface_refs, place));
  LFM_RETURN_IF_ERROR(validateRefs(f, f.view_refs, terms * f.geometry.vertexCount(), AtlasUsage::View, "VREF",
                                   offsets.view_refs, place));
  return validateSegments(f, place);
}

}  // namespace lfm
