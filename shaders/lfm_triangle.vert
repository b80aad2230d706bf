#version 450
#extension GL_GOOGLE_include_directive : require
// Non-indexed: vertex 3t + c is corner c of triangle t, so each vertex can read its triangle's
// three corner frames. Outputs, interpolated perspective-correctly: (b1, b2) and the XY-map point
// of this vertex's view direction in each corner's frame (Eq. 5.2; docs/light-field-maps.md
// "Evaluating the approximation", step 1). Every scene pass uses this shader, and the position is
// `precise` (no FMA contraction that could differ between pipelines), so the depth EQUAL of the
// term passes meets bit-identical positions. (`invariant gl_Position` says the same but glslang
// puts the decoration on a block member, which the validation layer's SPIR-V checker rejects.)
#include "lfm_scene.glsl"

layout(location = 0) out vec2 out_barycentric;
layout(location = 1) out vec2 out_xy0;
layout(location = 2) out vec2 out_xy1;
layout(location = 3) out vec2 out_xy2;
layout(location = 4) flat out uint out_triangle;

vec2 xyIn(uint vertex, vec3 direction) {
  return vec2(dot(direction, vertices[vertex].tangent.xyz), dot(direction, vertices[vertex].bitangent.xyz));
}

void main() {
  const uint triangle = uint(gl_VertexIndex) / 3u;
  const uint corner = uint(gl_VertexIndex) % 3u;
  const GpuTriangle t = triangles[triangle];
  const uint vertex = corner == 0u ? t.v0 : (corner == 1u ? t.v1 : t.v2);
  const vec3 p = vertices[vertex].position.xyz;

  const vec3 to_eye = push.eye.xyz - p;
  const float len = length(to_eye);
  const vec3 direction = len > 0.0 ? to_eye / len : vec3(0.0);  // eye on the vertex: XY 0
  out_xy0 = xyIn(t.v0, direction);
  out_xy1 = xyIn(t.v1, direction);
  out_xy2 = xyIn(t.v2, direction);
  out_barycentric = vec2(corner == 1u ? 1.0 : 0.0, corner == 2u ? 1.0 : 0.0);
  out_triangle = triangle;

  // A triangle this draw does not cover (too few terms, or its diffuse map in another atlas)
  // collapses outside the clip volume.
  bool drawn = t.term_count >= push.min_term_count;
  if (push.diffuse_atlas != LFM_ANY_ATLAS) {
    const uint atlas = diffuse_refs[triangle].atlas;
    drawn = drawn && (atlas == push.diffuse_atlas || (atlas == LFM_NO_ATLAS && push.draw_unmapped != 0u));
  }
  precise vec4 clip = push.clip_from_world * vec4(p, 1.0);
  gl_Position = drawn ? clip : vec4(2.0, 2.0, 2.0, 1.0);
}
