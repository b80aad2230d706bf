#pragma once
// What compression does to an object's light-field maps, measured where the factorisation's
// error is measured: on the vertex light-field matrices (dissertation Fig. 4.4), so that the two
// errors can be put side by side (Table 6.2 with matrix PSNR after each step).

#include <cstdint>

#include "lfmformat/model.h"
#include "lfmformat/status.h"
#include "offline/fit/light_field.h"

namespace lfm {

// The maps an .lfm stores, read back from its atlases: every referenced tile's node texels
// decoded (decodeAtlasRgb, then the tile's or term's scale/bias), one pool map per distinct tile.
// S and N come from the TERM records (the diffuse tile's size without terms). Errors: what
// validateModel rejects; tiles too small for their maps (InvalidData).
Result<LightFieldMaps> readLightFieldMaps(const LfmFile& file);

struct MapDifference {
  double term_energy = 0;     // Σ over vertices ‖Σ_k u_k v_kᵀ − Σ_k u'_k v'_kᵀ‖², all channels
  double diffuse_energy = 0;  // Σ over triangles ‖d − d'‖² × N² (view independent: every direction)
  double entries = 0;         // Σ over vertices of M × N² × 3, M the vertex's ring nodes
  // The same energies with each vertex's weighted by vertex_weight (a triangle's diffuse error by
  // the mean of its corners'), when compareMaps is given weights; else equal to the plain ones.
  double weighted_term_energy = 0, weighted_diffuse_energy = 0;
};

// a and b: maps for the same geometry (same triangles and vertices; pools may differ). A vertex's
// matrix rows are its ring's corner maps, as the factorisation built them; a missing map (-1)
// counts as zero. Exact for the term part (Gram matrices in double, no matrix formed).
// vertex_weight: one per vertex of geometry, or null (all 1).
MapDifference compareMaps(const Geometry& geometry, const LightFieldMaps& a, const LightFieldMaps& b, unsigned threads,
                          const std::vector<double>* vertex_weight = nullptr);

}  // namespace lfm
