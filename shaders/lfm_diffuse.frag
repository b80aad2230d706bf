#version 450
#extension GL_GOOGLE_include_directive : require
// Diffuse pass: the triangle's pre-summed base layer (black without a diffuse map: its decoding
// is 0); alpha 1 marks coverage.
#include "lfm_scene.glsl"
#include "lfm_pair_atlases.glsl"

layout(location = 0) out vec4 out_radiance;

void main() {
  const vec3 stored = textureLod(surface_atlas, v_diffuse_uv, 0.0).rgb;
  out_radiance = vec4(stored * v_diffuse_scale + v_diffuse_bias, 1.0);
}
