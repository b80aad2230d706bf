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
// metadata_json is left empty for the caller. Errors (InvalidArgument) for maps whose sizes do
// not match the geometry.
Result<LfmFile> packLightFieldMaps(const Geometry& geometry, const std::vector<VertexFrame>& frames,
                                   const LightFieldMaps& maps, const AtlasOptions& options = {});

}  // namespace lfm
