#pragma once
// Stages 3 and 4 for one vertex: surface normalisation (§8.1.1: the ring's triangles resampled
// onto their barycentric node grids, bilinear from the linear images, times the hat function)
// and view interpolation onto the N × N XY-map grid (§8.1.2), as F = I · W.

#include <cstdint>
#include <span>
#include <vector>

#include "offline/fit/conversion_mesh.h"
#include "offline/fit/light_field.h"
#include "offline/fit/view_interpolation.h"
#include "offline/fit/visibility.h"

namespace lfm {

struct ResampleOptions {
  int surface_resolution = 8;  // S: nodes along a triangle edge
  int view_resolution = 32;    // N
};

struct ResampledVertex {
  VertexLightField field;       // rows: each ring triangle's nodes in ring order, node order of light_field.h
  std::vector<uint32_t> views;  // the usable views, columns of I in this order
  ViewSetKind kind = ViewSetKind::Empty;
};

// The light field of `vertex` from the views in which its whole ring is seen (`views` from
// usableViews). The view direction of a view is from the vertex to the camera centre.
ResampledVertex resampleVertex(const ConversionMesh& mesh, uint32_t vertex, std::span<const CaptureView> captures,
                               std::vector<uint32_t> views, const ResampleOptions& options);

}  // namespace lfm
