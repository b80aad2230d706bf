#pragma once
// Packs an object's light-field maps into atlases and builds the renderable .lfm model
// (docs/light-field-maps.md: tile layout, gutters, the beyond-hypotenuse rule).

#include <vector>

#include "lfmformat/model.h"
#include "lfmformat/status.h"
#include "offline/light_field.h"

namespace lfm {

struct AtlasOptions {
  uint32_t max_atlas_size = 4096;  // texels along a side; more atlases when the maps do not fit
  uint32_t gutter = 1;             // texels around each tile, copies of the nearest map texel
};

// Geometry and frames as written; maps sized for them. Output: RGBA16F atlases (diffuse; per term
// one or more surface atlases and one or more view atlases), DIFF/SREF/VREF references, TERM
// records (scale 1, bias 0), one segment covering every triangle with its bounds and term count.
// metadata_json is left empty for the caller.
//
// Layout, where docs/light-field-maps.md leaves it open:
// - Atlas order: the diffuse atlases, then per term k its surface atlases and then its view
//   atlases, so that a renderer can stream terms one after another.
// - Tiles are (S + 2g)² (diffuse, surface) or (N + 2g)² (view). A full atlas holds
//   ⌊max / tile⌋² tiles; a kind's tiles fill atlases in order and the last one is shrunk to
//   ⌈√m⌉ columns and ⌈m / columns⌉ rows for its m tiles. Tiles are row-major.
// - Diffuse tile t is triangle t. Within a term, maps get tiles in the order they are first
//   referenced ([triangle][corner] for surface maps, vertex order for view maps); a map id
//   referenced twice in a term shares one tile. Id −1 becomes TileRef{} ("no map").
// - Every texel's alpha is 1, including unused square texels and atlas space outside tiles
//   (whose RGB is 0). Values are clamped to ±65504 and rounded to nearest even.
// - TERM records are written for all maps.term_count terms, even one that no triangle draws;
//   the segment's term_count is 1 + the highest term with any surface map (0 when none).
//
// Errors (InvalidArgument, message naming the field and the expected size): maps whose sizes do
// not match the geometry (diffuse, surface_map K × T × 3, view_map K × V, texel pools not whole
// maps), ids outside −1 … pool size − 1, non-finite values, S or N outside 2 … 4096, K outside
// 0 … 64, frames not one per vertex, indices out of range, a tile larger than
// min(max_atlas_size, 16384), or anything else validateModel rejects in the result.
Result<LfmFile> packLightFieldMaps(const Geometry& geometry, const std::vector<VertexFrame>& frames,
                                   const LightFieldMaps& maps, const AtlasOptions& options = {});

}  // namespace lfm
