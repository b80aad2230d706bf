#version 450
#extension GL_GOOGLE_include_directive : require
// Fused mode: diffuse layer plus terms 0 … push.term_count − 1 in one pass, every atlas bound; the
// comparison mode, so it reads the tables per fragment.
#include "lfm_scene.glsl"
#include "lfm_all_atlases.glsl"
#include "lfm_term.glsl"

layout(location = 0) out vec4 out_radiance;

void main() {
  const GpuMapRef dref = diffuse_refs[v_triangle];
  vec3 sum = dref.atlas == LFM_NO_ATLAS ? vec3(0.0) : sampleSurfaceMap(dref, v_barycentric);
  const uint terms = min(push.term_count, triangles[v_triangle].term_count);
  for (uint k = 0u; k < terms; ++k) sum += termSum(k);
  out_radiance = vec4(sum, 1.0);
}
