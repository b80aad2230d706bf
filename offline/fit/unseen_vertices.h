#pragma once
// Unseen vertices (docs/lfmconvert.md): a vertex no view sees whole gets no term, and a diffuse
// layer of its known neighbours' mean radiance, so unseen patches are not black holes.

#include <cstdint>
#include <vector>

#include "offline/fit/conversion_mesh.h"
#include "offline/fit/vertex_fit.h"

namespace lfm {

// Gives every unseen vertex of `vertices` (one per mesh vertex, fitted at surface resolution s)
// a diffuse layer: the mean radiance of its already-known neighbours, spreading outwards breadth
// first from the seen ones in vertex order (deterministic), each corner's nodes weighted by its
// hat function as a fitted base is. Terms are left at 0. Returns how many vertices were filled;
// unseen components with no seen vertex stay black.
uint32_t fillUnseenVertices(const ConversionMesh& mesh, int s, std::vector<VertexFit>* vertices);

}  // namespace lfm
