#version 450
#extension GL_GOOGLE_include_directive : require
// Term pass (multi-pass mode): term push.term of the corners whose maps lie in the pass's atlas
// pair, S_kj(b) ⊙ V_kj(XY_j) summed over the corners (docs/light-field-maps.md, step 3) and added
// (ONE, ONE) into the accumulation image; alpha adds 0. Corners the draw does not cover have
// decoding 0 (lfm_triangle.vert), so all three are evaluated without branches.
#include "lfm_scene.glsl"
#include "lfm_pair_atlases.glsl"

layout(location = 0) out vec4 out_radiance;

vec3 cornerTerm(uint j) {
  const vec3 surface = textureLod(surface_atlas, v_surface_uv[j], 0.0).rgb * v_surface_scale[j] + v_surface_bias[j];
  const vec2 view_uv = v_view_map[j].xy + clamp(v_view_xy[j], vec2(-1.0), vec2(1.0)) * v_view_map[j].zw;
  const vec3 view = textureLod(view_atlas, view_uv, 0.0).rgb * v_view_scale[j] + v_view_bias[j];
  return surface * view;
}

void main() { out_radiance = vec4(cornerTerm(0u) + cornerTerm(1u) + cornerTerm(2u), 0.0); }
