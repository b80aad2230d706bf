// One term's corner products S_kj(b) ⊙ V_kj(XY_j) (docs/light-field-maps.md, step 3). The
// including shader defines sampleSurfaceMap, sampleViewMap and drawsCorner.

layout(location = 0) in vec2 in_barycentric;
layout(location = 1) in vec2 in_xy0;
layout(location = 2) in vec2 in_xy1;
layout(location = 3) in vec2 in_xy2;
layout(location = 4) flat in uint in_triangle;

// Corner j of term k, or 0 when either map is absent or the draw does not cover it.
vec3 cornerTerm(uint term, uint corner, vec2 xy) {
  const GpuMapRef sref = surface_refs[(term * push.triangle_count + in_triangle) * 3u + corner];
  const GpuTriangle t = triangles[in_triangle];
  const uint vertex = corner == 0u ? t.v0 : (corner == 1u ? t.v1 : t.v2);
  const GpuMapRef vref = view_refs[term * push.vertex_count + vertex];
  if (sref.atlas == LFM_NO_ATLAS || vref.atlas == LFM_NO_ATLAS || !drawsCorner(sref, vref)) return vec3(0.0);
  const vec2 view_uv = clamp(xy, vec2(-1.0), vec2(1.0)) + vec2(1.0);
  return sampleSurfaceMap(sref, in_barycentric) * sampleViewMap(vref, view_uv);
}

vec3 termSum(uint term) {
  return cornerTerm(term, 0u, in_xy0) + cornerTerm(term, 1u, in_xy1) + cornerTerm(term, 2u, in_xy2);
}
