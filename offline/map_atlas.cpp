#include "offline/map_atlas.h"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "lfmformat/validate.h"

namespace lfm {

namespace {

constexpr uint32_t kMaxAtlasSide = 16384;  // ATLS limit in docs/lfm-format.md
constexpr uint32_t kMaxMapResolution = 4096;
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
  if (s < 2 || s > int(kMaxMapResolution))
    return invalidArgument(where + "surface_resolution " + std::to_string(s) + ", expected 2 … 4096");
  if (n < 2 || n > int(kMaxMapResolution))
    return invalidArgument(where + "view_resolution " + std::to_string(n) + ", expected 2 … 4096");
  if (k < 0 || k > int(kMaxTerms))
    return invalidArgument(where + "term_count " + std::to_string(k) + ", expected 0 … 64");
  const size_t surface_values = size_t(surfaceNodeCount(s)) * 3, view_values = size_t(n) * n * 3;
  if (maps.diffuse.size() != triangles * surface_values)
    return invalidArgument(where + "diffuse has " + std::to_string(maps.diffuse.size()) + " values, expected " +
                           std::to_string(triangles * surface_values) + " (triangles × surface nodes × RGB)");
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
  LFM_RETURN_IF_ERROR(checkIds(maps.surface_map, maps.surface_texels.size() / surface_values, "surface_map"));
  LFM_RETURN_IF_ERROR(checkIds(maps.view_map, maps.view_texels.size() / view_values, "view_map"));
  LFM_RETURN_IF_ERROR(checkFinite(maps.diffuse, "diffuse"));
  LFM_RETURN_IF_ERROR(checkFinite(maps.surface_texels, "surface_texels"));
  LFM_RETURN_IF_ERROR(checkFinite(maps.view_texels, "view_texels"));
  const uint32_t max_side = std::min(options.max_atlas_size, kMaxAtlasSide);
  const uint32_t largest_tile = uint32_t(std::max(s, n)) + 2 * options.gutter;
  if (options.gutter > kMaxAtlasSide || largest_tile > max_side)
    return invalidArgument(where + "a tile of " + std::to_string(largest_tile) +
                           " texels (map + 2 × gutter) does not fit max_atlas_size " + std::to_string(max_side));
  return Status::ok();
}

// Tile order within a kind: the order in which the maps are first referenced; a map referenced
// twice shares its tile.
struct Placement {
  std::vector<int32_t> tile_of_map;  // per pool map, -1 when this term does not use it
  uint32_t tile_count = 0;
  std::vector<int32_t> maps_in_order;
};

Placement placeMaps(const int32_t* ids, size_t count, size_t pool_maps) {
  Placement p;
  p.tile_of_map.assign(pool_maps, -1);
  for (size_t i = 0; i < count; ++i) {
    const int32_t id = ids[i];
    if (id < 0 || p.tile_of_map[size_t(id)] >= 0) continue;
    p.tile_of_map[size_t(id)] = int32_t(p.tile_count++);
    p.maps_in_order.push_back(id);
  }
  return p;
}

Segment wholeMeshSegment(const Geometry& geometry, const LightFieldMaps& maps) {
  Segment seg;
  seg.first_triangle = 0;
  seg.triangle_count = geometry.triangleCount();
  const size_t per_term = size_t(geometry.triangleCount()) * 3;
  for (int k = 0; k < maps.term_count; ++k)
    for (size_t i = 0; i < per_term; ++i)
      if (maps.surface_map[k * per_term + i] >= 0) seg.term_count = uint32_t(k + 1);
  float lo[3], hi[3];
  for (int a = 0; a < 3; ++a) lo[a] = hi[a] = geometry.positions[a];
  for (size_t i = 0; i < geometry.positions.size(); ++i) {
    lo[i % 3] = std::min(lo[i % 3], geometry.positions[i]);
    hi[i % 3] = std::max(hi[i % 3], geometry.positions[i]);
  }
  seg.bounds_min = {lo[0], lo[1], lo[2]};
  seg.bounds_max = {hi[0], hi[1], hi[2]};
  return seg;
}

void packDiffuse(const Geometry& geometry, const LightFieldMaps& maps, const AtlasOptions& options,
                 uint32_t max_side, LfmFile* file) {
  const int s = maps.surface_resolution;
  const uint32_t triangles = geometry.triangleCount();
  const TileGrid grid = tileGrid(uint32_t(s), options.gutter, max_side);
  const uint32_t first_atlas = uint32_t(file->atlases.size());
  for (Atlas& a : makeAtlases(AtlasUsage::Diffuse, triangles, grid, options.gutter))
    file->atlases.push_back(std::move(a));
  const size_t node_values = size_t(surfaceNodeCount(s)) * 3;
  file->diffuse.resize(triangles);
  for (uint32_t t = 0; t < triangles; ++t) {
    const TileRef ref = tileRef(first_atlas, grid, t);
    writeTile(file->atlases[ref.atlas], ref.tile, uint32_t(s), surfaceSquare(&maps.diffuse[t * node_values], s));
    file->diffuse[t] = ref;
  }
}

void packSurfaceTerm(const Geometry& geometry, const LightFieldMaps& maps, const AtlasOptions& options,
                     uint32_t max_side, int term, LfmFile* file) {
  const int s = maps.surface_resolution;
  const size_t per_term = size_t(geometry.triangleCount()) * 3;
  const size_t node_values = size_t(surfaceNodeCount(s)) * 3;
  const int32_t* ids = &maps.surface_map[term * per_term];
  const Placement placement = placeMaps(ids, per_term, maps.surface_texels.size() / node_values);
  const TileGrid grid = tileGrid(uint32_t(s), options.gutter, max_side);
  const uint32_t first_atlas = uint32_t(file->atlases.size());
  for (Atlas& a : makeAtlases(AtlasUsage::Surface, placement.tile_count, grid, options.gutter))
    file->atlases.push_back(std::move(a));
  for (uint32_t tile = 0; tile < placement.tile_count; ++tile) {
    const TileRef ref = tileRef(first_atlas, grid, tile);
    const float* nodes = &maps.surface_texels[size_t(placement.maps_in_order[tile]) * node_values];
    writeTile(file->atlases[ref.atlas], ref.tile, uint32_t(s), surfaceSquare(nodes, s));
  }
  for (size_t i = 0; i < per_term; ++i)
    file->surface_refs[term * per_term + i] =
        ids[i] < 0 ? TileRef{} : tileRef(first_atlas, grid, uint32_t(placement.tile_of_map[size_t(ids[i])]));
}

void packViewTerm(const Geometry& geometry, const LightFieldMaps& maps, const AtlasOptions& options,
                  uint32_t max_side, int term, LfmFile* file) {
  const int n = maps.view_resolution;
  const size_t per_term = geometry.vertexCount();
  const size_t map_values = size_t(n) * n * 3;
  const int32_t* ids = &maps.view_map[term * per_term];
  const Placement placement = placeMaps(ids, per_term, maps.view_texels.size() / map_values);
  const TileGrid grid = tileGrid(uint32_t(n), options.gutter, max_side);
  const uint32_t first_atlas = uint32_t(file->atlases.size());
  for (Atlas& a : makeAtlases(AtlasUsage::View, placement.tile_count, grid, options.gutter))
    file->atlases.push_back(std::move(a));
  for (uint32_t tile = 0; tile < placement.tile_count; ++tile) {
    const TileRef ref = tileRef(first_atlas, grid, tile);
    // The pool's N × N layout (node (a, b) at b·N + a) is already the tile's row-major square.
    const auto first = maps.view_texels.begin() + std::ptrdiff_t(size_t(placement.maps_in_order[tile]) * map_values);
    writeTile(file->atlases[ref.atlas], ref.tile, uint32_t(n),
              std::vector<float>(first, first + std::ptrdiff_t(map_values)));
  }
  for (size_t i = 0; i < per_term; ++i)
    file->view_refs[term * per_term + i] =
        ids[i] < 0 ? TileRef{} : tileRef(first_atlas, grid, uint32_t(placement.tile_of_map[size_t(ids[i])]));
}

}  // namespace

Result<LfmFile> packLightFieldMaps(const Geometry& geometry, const std::vector<VertexFrame>& frames,
                                   const LightFieldMaps& maps, const AtlasOptions& options) {
  LFM_RETURN_IF_ERROR(checkInputs(geometry, frames, maps, options));
  const uint32_t max_side = std::min(options.max_atlas_size, kMaxAtlasSide);
  LfmFile file;
  file.geometry = geometry;
  file.frames = frames;
  file.segments = {wholeMeshSegment(geometry, maps)};
  packDiffuse(geometry, maps, options, max_side, &file);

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
    packSurfaceTerm(geometry, maps, options, max_side, int(k), &file);
    packViewTerm(geometry, maps, options, max_side, int(k), &file);
  }
  // Whatever checkInputs missed (a non-orthonormal frame, non-finite positions) is the caller's
  // input, so it is reported as such rather than as a bad file.
  Status valid = validateModel(file);
  if (!valid.isOk()) return invalidArgument("packLightFieldMaps: the packed model is invalid: " + valid.message());
  return file;
}

}  // namespace lfm
