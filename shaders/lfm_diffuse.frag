#version 450
#extension GL_GOOGLE_include_directive : require
// Diffuse pass: the triangle's pre-summed base layer; alpha 1 marks coverage.
#include "lfm_scene.glsl"
#include "lfm_pair_atlases.glsl"

// The XY inputs are unused but declared, so that the interface matches the vertex stage's.
layout(location = 0) in vec2 in_barycentric;
layout(location = 1) in vec2 in_xy0;
layout(location = 2) in vec2 in_xy1;
layout(location = 3) in vec2 in_xy2;
layout(location = 4) flat in uint in_triangle;
layout(location = 0) out vec4 out_radiance;

void main() {
  const GpuMapRef ref = diffuse_refs[in_triangle];
  const vec3 rgb = ref.atlas == LFM_NO_ATLAS ? vec3(0.0) : sampleSurfaceMap(ref, in_barycentric);
  out_radiance = vec4(rgb, 1.0);
}
