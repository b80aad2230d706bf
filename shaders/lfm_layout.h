// GPU layouts of the renderer, the one definition that GLSL (#include) and C++ both compile:
// descriptor bindings, push constants and storage-buffer structs. Only 4-byte scalars, vec2 and
// vec4 (std430 = C++ layout with the alignments below); renderer/gpu_layout.h static_asserts the
// sizes and offsets the shaders assume.
#ifndef LFM_SHADERS_LFM_LAYOUT_H
#define LFM_SHADERS_LFM_LAYOUT_H

#ifdef __cplusplus
#include <cstdint>
namespace lfm::gpu {
using uint = uint32_t;
struct alignas(8) vec2 { float x = 0, y = 0; };
struct alignas(16) vec4 { float x = 0, y = 0, z = 0, w = 0; };
struct alignas(16) mat4 { float m[16] = {}; };  // column-major, as GLSL
#endif

// Bindings are macros because GLSL layout qualifiers need literal-like constants.
// Set 0 of the scene passes (diffuse, term, fused): the scene's tables.
#define LFM_SET_SCENE 0
#define LFM_BINDING_VERTICES 0      // GpuVertex[#V]
#define LFM_BINDING_TRIANGLES 1     // GpuTriangle[#T]
#define LFM_BINDING_DIFFUSE_REFS 2  // GpuMapRef[#T]
#define LFM_BINDING_SURFACE_REFS 3  // GpuMapRef[K × #T × 3], [term][triangle][corner]
#define LFM_BINDING_VIEW_REFS 4     // GpuMapRef[K × #V], [term][vertex]
#define LFM_BINDING_DRAW_TRIANGLES 5   // uint[]: every draw's triangle ids, concatenated (SceneTables)
#define LFM_BINDING_ATLAS_TEXEL_SIZE 6  // vec2[#atlases]: 1 / (width, height), texels to sampler coordinates
// vec4[#V]: each vertex's FRAM normal (xyz, w unused), what reflected view directions reflect
// about. Read only by the LFM_REFLECT shader builds and written only for a file with a reflected
// term, so that the other files fetch 48-byte vertices and upload no normals.
#define LFM_BINDING_NORMALS 7
#define LFM_SCENE_BINDING_COUNT 8
// Set 1 of the diffuse and term passes: the draw's atlas pair. Two fixed bindings rather than an
// indexed array, because lavapipe 22.3 has no shaderSampledImageArrayDynamicIndexing.
#define LFM_SET_ATLASES 1
#define LFM_BINDING_SURFACE_ATLAS 0  // the diffuse atlas in the diffuse pass
#define LFM_BINDING_VIEW_ATLAS 1
// Set 1 of the fused pass: every atlas, sampler2D[LFM_FUSED_MAX_ATLASES] in atlas-id order,
// indexed only by constants (a switch), which needs no indexing feature.
#define LFM_BINDING_ALL_ATLASES 0
#define LFM_FUSED_MAX_ATLASES 24  // ≤ 32, lavapipe's maxPerStageDescriptorSamplers
// Set 1 of the fused pass with direct bindings (files with at most one atlas per term and kind,
// renderer/direct_atlases.h): sampler2D[LFM_DIRECT_SLOTS], slot 0 the diffuse atlas, slot
// 1 + 2k term k's surface atlas, 2 + 2k its view atlas; read with constant indices, no switch.
#define LFM_BINDING_DIRECT_ATLASES 0
#define LFM_DIRECT_MAX_TERMS 8
#define LFM_DIRECT_SLOTS (1 + 2 * LFM_DIRECT_MAX_TERMS)  // 17 ≤ LFM_FUSED_MAX_ATLASES: fused_mode suffices
// Its specialisation constant: the terms summed, 0 … LFM_DIRECT_MAX_TERMS, one pipeline each.
#define LFM_DIRECT_TERMS_CONSTANT_ID 0
// Set 0 of the resolve pass:
#define LFM_BINDING_ACCUMULATION 0  // sampler2D: the RGBA16F accumulation image (texelFetch only)

// GpuMapRef.atlas of "no map" (TileRef::kNone).
#define LFM_NO_ATLAS 0xFFFFFFFFu
// GpuPush.pass: which outputs the shared vertex shader computes.
#define LFM_PASS_DIFFUSE 0u  // the diffuse map's coordinates and decoding
#define LFM_PASS_TERM 1u     // also term push.term's per-corner coordinates and decoding
#define LFM_PASS_FUSED 2u    // barycentrics, XY points and the triangle id (the fragment reads the tables)

struct GpuVertex {
  vec4 position;   // xyz world space, w unused
  vec4 tangent;    // frame x
  vec4 bitangent;  // frame y
  // The frame's z (normal) is LFM_BINDING_NORMALS, apart: only reflected terms read it.
};

struct GpuTriangle {
  uint v0, v1, v2;  // GEOM corner order
  uint term_count;  // 1 + highest term with a surface map at any corner (0: diffuse only)
};

// One map's tile: texel coordinate of its node (0, 0) centre, tile_x + g + 0.5 (docs/light-field-
// maps.md), and the factor from map coordinates to texels: S − 1 (surface, diffuse, with b1, b2)
// or (N − 1) / 2 (view, with X + 1, Y + 1).
struct GpuMapRef {
  vec2 origin;        // texels
  uint atlas;         // atlas id, or LFM_NO_ATLAS
  float node_scale;   // texels per unit of the map coordinate
  vec4 scale;         // decoded = filtered × scale + bias, rgb
  vec4 bias;
};

struct GpuPush {
  mat4 clip_from_world;
  vec4 eye;              // xyz world space
  uint pass;             // LFM_PASS_*
  uint term;             // term pass: the term drawn
  uint surface_atlas;    // term pass: only corners whose maps are in these two atlases add
  uint view_atlas;
  uint term_count;       // fused pass: terms summed
  uint triangle_count;   // #T, to index the per-term tables
  uint vertex_count;     // #V
  float exposure;        // resolve: multiplies linear radiance before sRGB encoding
  // Bit k of (high, low), k < 64 = the format's term limit: term k's view maps are addressed by
  // the view direction reflected about the normal (TERM view_parameterisation 1), not by the
  // view direction itself (0). docs/light-field-maps.md, "Reflected view maps".
  uint reflected_terms_low;
  uint reflected_terms_high;
};

#ifdef __cplusplus
}  // namespace lfm::gpu
#endif

#endif  // LFM_SHADERS_LFM_LAYOUT_H
