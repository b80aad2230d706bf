#include "offline/compress/map_atlas.h"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "lfmformat/layout.h"
#include "lfmformat/validate.h"

namespace lfm {

namespace {

constexpr uint32_t kMaxAtlasSide = 16384;  // ATLS limit in docs/lfm-format.md
constexpr uint32_t kMaxTerms = 64;
constexpr float kHalfMax = 65504.0f;
constexpr uint16_t kHalfOne = 0x3C00;
constexpr uint32_t kBytesPerTexel = 8;  // RGBA16F

uint16_t halfBits(float value) {
  // Clamped first: a finite input must never become an infinity, which the format forbids.
  const Eigen::half h(std::clamp(value, -kHalfMax, kHalfMax));  // round to nearest even
  return Eigen::numext::bit_cast<uint16_t>(h);
}

void storeTexel(Atlas& atlas, uint32_t x, uint32_t y, const float* rgb) {
  uint8_t* out = &atlas.texels[(size_t(y) * atlas.width + x) * kBytesPerTexel];
  const uint16_t channels[4] = {halfBits(rgb[0]), halfBits(rgb[1]), halfBits(rgb[2]), kHalfOne};
  for (int c = 0; c < 4; ++c) {  // little-endian whatever the host is
    out[2 * c] = uint8_t(channels[c] & 0xFF);
    out[2 * c + 1] = uint8_t(channels[c] >> 8);
  }
}

// Where tiles go: every atlas of a kind holds up to `capacity` tiles, filled in order; the last
// one holds the rest and is shrunk to a square-ish grid around them.
struct TileGrid {
  uint32_t tile_size = 0;  // map resolution + 2 gutters
  uint32_t capacity = 0;   // tiles per full atlas
};

TileGrid tileGrid(uint32_t resolution, uint32_t gutter, uint32_t max_side) {
  TileGrid grid;
  grid.tile_size = resolution + 2 * gutter;
  const uint32_t columns = max_side / grid.tile_size;
  grid.capacity = columns * columns;
  return grid;
}

// Atlases for `tile_count` tiles, RGB 0 and alpha 1 everywhere (texels outside every tile too).
std::vector<Atlas> makeAtlases(AtlasUsage usage, uint32_t tile_count, const TileGrid& grid, uint32_t gutter) {
  std::vector<Atlas> atlases;
  for (uint32_t first = 0; first < tile_count; first += grid.capacity) {
    const uint32_t tiles = std::min(grid.capacity, tile_count - first);
    uint32_t columns = 1;
    while (columns * columns < tiles) ++columns;
    const uint32_t rows = (tiles + columns - 1) / columns;
    Atlas atlas;
    atlas.usage = usage;
    atlas.format = TexelFormat::Rgba16f;
    atlas.width = columns * grid.tile_size;
    atlas.height = rows * grid.tile_size;
    atlas.tile_width = atlas.tile_height = grid.tile_size;
    atlas.tile_count = tiles;
    atlas.gutter = gutter;
    atlas.texels.assign(texelBytes(atlas.format, atlas.width, atlas.height), 0);
    for (size_t i = 6; i < atlas.texels.size(); i += kBytesPerTexel) {  // alpha, little-endian
      atlas.texels[i] = uint8_t(kHalfOne & 0xFF);
      atlas.texels[i + 1] = uint8_t(kHalfOne >> 8);
    }
    atlases.push_back(std::move(atlas));
  }
  return atlases;
}

// Global tile number (over all atlases of one kind, starting at first_atlas) → reference.
TileRef tileRef(uint32_t first_atlas, const TileGrid& grid, uint32_t tile) {
  return {first_atlas + tile / grid.capacity, tile % grid.capacity};
}

// Writes a square of side×side RGB texels (row-major) into a tile and its gutter ring, which
// repeats the nearest texel of the square.
void writeTile(Atlas& atlas, uint32_t tile, uint32_t side, const std::vector<float>& square) {
  const uint32_t columns = atlas.tileColumns();
  const uint32_t x0 = (tile % columns) * atlas.tile_width, y0 = (tile / columns) * atlas.tile_height;
  const int g = int(atlas.gutter);
  for (int y = -g; y < int(side) + g; ++y)
    for (int x = -g; x < int(side) + g; ++x) {
      const int sx = std::clamp(x, 0, int(side) - 1), sy = std::clamp(y, 0, int(side) - 1);
      storeTexel(atlas, uint32_t(int(x0) + g + x), uint32_t(int(y0) + g + y), &square[(size_t(sy) * side + sx) * 3]);
    }
}

// The S×S square of a surface map: nodes, the beyond-hypotenuse extrapolation, zeros elsewhere.
std::vector<float> surfaceSquare(const float* nodes, int s) {
  std::vector<float> square(size_t(s) * s * 3, 0.0f);
  auto at = [&](int i, int j) { return &square[(size_t(j) * s + i) * 3]; };
  for (int j = 0; j < s; ++j)
    for (int i = 0; i + j < s; ++i) std::copy_n(&nodes[size_t(surfaceNodeIndex(i, j, s)) * 3], 3, at(i, j));
  for (int i = 1; i < s; ++i) {
    const int j = s - i;
    for (int c = 0; c < 3; ++c) at(i, j)[c] = at(i, j - 1)[c] + at(i - 1, j)[c] - at(i - 1, j - 1)[c];
  }
  return square;
}

constexpr uint32_t kNoGutter = 0xFFFFFFFFu;

// The smallest gutter ≥ options.gutter that makes resolution + 2 · gutter a multiple of the
// alignment (BC1: tiles must cover whole 4×4 blocks so that no block mixes two tiles).
uint32_t alignedGutter(uint32_t resolution, const AtlasOptions& options) {
  for (uint32_t g = options.gutter; g < options.gutter + options.tile_alignment; ++g)
    if ((resolution + 2 * g) % options.tile_alignment == 0) return g;
  return kNoGutter;
}

// Segments must tile the triangle list in order; per-segment atlases also need every vertex in
// one segment only (VREF holds one reference per vertex).
Status checkSegments(const Geometry& geometry, const std::vector<Segment>& segments, bool per_segment) {
  const std::string where = "packLightFieldMaps: segments: ";
  uint32_t next = 0;
  for (size_t i = 0; i < segments.size(); ++i) {
    if (segments[i].first_triangle != next || segments[i].triangle_count == 0)
      return invalidArgument(where + "segment " + std::to_string(i) + " starts at " +
                             std::to_string(segments[i].first_triangle) + " with " +
                             std::to_string(segments[i].triangle_count) + " triangles, expected to start at " +
                             std::to_string(next) + " with at least one");
    next += segments[i].triangle_count;
  }
  if (!segments.empty() && next != geometry.triangleCount())
    return invalidArgument(where + "they cover " + std::to_string(next) + " triangles, expected " +
                           std::to_string(geometry.triangleCount()));
  if (!per_segment) return Status::ok();
  std::vector<uint32_t> owner(geometry.vertexCount(), kNoGutter);
  for (uint32_t i = 0; i < segments.size(); ++i)
    for (uint32_t t = segments[i].first_triangle; t < segments[i].first_triangle + segments[i].triangle_count; ++t)
      for (int c = 0; c < 3; ++c) {
        uint32_t& o = owner[geometry.indices[size_t(t) * 3 + size_t(c)]];
        if (o != kNoGutter && o != i)
          return invalidArgument(where + "vertex " + std::to_string(geometry.indices[size_t(t) * 3 + size_t(c)]) +
                                 " is used by segments " + std::to_string(o) + " and " + std::to_string(i) +
                                 "; per-segment atlases need border vertices duplicated (segmentMesh)");
        o = i;
      }
  return Status::ok();
}

Status checkFinite(const std::vector<float>& values, const char* what) {
  for (size_t i = 0; i < values.size(); ++i)
    if (!std::isfinite(values[i]))
      return invalidArgument(std::string("packLightFieldMaps: ") + what + " value " + std::to_string(i) +
                             " is not finite");
  return Status::ok();
}

Status checkIds(const std::vector<int32_t>& ids, size_t pool_maps, const char* what) {
  for (size_t i = 0; i < ids.size(); ++i)
    if (ids[i] < -1 || (ids[i] >= 0 && size_t(ids[i]) >= pool_maps))
      return invalidArgument(std::string("packLightFieldMaps: ") + what + " entry " + std::to_string(i) + " is " +
                             std::to_string(ids[i]) + ", expected -1 … " + std::to_string(int64_t(pool_maps) - 1));
  return Status::ok();
}

Status checkInputs(const Geometry& geometry, const std::vector<VertexFrame>& frames, const LightFieldMaps& maps,
                   const AtlasOptions& options) {
  const std::string where = "packLightFieldMaps: ";
  if (geometry.positions.size() % 3 || geometry.indices.size() % 3 || geometry.vertexCount() == 0 ||
      geometry.triangleCount() == 0)
    return invalidArgument(where + "geometry needs whole vertices and triangles, at least one of each");
  const uint32_t vertices = geometry.vertexCount(), triangles = geometry.triangleCount();
  for (size_t i = 0; i < geometry.indices.size(); ++i)
    if (geometry.indices[i] >= vertices)
      return invalidArgument(where + "triangle " + std::to_string(i / 3) + " index " +
                             std::to_string(geometry.indices[i]) + " is not below vertex_count " +
                             std::to_string(vertices));
  if (frames.size() != vertices)
    return invalidArgument(where + std::to_string(frames.size()) + " vertex frames, expected one per vertex (" +
                           std::to_string(vertices) + ")");
  const int s = maps.surface_resolution, n = maps.view_resolution, k = maps.term_count;
  const int max_resolution = int(layout::kMaxMapResolution);
  if (s < 2 || s > max_resolution)
    return invalidArgument(where + "surface_resolution " + std::to_string(s) + ", expected 2 … " +
                           std::to_string(max_resolution));
  if (n < 2 || n > max_resolution)
    return invalidArgument(where + "view_resolution " + std::to_string(n) + ", expected 2 … " +
                           std::to_string(max_resolution));
  if (k < 0 || k > int(kMaxTerms))
    return invalidArgument(where + "term_count " + std::to_string(k) + ", expected 0 … 64");
  const size_t surface_values = size_t(surfaceNodeCount(s)) * 3, view_values = size_t(n) * n * 3;
  if (maps.diffuse_map.empty() && maps.diffuse.size() != triangles * surface_values)
    return invalidArgument(where + "diffuse has " + std::to_string(maps.diffuse.size()) + " values, expected " +
                           std::to_string(triangles * surface_values) + " (triangles × surface nodes × RGB)");
  if (!maps.diffuse_map.empty() && maps.diffuse_map.size() != triangles)
    return invalidArgument(where + "diffuse_map has " + std::to_string(maps.diffuse_map.size()) +
                           " entries, expected 0 or one per triangle (" + std::to_string(triangles) + ")");
  if (maps.diffuse.size() % surface_values)
    return invalidArgument(where + "diffuse has " + std::to_string(maps.diffuse.size()) +
                           " values, not a multiple of surface nodes × RGB (" + std::to_string(surface_values) + ")");
  if (maps.surface_map.size() != size_t(k) * triangles * 3)
    return invalidArgument(where + "surface_map has " + std::to_string(maps.surface_map.size()) +
                           " entries, expected " + std::to_string(size_t(k) * triangles * 3) +
                           " (terms × triangles × 3 corners)");
  if (maps.view_map.size() != size_t(k) * vertices)
    return invalidArgument(where + "view_map has " + std::to_string(maps.view_map.size()) + " entries, expected " +
                           std::to_string(size_t(k) * vertices) + " (terms × vertices)");
  if (maps.surface_texels.size() % surface_values)
    return invalidArgument(where + "surface_texels has " + std::to_string(maps.surface_texels.size()) +
                           " values, not a multiple of surface nodes × RGB (" + std::to_string(surface_values) + ")");
  if (maps.view_texels.size() % view_values)
    return invalidArgument(where + "view_texels has " + std::to_string(maps.view_texels.size()) +
                           " values, not a multiple of N × N × RGB (" + std::to_string(view_values) + ")");
  LFM_RETURN_IF_ERROR(checkIds(maps.diffuse_map, maps.diffuse.size() / surface_values, "diffuse_map"));
  LFM_RETURN_IF_ERROR(checkIds(maps.surface_map, maps.surface_texels.size() / surface_values, "surface_map"));
  LFM_RETURN_IF_ERROR(checkIds(maps.view_map, maps.view_texels.size() / view_values, "view_map"));
  LFM_RETURN_IF_ERROR(checkFinite(maps.diffuse, "diffuse"));
  LFM_RETURN_IF_ERROR(checkFinite(maps.surface_texels, "surface_texels"));
  LFM_RETURN_IF_ERROR(checkFinite(maps.view_texels, "view_texels"));
  const uint32_t max_side = std::min(options.max_atlas_size, kMaxAtlasSide);
  if (options.gutter > kMaxAtlasSide || options.tile_alignment < 1 || options.tile_alignment > 64)
    return invalidArgument(where + "gutter must be ≤ 16384 and tile_alignment 1 … 64");
  for (int resolution : {s, n}) {
    const uint32_t g = alignedGutter(uint32_t(resolution), options);
    if (g == kNoGutter)
      return invalidArgument(where + "no gutter ≥ " + std::to_string(options.gutter) + " makes a map of resolution " +
                             std::to_string(resolution) + " plus gutters a multiple of tile_alignment " +
                             std::to_string(options.tile_alignment) + " (BC1 needs even map resolutions)");
    if (uint32_t(resolution) + 2 * g > max_side)
      return invalidArgument(where + "a tile of " + std::to_string(uint32_t(resolution) + 2 * g) +
                             " texels (map + 2 × gutter) does not fit max_atlas_size " + std::to_string(max_side));
  }
  LFM_RETURN_IF_ERROR(checkSegments(geometry, options.segments, options.atlases_per_segment));
  return Status::ok();
}

// Tile order within a group: the order in which the maps are first referenced; a map referenced
// twice shares its tile.
struct Placement {
  std::vector<int32_t> tile_of_map;  // per pool map, -1 when the group does not use it
  uint32_t tile_count = 0;
  std::vector<int32_t> maps_in_order;
};

Placement placeMaps(const std::vector<int32_t>& ids, size_t pool_maps) {
  Placement p;
  p.tile_of_map.assign(pool_maps, -1);
  for (const int32_t id : ids) {
    if (id < 0 || p.tile_of_map[size_t(id)] >= 0) continue;
    p.tile_of_map[size_t(id)] = int32_t(p.tile_count++);
    p.maps_in_order.push_back(id);
  }
  return p;
}

// One kind of map (diffuse, surface or view) as the packer sees it.
struct MapKind {
  AtlasUsage usage = AtlasUsage::Surface;
  const std::vector<float>* pool = nullptr;
  size_t values_per_map = 0;
  uint32_t resolution = 0;  // S or N
  bool triangular = false;  // surface-style node grid (square built by surfaceSquare)
  TileGrid grid;
  uint32_t gutter = 0;
};

// Packs the maps `ids` name into new atlases of `kind` (appended to the file) and returns one
// reference per entry of ids.
std::vector<TileRef> packGroup(const MapKind& kind, const std::vector<int32_t>& ids, LfmFile* file) {
  const Placement placement = placeMaps(ids, kind.pool->size() / kind.values_per_map);
  const uint32_t first_atlas = uint32_t(file->atlases.size());
  for (Atlas& a : makeAtlases(kind.usage, placement.tile_count, kind.grid, kind.gutter))
    file->atlases.push_back(std::move(a));
  for (uint32_t tile = 0; tile < placement.tile_count; ++tile) {
    const TileRef ref = tileRef(first_atlas, kind.grid, tile);
    const float* values = &(*kind.pool)[size_t(placement.maps_in_order[tile]) * kind.values_per_map];
    // The view pool's N × N layout (node (a, b) at b·N + a) is already the tile's row-major square.
    writeTile(file->atlases[ref.atlas], ref.tile, kind.resolution,
              kind.triangular ? surfaceSquare(values, int(kind.resolution))
                              : std::vector<float>(values, values + kind.values_per_map));
  }
  std::vector<TileRef> refs(ids.size());
  for (size_t i = 0; i < ids.size(); ++i)
    if (ids[i] >= 0) refs[i] = tileRef(first_atlas, kind.grid, uint32_t(placement.tile_of_map[size_t(ids[i])]));
  return refs;
}

MapKind mapKind(AtlasUsage usage, const LightFieldMaps& maps, const AtlasOptions& options, uint32_t max_side) {
  MapKind kind;
  kind.usage = usage;
  kind.triangular = usage != AtlasUsage::View;
  kind.resolution = uint32_t(kind.triangular ? maps.surface_resolution : maps.view_resolution);
  kind.pool = usage == AtlasUsage::Diffuse   ? &maps.diffuse
              : usage == AtlasUsage::Surface ? &maps.surface_texels
                                             : &maps.view_texels;
  kind.values_per_map =
      (kind.triangular ? size_t(surfaceNodeCount(int(kind.resolution))) : size_t(kind.resolution) * kind.resolution) *
      3;
  kind.gutter = alignedGutter(kind.resolution, options);
  kind.grid = tileGrid(kind.resolution, kind.gutter, max_side);
  return kind;
}

struct Range {
  uint32_t first = 0, count = 0;
};

// The triangle ranges that get atlases of their own: every segment, or one range of everything.
std::vector<Range> atlasGroups(const Geometry& geometry, const std::vector<Segment>& segments, bool per_segment) {
  if (!per_segment || segments.empty()) return {{0, geometry.triangleCount()}};
  std::vector<Range> groups;
  for (const Segment& seg : segments) groups.push_back({seg.first_triangle, seg.triangle_count});
  return groups;
}

// The vertices a triangle range uses, in order of first use.
std::vector<uint32_t> rangeVertices(const Geometry& geometry, const Range& range, std::vector<uint8_t>* seen) {
  std::vector<uint32_t> vertices;
  for (size_t i = size_t(range.first) * 3; i < size_t(range.first + range.count) * 3; ++i) {
    const uint32_t v = geometry.indices[i];
    if (!(*seen)[v]) {
      (*seen)[v] = 1;
      vertices.push_back(v);
    }
  }
  return vertices;
}

Segment boundedSegment(const Geometry& geometry, const Range& range) {
  Segment seg;
  seg.first_triangle = range.first;
  seg.triangle_count = range.count;
  float lo[3], hi[3];
  const float* first = &geometry.positions[size_t(geometry.indices[size_t(range.first) * 3]) * 3];
  for (int a = 0; a < 3; ++a) lo[a] = hi[a] = first[a];
  for (size_t i = size_t(range.first) * 3; i < size_t(range.first + range.count) * 3; ++i)
    for (int a = 0; a < 3; ++a) {
      const float x = geometry.positions[size_t(geometry.indices[i]) * 3 + size_t(a)];
      lo[a] = std::min(lo[a], x);
      hi[a] = std::max(hi[a], x);
    }
  seg.bounds_min = {lo[0], lo[1], lo[2]};
  seg.bounds_max = {hi[0], hi[1], hi[2]};
  return seg;
}

// The file's segments: the caller's ranges (or one of everything) with tight bounds and the
// highest term any of their triangles draws.
std::vector<Segment> fileSegments(const Geometry& geometry, const LightFieldMaps& maps,
                                  const std::vector<Segment>& requested) {
  std::vector<Segment> segments;
  for (const Range& range : atlasGroups(geometry, requested, true)) {
    Segment seg = boundedSegment(geometry, range);
    const size_t per_term = size_t(geometry.triangleCount()) * 3;
    for (int k = 0; k < maps.term_count; ++k)
      for (size_t i = size_t(range.first) * 3; i < size_t(range.first + range.count) * 3; ++i)
        if (maps.surface_map[k * per_term + i] >= 0) seg.term_count = uint32_t(k + 1);
    segments.push_back(seg);
  }
  return segments;
}

void packDiffuse(const Geometry& geometry, const LightFieldMaps& maps, const MapKind& kind,
                 const std::vector<Range>& groups, LfmFile* file) {
  file->diffuse.resize(geometry.triangleCount());
  for (const Range& range : groups) {
    std::vector<int32_t> ids(range.count);
    for (uint32_t i = 0; i < range.count; ++i)
      ids[i] = maps.diffuse_map.empty() ? int32_t(range.first + i) : maps.diffuse_map[range.first + i];
    const std::vector<TileRef> refs = packGroup(kind, ids, file);
    std::copy(refs.begin(), refs.end(), file->diffuse.begin() + range.first);
  }
}

void packTerm(const Geometry& geometry, const LightFieldMaps& maps, const MapKind& surface, const MapKind& view,
              const std::vector<Range>& groups, int term, LfmFile* file) {
  const size_t per_term = size_t(geometry.triangleCount()) * 3;
  std::vector<uint8_t> seen(geometry.vertexCount(), 0);
  for (const Range& range : groups) {
    const auto first = maps.surface_map.begin() + std::ptrdiff_t(term * per_term + size_t(range.first) * 3);
    const std::vector<int32_t> surface_ids(first, first + std::ptrdiff_t(size_t(range.count) * 3));
    const std::vector<TileRef> surface_refs = packGroup(surface, surface_ids, file);
    std::copy(surface_refs.begin(), surface_refs.end(),
              file->surface_refs.begin() + std::ptrdiff_t(term * per_term + size_t(range.first) * 3));

    const std::vector<uint32_t> vertices = rangeVertices(geometry, range, &seen);
    std::vector<int32_t> view_ids(vertices.size());
    for (size_t i = 0; i < vertices.size(); ++i)
      view_ids[i] = maps.view_map[size_t(term) * geometry.vertexCount() + vertices[i]];
    const std::vector<TileRef> view_refs = packGroup(view, view_ids, file);
    for (size_t i = 0; i < vertices.size(); ++i)
      file->view_refs[size_t(term) * geometry.vertexCount() + vertices[i]] = view_refs[i];
  }
}

}  // namespace

Result<LfmFile> packLightFieldMaps(const Geometry& geometry, const std::vector<VertexFrame>& frames,
                                   const LightFieldMaps& maps, const AtlasOptions& options) {
  LFM_RETURN_IF_ERROR(checkInputs(geometry, frames, maps, options));
  const uint32_t max_side = std::min(options.max_atlas_size, kMaxAtlasSide);
  LfmFile file;
  file.geometry = geometry;
  file.frames = frames;
  file.segments = fileSegments(geometry, maps, options.segments);
  const std::vector<Range> groups = atlasGroups(geometry, options.segments, options.atlases_per_segment);
  packDiffuse(geometry, maps, mapKind(AtlasUsage::Diffuse, maps, options, max_side), groups, &file);

  const MapKind surface = mapKind(AtlasUsage::Surface, maps, options, max_side);
  const MapKind view = mapKind(AtlasUsage::View, maps, options, max_side);
  const uint32_t terms = uint32_t(maps.term_count);
  file.surface_refs.resize(size_t(terms) * geometry.triangleCount() * 3);
  file.view_refs.resize(size_t(terms) * geometry.vertexCount());
  for (uint32_t k = 0; k < terms; ++k) {
    TermRecord record;
    record.method = maps.method;
    record.view_parameterisation = ViewParameterisation::VertexFrame;
    record.view_projection = ViewProjection::OrthographicXY;
    record.view_resolution = uint32_t(maps.view_resolution);
    record.surface_resolution = uint32_t(maps.surface_resolution);
    file.terms.push_back(record);
    // Term-major atlas order, so that a renderer can stream terms in one after another.
    packTerm(geometry, maps, surface, view, groups, int(k), &file);
  }
  // Whatever checkInputs missed (a non-orthonormal frame, non-finite positions) is the caller's
  // input, so it is reported as such rather than as a bad file.
  Status valid = validateModel(file);
  if (!valid.isOk()) return invalidArgument("packLightFieldMaps: the packed model is invalid: " + valid.message());
  return file;
}

}  // namespace lfm
