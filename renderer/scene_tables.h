#pragma once
// The storage-buffer contents of a loaded .lfm (shaders/lfm_layout.h structs) and the draw lists
// of the multi-pass mode, computed on the CPU with no Vulkan, so that their addressing can be
// tested against docs/light-field-maps.md directly.

#include <cstdint>
#include <vector>

#include "lfmformat/model.h"
#include "renderer/gpu_layout.h"
#include "renderer/term_lod.h"
#include "renderer/vk_status.h"

namespace lfm::renderer {

// A surface atlas and a view atlas drawn together in one term-pass draw.
struct AtlasPair {
  uint32_t surface_atlas = 0, view_atlas = 0;
  bool operator==(const AtlasPair&) const = default;
};

// A range of SceneTables::draw_triangles: one draw of 3 × count vertices from vertex 3 × first.
struct DrawList {
  uint32_t first = 0, count = 0;
  bool operator==(const DrawList&) const = default;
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
  std::vector<gpu::vec2> atlas_texel_size;   // #atlases: 1 / (width, height)
  uint32_t term_count = 0;                   // K
  Vec3 bounds_min, bounds_max;               // of every vertex position (0 when there are none)
  bool closed_oriented = false;              // GEOM's flag: back faces may be culled from outside
  std::vector<DrawSegment> segments;         // SEGM, or one covering every triangle when absent
  // Bit k: term k's view maps are addressed by the reflected direction (TERM view_parameterisation
  // 1); the frame's GpuPush.reflected_terms_low/high. K ≤ layout::kMaxTerms = 64 bits.
  uint64_t reflected_terms = 0;
  // #V when reflected_terms != 0, else empty: each vertex's FRAM normal (LFM_BINDING_NORMALS),
  // which the reflected terms reflect the view direction about.
  std::vector<gpu::vec4> normals;
  // [term][segment]: the atlas pairs whose corners the segment's triangles use in that term, in
  // order of first use (texture-centric traversal, Algorithm 5.3: one draw per pair).
  std::vector<std::vector<std::vector<AtlasPair>>> atlas_pairs;
  // [segment]: the diffuse atlases its triangles use, in order of first use; empty when none has
  // a diffuse map. The diffuse pass draws the segment once per entry (or once when empty).
  std::vector<std::vector<uint32_t>> diffuse_atlases;

  // The draws' triangle ids, so that a draw runs the vertex stage only for the triangles it
  // covers (within a list in the order TriangleOrder says). All lists are ranges of draw_triangles:
  std::vector<uint32_t> draw_triangles;
  // [term][segment][i]: the triangles with a corner in atlas_pairs[term][segment][i] (a triangle
  // whose corners use several pairs is in several lists; each draw adds only its pair's corners).
  std::vector<std::vector<std::vector<DrawList>>> term_lists;
  // [segment][i]: the triangles whose diffuse map is in diffuse_atlases[segment][i], those
  // without a diffuse map added to i = 0; one list when diffuse_atlases[segment] is empty.
  std::vector<std::vector<DrawList>> diffuse_lists;
  std::vector<DrawList> segment_lists;  // [segment]: all its triangles (the fused pass)
  // Culling units finer than a segment (whose pieces can be spread over the object): chunk c is
  // draw_triangles[chunk_first[c] … chunk_first[c + 1]), at most kCullChunkTriangles entries of
  // one draw list; every list starts a chunk and the chunks tile draw_triangles (chunk_first has
  // #chunks + 1 entries, the last #draw_triangles; just {0} when there is no triangle). Chunk c's
  // box holds every corner of its triangles, so culling it drops only triangles outside the view.
  std::vector<uint32_t> chunk_first;
  std::vector<Vec3> chunk_bounds_min, chunk_bounds_max;  // #chunks each
  // [segment]: its diffuse level and per-term amplitudes for the term LOD rule (term_stats.h).
  std::vector<SegmentTermStats> term_stats;
};

// Chosen on chess's half-out orbit (docs/renderer.md, "Culling chunks"): of the triangles drawn,
// chunks of 32 / 64 / 128 / 256 cull 39 / 35 / 24 / 23 % (47 % lie wholly outside the view), at
// 73 / 54 / 34 / 26 draws per 4-term frame (11 unculled): smaller chunks cull more of a list but
// add a draw per visible run and a box test per chunk.
inline constexpr uint32_t kCullChunkTriangles = 64;

// The order of the triangles within each draw list, and so what a culling chunk holds.
enum class TriangleOrder {
  // The mesh's triangles cut once into spatially compact clusters of ≤ kCullChunkTriangles
  // (clusterTriangles); each list sorted by (cluster, id), a chunk being its run in one cluster.
  Clustered,
  Converter,  // ascending ids (the converter's order), cut into chunks of kCullChunkTriangles
};

// Every atlas pair some draw binds: the term pairs, and (d, d) for each diffuse atlas d, plus
// (LFM_NO_ATLAS, LFM_NO_ATLAS) for segments without diffuse maps; in order of first use.
std::vector<AtlasPair> boundAtlasPairs(const SceneTables& tables);

// Errors (InvalidData): what validateModel rejects, a file without frames, a tile too small for
// its term's map and gutter (lookups would read a neighbour); Unsupported: a term whose view
// mapping the shaders do not evaluate (checkRenderableViewMapping: a projection other than the XY
// map). Both orders render the same image
// (docs/renderer.md, "Culling chunks").
Result<SceneTables> buildSceneTables(const LfmFile& file, TriangleOrder order = TriangleOrder::Clustered);

}  // namespace lfm::renderer
