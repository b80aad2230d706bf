#pragma once
// The automatic surface resolution S (docs/lfmconvert.md, "Defaults and why").

#include <vector>

#include "offline/capture/capture_views.h"
#include "offline/fit/conversion_mesh.h"

namespace lfm {

// The automatic S stays within these: 16 caps the matrix height (a vertex of 6 triangles has 816
// rows); a coarser mesh for its images shows in the median edge instead.
inline constexpr int kMinAutoSurfaceResolution = 2;
inline constexpr int kMaxAutoSurfaceResolution = 16;

// S from the images' sampling rate: nodes about one pixel apart in the view that sees the median
// triangle largest (§8.1.1: "proportional to the size of the largest projected view"), within
// [kMinAutoSurfaceResolution, kMaxAutoSurfaceResolution]. A triangle counts in a view when all its
// corners project inside the image and it faces the camera; triangles no view sees are left out.
// median_edge_px (may be null) receives the median of each triangle's longest projected edge, 0
// when no view sees any triangle. threads: 0 = all cores.
int autoSurfaceResolution(const ConversionMesh& mesh, const std::vector<CaptureView>& views, unsigned threads,
                          double* median_edge_px);

}  // namespace lfm
