#pragma once
// The per-segment figures the term LOD rule needs (term_lod.h), measured once at load from the
// file's own atlases: no format change, nothing tuned to a scene. No Vulkan.
//
// A map's size is the RMS of its decoded texels (stored × scale + bias, over the tile without its
// gutter, all three channels). A pixel of triangle t gets Σ_j g_j · h_j from term k (corner j's
// surface and view maps); over the surface points and view directions a segment shows, the mean
// of |g · h| is at most RMS(g) · RMS(h) (Cauchy–Schwarz, and exact for independent g and h), so
// a_k(t) = Σ_j RMS(g_kj) · RMS(h_kj) estimates term k's mean absolute value per pixel. A segment's
// amplitude is the area-weighted mean of a_k(t) over its triangles; its diffuse level the
// area-weighted mean of the diffuse maps' decoded means (0 for triangles without one).

#include <vector>

#include "lfmformat/model.h"
#include "renderer/scene_tables.h"
#include "renderer/term_lod.h"

namespace lfm::renderer {

// One entry per tables.segments, amplitude of size tables.term_count. `file` must be the one
// `tables` was built from (buildSceneTables validated it).
std::vector<SegmentTermStats> measureSegmentTermStats(const LfmFile& file, const SceneTables& tables);

}  // namespace lfm::renderer
