#pragma once
// Whether a triangle mesh is closed and consistently, outwardly oriented: the property behind
// GEOM's closed_oriented flag (docs/lfm-format.md, 1.2), which lets a renderer cull back faces
// because from outside the object no back face is ever the nearest surface.
//
// Edges are matched by vertex *position* (bit-identical after -0 → +0), not by index: the
// converter keeps a vertex per face at creases (one normal each), so a cube is 24 vertices whose
// faces share no index, yet the rasteriser sees one watertight surface because equal positions
// transform to equal window coordinates. Index-sharing meshes are the special case of this.

#include <cstdint>
#include <string>

#include "lfmformat/model.h"

namespace lfm {

struct MeshClosure {
  bool closed_oriented = false;  // every condition below holds
  // Edges (position pairs) used by one triangle only, by more than two, or by two in the same
  // direction (a flipped neighbour).
  uint64_t boundary_edges = 0, non_manifold_edges = 0, misoriented_edges = 0;
  uint64_t degenerate_triangles = 0;     // two corners at one position: no edge structure to trust
  uint32_t components = 0;               // edge-connected pieces
  uint32_t non_positive_components = 0;  // pieces whose signed volume is ≤ 0 (inside out or flat)
  double signed_volume = 0;              // of the whole mesh, CCW-from-outside positive
  std::string reason;                    // empty when closed_oriented, else the first failure, for reports
};

// Analyses g (positions #V×3, indices #T×3, each < #V). Every piece must be closed, consistently
// wound and of positive volume (counter-clockwise seen from outside): a single inside-out piece
// beside a larger outward one would show its back faces, so a total volume is not enough.
// Limitation: a self-intersecting piece can have inside-out pockets that this does not detect.
MeshClosure analyseClosure(const Geometry& g);

}  // namespace lfm
