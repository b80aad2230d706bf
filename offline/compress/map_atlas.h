#pragma once
// Packs an object's light-field maps into atlases and builds the renderable .lfm model
// (docs/light-field-maps.md: tile layout, gutters, the beyond-hypotenuse rule).

#include <vector>

#include "lfmformat/model.h"
#include "lfmformat/status.h"
#include "offline/fit/light_field.h"

namespace lfm {

struct AtlasOptions {
  uint32_t max_atlas_size = 4096;  // texels along a side; more atlases when the maps do not fit
  uint32_t gutter = 1;             // at least this many texels around each tile, copies of the nearest map texel
  // Tile sides are multiples of this (1 … 64): 4 for BC1, so that every 4×4 block lies in one
  // tile. The gutter grows to the smallest value that reaches it, per kind (surface maps and
  // view maps may differ); a map resolution no gutter can align (odd, with 4) is an error.
  uint32_t tile_alignment = 1;
  // Triangle ranges, in order, tiling the triangle list (bounds and term counts are recomputed).
  // Empty: one segment of every triangle.
  std::vector<Segment> segments;
  // true: every segment gets its own diffuse, surface and view atlases (Algorithm 5.3's
  // per-segment V_k^i and S_k^{i_j}; no vertex may be used by two segments). false: one set of
  // atlases per term for the whole object, as VQ codebooks are.
  bool atlases_per_segment = false;
};

// Geometry and frames as written; maps sized for them. Output: RGBA16F atlases (diffuse; per term
// one or more surface atlases and one or more view atlases, per segment when asked),
// DIFF/SREF/VREF references, TERM records (scale 1, bias 0), the segments with their bounds and
// term counts. metadata_json is left empty for the caller.
//
// Layout, where docs/light-field-maps.md leaves it open:
// - Atlas order: the diffuse atlases (segment by segment when per segment), then per term k and
//   per segment its surface atlases and then its view atlases, so that a renderer can stream
//   terms one after another.
// - Tiles are (S + 2g)² (diffuse, surface) or (N + 2g)² (view). A full atlas holds
//   ⌊max / tile⌋² tiles; a kind's tiles fill atlases in order and the last one is shrunk to
//   ⌈√m⌉ columns and ⌈m / columns⌉ rows for its m tiles. Tiles are row-major.
// - Within an atlas group (the whole object, or a segment) and a kind, maps get tiles in the
//   order they are first referenced (triangle order for diffuse maps, [triangle][corner] for
//   surface maps, order of first use by the triangles for view maps); a map id referenced twice
//   shares one tile. Without diffuse_map, diffuse tile t is triangle t. Id −1 becomes TileRef{}
//   ("no map").
// - Every texel's alpha is 1, including unused square texels and atlas space outside tiles
//   (whose RGB is 0). Values are clamped to ±65504 and rounded to nearest even.
// - TERM records are written for all maps.term_count terms, even one that no triangle draws;
//   the segment's term_count is 1 + the highest term with any surface map (0 when none).
//
// Errors (InvalidArgument, message naming the field and the expected size): maps whose sizes do
// not match the geometry (diffuse, surface_map K × T × 3, view_map K × V, texel pools not whole
// maps), ids outside −1 … pool size − 1, non-finite values, S or N outside 2 … 4096, K outside
// 0 … 64, frames not one per vertex, indices out of range, a tile larger than
// min(max_atlas_size, 16384), an unreachable tile alignment, segments that do not tile the
// triangles (or share a vertex, per segment), or anything else validateModel rejects.
Result<LfmFile> packLightFieldMaps(const Geometry& geometry, const std::vector<VertexFrame>& frames,
                                   const LightFieldMaps& maps, const AtlasOptions& options = {});

}  // namespace lfm
