// Descriptor set, push constants and the vertex-to-fragment interface of the scene passes, and the
// map lookup of docs/light-field-maps.md. Included by every scene-pass shader; the vertex shader
// defines LFM_VERTEX_STAGE first, so both sides declare the interface from this one list.
#include "lfm_layout.h"

// Every scene-pass shader is built twice (shaders/CMakeLists.txt): LFM_REFLECT 0 for files whose
// terms all use the view direction, 1 for files with a reflected term (TERM view_parameterisation
// 1). The 0 build has no normals, no reflected XY points and no per-term select, so such files
// pay nothing for reflection (renderer/pipelines.h, SceneVariant).
#ifndef LFM_REFLECT
#define LFM_REFLECT 0
#endif

layout(std430, set = LFM_SET_SCENE, binding = LFM_BINDING_VERTICES) readonly buffer Vertices { GpuVertex vertices[]; };
layout(std430, set = LFM_SET_SCENE, binding = LFM_BINDING_TRIANGLES) readonly buffer Triangles { GpuTriangle triangles[]; };
layout(std430, set = LFM_SET_SCENE, binding = LFM_BINDING_DIFFUSE_REFS) readonly buffer DiffuseRefs { GpuMapRef diffuse_refs[]; };
layout(std430, set = LFM_SET_SCENE, binding = LFM_BINDING_SURFACE_REFS) readonly buffer SurfaceRefs { GpuMapRef surface_refs[]; };
layout(std430, set = LFM_SET_SCENE, binding = LFM_BINDING_VIEW_REFS) readonly buffer ViewRefs { GpuMapRef view_refs[]; };
layout(std430, set = LFM_SET_SCENE, binding = LFM_BINDING_DRAW_TRIANGLES) readonly buffer DrawTriangles { uint draw_triangles[]; };
layout(std430, set = LFM_SET_SCENE, binding = LFM_BINDING_ATLAS_TEXEL_SIZE) readonly buffer AtlasTexelSize { vec2 atlas_texel_size[]; };
#if LFM_REFLECT
layout(std430, set = LFM_SET_SCENE, binding = LFM_BINDING_NORMALS) readonly buffer Normals { vec4 normals[]; };
#endif
layout(std430, push_constant) uniform Push { GpuPush push; };

// The interface. On lavapipe a fragment's storage-buffer reads are per-lane gathers and cost
// more than its texture fetches, so the vertex stage resolves every table lookup: the fragment
// stage of the diffuse and term passes reads only these varyings and its two samplers.
// Coordinates are sampler coordinates (texels / atlas size); a corner's surface coordinate is
// affine in the barycentrics, so interpolating it per vertex is the lookup of
// docs/light-field-maps.md up to rounding. The view lookup clamps the XY point first, so it stays
// in the fragment: uv = view_map.xy + clamp(XY, −1, 1) · view_map.zw.
#ifdef LFM_VERTEX_STAGE
#define LFM_VARYING out
#else
#define LFM_VARYING in
#endif
layout(location = 0) LFM_VARYING vec2 v_surface_uv[3];          // term pass, per corner
// XY point in each corner's frame of the direction the term's view maps are addressed by: in the
// term pass the drawn term's (view or reflected direction), in the fused pass the view direction.
layout(location = 3) LFM_VARYING vec2 v_view_xy[3];
layout(location = 6) LFM_VARYING vec2 v_diffuse_uv;             // diffuse pass
layout(location = 7) LFM_VARYING vec2 v_barycentric;            // (b1, b2), fused pass
layout(location = 8) flat LFM_VARYING uint v_triangle;          // fused pass
layout(location = 9) flat LFM_VARYING vec4 v_view_map[3];       // term pass: view lookup offset, scale
// Decoding (stored × scale + bias), per corner; all 0 for a corner the draw does not cover, so
// it adds 0 without a branch.
layout(location = 12) flat LFM_VARYING vec3 v_surface_scale[3];
layout(location = 15) flat LFM_VARYING vec3 v_surface_bias[3];
layout(location = 18) flat LFM_VARYING vec3 v_view_scale[3];
layout(location = 21) flat LFM_VARYING vec3 v_view_bias[3];
layout(location = 24) flat LFM_VARYING vec3 v_diffuse_scale;    // 0 for a triangle without a diffuse map
layout(location = 25) flat LFM_VARYING vec3 v_diffuse_bias;
#if LFM_REFLECT
// Fused pass: the reflected direction's XY point in each corner's frame, for the reflected terms
// (a term pass draws one term and puts its own parameterisation's points in v_view_xy).
layout(location = 26) LFM_VARYING vec2 v_reflected_xy[3];
#endif

// Bilinear lookup of docs/light-field-maps.md through the sampler (VK_FILTER_LINEAR, no mips,
// clamp to edge) at map coordinates uv, decoded with the tile's scale/bias after filtering, as the
// CPU decoder does.
vec3 decodeMap(GpuMapRef ref, vec3 stored) { return stored * ref.scale.rgb + ref.bias.rgb; }
vec2 texelOf(GpuMapRef ref, vec2 uv) { return ref.origin + uv * ref.node_scale; }

#if LFM_REFLECT
// TERM view_parameterisation 1 for term `term` (GpuPush.reflected_terms_*).
bool termReflects(uint term) {
  const uint bits = term < 32u ? push.reflected_terms_low : push.reflected_terms_high;
  return ((bits >> (term & 31u)) & 1u) != 0u;
}
#endif
