#pragma once
// Map assembly (docs/lfmconvert.md stage 6): every vertex's factors gathered into the map pools
// that compression and the atlases take (LightFieldMaps).

#include <vector>

#include "offline/fit/conversion_mesh.h"
#include "offline/fit/light_field.h"
#include "offline/fit/vertex_fit.h"

namespace lfm {

struct MapAssemblyOptions {
  TermMethod method = TermMethod::Pca;             // recorded in the maps
  int surface_resolution = 8;                      // S the vertices were fitted at
  int view_resolution = 32;                        // N
  MapPrecision precision = MapPrecision::Float16;  // the diffuse sums are rounded to it
};

// vertices: one VertexFit per mesh vertex (fitVertices, unseen ones filled or zero). Diffuse maps
// are each triangle's three corner bases summed; per term k, a corner with k < its vertex's
// terms gets a surface map (the corner's rows of u_k) and such a vertex a view map (v_k), in
// (term, triangle, corner) and (term, vertex) order; every other id is -1.
LightFieldMaps assembleMaps(const ConversionMesh& mesh, const std::vector<VertexFit>& vertices,
                            const MapAssemblyOptions& options);

}  // namespace lfm
