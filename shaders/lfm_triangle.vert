#version 450
#extension GL_GOOGLE_include_directive : require
// Every scene pass draws a list of triangle ids (SceneTables' draw lists, LFM_BINDING_DRAW_TRIANGLES)
// without an index buffer: vertex 3i + c is corner c of the list's triangle i, so each vertex can
// read its triangle's three corner frames and maps. It computes the interface of lfm_scene.glsl:
// the XY-map point of this vertex's view direction (or of its reflection about the vertex normal,
// for reflected terms) in each corner's frame (Eq. 5.2; docs/light-field-maps.md "Evaluating the
// approximation", step 1, and "Reflected view maps") and, per pass, the sampler
// coordinates and decoding the fragment stage needs. Every scene pass uses this shader, and the
// position is `precise` (no FMA contraction that could differ between pipelines), so the depth
// EQUAL of the term passes meets bit-identical positions. (`invariant gl_Position` says the same
// but glslang puts the decoration on a block member, which the validation layer's SPIR-V checker
// rejects.)
#define LFM_VERTEX_STAGE
#include "lfm_scene.glsl"

vec2 xyIn(uint vertex, vec3 direction) {
  return vec2(dot(direction, vertices[vertex].tangent.xyz), dot(direction, vertices[vertex].bitangent.xyz));
}

// 1 / atlas size; 0 for LFM_NO_ATLAS (never read out of bounds, whichever side of a ?: runs).
vec2 texelSize(uint atlas) { return atlas < uint(atlas_texel_size.length()) ? atlas_texel_size[atlas] : vec2(0.0); }

// Sampler coordinate of map coordinate `uv` (docs/light-field-maps.md's lookup / atlas size).
vec2 samplerCoordinate(GpuMapRef ref, vec2 uv) { return texelOf(ref, uv) * texelSize(ref.atlas); }

void diffuseOutputs(uint triangle, vec2 b) {
  const GpuMapRef ref = diffuse_refs[triangle];
  const bool mapped = ref.atlas != LFM_NO_ATLAS;
  v_diffuse_uv = mapped ? samplerCoordinate(ref, b) : vec2(0.0);
  v_diffuse_scale = mapped ? ref.scale.rgb : vec3(0.0);
  v_diffuse_bias = mapped ? ref.bias.rgb : vec3(0.0);
}

// Term push.term of corner j, or zeros when either map is absent or lies outside the draw's pair.
void cornerOutputs(uint triangle, uint j, uint vertex, vec2 b) {
  const GpuMapRef sref = surface_refs[(push.term * push.triangle_count + triangle) * 3u + j];
  const GpuMapRef vref = view_refs[push.term * push.vertex_count + vertex];
  // LFM_NO_ATLAS never equals a drawn pair's atlas.
  const bool drawn = sref.atlas == push.surface_atlas && vref.atlas == push.view_atlas;
  v_surface_uv[j] = drawn ? samplerCoordinate(sref, b) : vec2(0.0);
  v_surface_scale[j] = drawn ? sref.scale.rgb : vec3(0.0);
  v_surface_bias[j] = drawn ? sref.bias.rgb : vec3(0.0);
  // texel = origin + (clamp(XY) + 1) · node_scale, split into a constant and a factor of clamp(XY).
  const vec2 size = drawn ? texelSize(vref.atlas) : vec2(0.0);
  v_view_map[j] = vec4((vref.origin + vref.node_scale) * size, vref.node_scale * size);
  v_view_scale[j] = drawn ? vref.scale.rgb : vec3(0.0);
  v_view_bias[j] = drawn ? vref.bias.rgb : vec3(0.0);
}

void main() {
  const uint triangle = draw_triangles[uint(gl_VertexIndex) / 3u];
  const uint corner = uint(gl_VertexIndex) % 3u;
  const GpuTriangle t = triangles[triangle];
  const uint corners[3] = uint[3](t.v0, t.v1, t.v2);
  const vec3 p = vertices[corners[corner]].position.xyz;

  const vec3 to_eye = push.eye.xyz - p;
  const float len = length(to_eye);
  const vec3 direction = len > 0.0 ? to_eye / len : vec3(0.0);  // eye on the vertex: XY 0
#if LFM_REFLECT
  // Reflected about this vertex's normal, which is what the normal interpolated at the point
  // equals at this corner (docs/light-field-maps.md, "Reflected view maps"); written as the CPU
  // decoder writes it, 2 (n · d) n − d.
  const vec3 n = normals[corners[corner]].xyz;
  const vec3 reflected = 2.0 * dot(n, direction) * n - direction;
  const bool term_reflects = push.pass == LFM_PASS_TERM && termReflects(push.term);
  for (uint j = 0u; j < 3u; ++j) {
    v_view_xy[j] = xyIn(corners[j], term_reflects ? reflected : direction);
    v_reflected_xy[j] = push.pass == LFM_PASS_FUSED ? xyIn(corners[j], reflected) : vec2(0.0);
  }
#else
  for (uint j = 0u; j < 3u; ++j) v_view_xy[j] = xyIn(corners[j], direction);
#endif
  const vec2 b = vec2(corner == 1u ? 1.0 : 0.0, corner == 2u ? 1.0 : 0.0);
  v_barycentric = b;
  v_triangle = triangle;

  diffuseOutputs(triangle, b);
  for (uint j = 0u; j < 3u; ++j) {
    if (push.pass == LFM_PASS_TERM) {
      cornerOutputs(triangle, j, corners[j], b);
    } else {  // the tables may hold no term at all: read none
      v_surface_uv[j] = vec2(0.0);
      v_view_map[j] = vec4(0.0);
      v_surface_scale[j] = v_surface_bias[j] = v_view_scale[j] = v_view_bias[j] = vec3(0.0);
    }
  }
  precise vec4 clip = push.clip_from_world * vec4(p, 1.0);
  gl_Position = clip;
}
