// The fused pass's corner products S_kj(b) ⊙ V_kj(XY_j) (docs/light-field-maps.md, step 3), read
// from the tables per fragment. The including shader defines sampleSurfaceMap and sampleViewMap.

// Corner j of term k, or 0 when either map is absent.
vec3 cornerTerm(uint term, uint corner, vec2 xy) {
  const GpuMapRef sref = surface_refs[(term * push.triangle_count + v_triangle) * 3u + corner];
  const GpuTriangle t = triangles[v_triangle];
  const uint vertex = corner == 0u ? t.v0 : (corner == 1u ? t.v1 : t.v2);
  const GpuMapRef vref = view_refs[term * push.vertex_count + vertex];
  if (sref.atlas == LFM_NO_ATLAS || vref.atlas == LFM_NO_ATLAS) return vec3(0.0);
  const vec2 view_uv = clamp(xy, vec2(-1.0), vec2(1.0)) + vec2(1.0);
  return sampleSurfaceMap(sref, v_barycentric) * sampleViewMap(vref, view_uv);
}

// The term's XY points: of the view direction, or of the reflected one (a select, not a branch).
vec3 termSum(uint term) {
#if LFM_REFLECT
  const bool reflects = termReflects(term);
  return cornerTerm(term, 0u, reflects ? v_reflected_xy[0] : v_view_xy[0]) +
         cornerTerm(term, 1u, reflects ? v_reflected_xy[1] : v_view_xy[1]) +
         cornerTerm(term, 2u, reflects ? v_reflected_xy[2] : v_view_xy[2]);
#else
  return cornerTerm(term, 0u, v_view_xy[0]) + cornerTerm(term, 1u, v_view_xy[1]) + cornerTerm(term, 2u, v_view_xy[2]);
#endif
}
