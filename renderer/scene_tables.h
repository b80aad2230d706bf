#pragma once
// The storage-buffer contents of a loaded .lfm (shaders/lfm_layout.h structs) and the draw lists
// of the multi-pass mode, computed on the CPU with no Vulkan, so that their addressing can be
// tested against docs/light-field-maps.md directly.

#include <cstdint>
#include <vector>

#include "lfmformat/model.h"
#include "renderer/gpu_layout.h"
#include "renderer/render_status.h"

namespace lfm::renderer {

// A surface atlas and a view atlas drawn together in one term-pass draw.
struct AtlasPair {
  uint32_t surface_atlas = 0, view_atlas = 0;
  bool operator==(const AtlasPair&) const = default;
};

struct DrawSegment {
  uint32_t first_triangle = 0, triangle_count = 0, term_count = 0;
  Vec3 bounds_min, bounds_max;
};

struct SceneTables {
  std::vector<gpu::GpuVertex> vertices;      // #V
  std::vector<gpu::GpuTriangle> triangles;   // #T
  std::vector<gpu::GpuMapRef> diffuse_refs;  // #T (LFM_NO_ATLAS: black)
  std::vector<gpu::GpuMapRef> surface_refs;  // K × #T × 3
  std::vector<gpu::GpuMapRef> view_refs;     // K × #V
  uint32_t term_count = 0;                   // K
  std::vector<DrawSegment> segments;         // SEGM, or one covering every triangle when absent
  // [term][segment]: the atlas pairs whose corners the segment's triangles use in that term, in
  // order of first use (texture-centric traversal, Algorithm 5.3: one draw per pair).
  std::vector<std::vector<std::vector<AtlasPair>>> atlas_pairs;
  // [segment]: the diffuse atlases its triangles use, in order of first use; empty when none has
  // a diffuse map. The diffuse pass draws the segment once per entry (or once when empty).
  std::vector<std::vector<uint32_t>> diffuse_atlases;
};

// Every atlas pair some draw binds: the term pairs, and (d, d) for each diffuse atlas d, plus
// (LFM_NO_ATLAS, LFM_NO_ATLAS) for segments without diffuse maps; in order of first use.
std::vector<AtlasPair> boundAtlasPairs(const SceneTables& tables);

// Errors (InvalidInput): what validateModel rejects, a file without frames, a tile too small for
// its term's map and gutter (lookups would read a neighbour).
RenderResult<SceneTables> buildSceneTables(const LfmFile& file);

}  // namespace lfm::renderer
