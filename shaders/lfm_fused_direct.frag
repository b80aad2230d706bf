#version 450
#extension GL_GOOGLE_include_directive : require
// Fused mode with direct bindings: diffuse layer plus terms 0 … push.term_count − 1 in one pass,
// for files whose every term reads one surface and one view atlas (renderer/direct_atlases.h).
// Each term's pair has its own slot, so every fetch names its sampler by a constant: no switch
// (lfm_all_atlases.glsl) and no indexing feature. Same arithmetic as lfm_fused.frag, term by term.
// The term count is a specialisation constant (one pipeline per count), not a branch: lavapipe
// runs both sides of a branch under a lane mask, so a loop bounded at run time would cost every
// term it could reach; terms past a triangle's own count have no maps and add 0.
#include "lfm_scene.glsl"

layout(constant_id = LFM_DIRECT_TERMS_CONSTANT_ID) const uint kTerms = LFM_DIRECT_MAX_TERMS;

layout(set = LFM_SET_ATLASES, binding = LFM_BINDING_DIRECT_ATLASES) uniform sampler2D slots[LFM_DIRECT_SLOTS];

layout(location = 0) out vec4 out_radiance;

vec3 sampleMap(sampler2D atlas, GpuMapRef ref, vec2 uv) {
  return decodeMap(ref, textureLod(atlas, texelOf(ref, uv) / vec2(textureSize(atlas, 0)), 0.0).rgb);
}

// Corner j of term k, or 0 when either map is absent (then its slot may hold the placeholder).
vec3 cornerTerm(uint term, uint corner, uint vertex, vec2 xy, sampler2D surface_atlas, sampler2D view_atlas) {
  const GpuMapRef sref = surface_refs[(term * push.triangle_count + v_triangle) * 3u + corner];
  const GpuMapRef vref = view_refs[term * push.vertex_count + vertex];
  if (sref.atlas == LFM_NO_ATLAS || vref.atlas == LFM_NO_ATLAS) return vec3(0.0);
  const vec2 view_uv = clamp(xy, vec2(-1.0), vec2(1.0)) + vec2(1.0);
  return sampleMap(surface_atlas, sref, v_barycentric) * sampleMap(view_atlas, vref, view_uv);
}

// The term's XY points: of the view direction, or of the reflected one (TERM's
// view_parameterisation, a push-constant bit: a select, not a branch).
vec3 termSum(uint term, GpuTriangle t, sampler2D surface_atlas, sampler2D view_atlas) {
#if LFM_REFLECT
  const bool reflects = termReflects(term);
  return cornerTerm(term, 0u, t.v0, reflects ? v_reflected_xy[0] : v_view_xy[0], surface_atlas, view_atlas) +
         cornerTerm(term, 1u, t.v1, reflects ? v_reflected_xy[1] : v_view_xy[1], surface_atlas, view_atlas) +
         cornerTerm(term, 2u, t.v2, reflects ? v_reflected_xy[2] : v_view_xy[2], surface_atlas, view_atlas);
#else
  return cornerTerm(term, 0u, t.v0, v_view_xy[0], surface_atlas, view_atlas) +
         cornerTerm(term, 1u, t.v1, v_view_xy[1], surface_atlas, view_atlas) +
         cornerTerm(term, 2u, t.v2, v_view_xy[2], surface_atlas, view_atlas);
#endif
}

#if LFM_DIRECT_MAX_TERMS != 8
#error "main below adds one line per term: update it with LFM_DIRECT_MAX_TERMS"
#endif
// Term k's line: a constant slot pair, so the sampler is chosen at compile time; a constant
// condition, removed when the pipeline's kTerms is ≤ k.
#define LFM_ADD_TERM(k) if (kTerms > uint(k)) sum += termSum(uint(k), t, slots[1 + 2 * k], slots[2 + 2 * k])

void main() {
  // The diffuse layer as the diffuse pass computes it, from the vertex stage's varyings (a
  // per-fragment table read costs more on lavapipe than the whole diffuse layer).
  vec3 sum = textureLod(slots[0], v_diffuse_uv, 0.0).rgb * v_diffuse_scale + v_diffuse_bias;
  const GpuTriangle t = triangles[v_triangle];
  LFM_ADD_TERM(0);
  LFM_ADD_TERM(1);
  LFM_ADD_TERM(2);
  LFM_ADD_TERM(3);
  LFM_ADD_TERM(4);
  LFM_ADD_TERM(5);
  LFM_ADD_TERM(6);
  LFM_ADD_TERM(7);
  out_radiance = vec4(sum, 1.0);
}
