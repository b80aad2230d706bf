// The atlas pair of a diffuse or term draw (set 1).
layout(set = LFM_SET_ATLASES, binding = LFM_BINDING_SURFACE_ATLAS) uniform sampler2D surface_atlas;
layout(set = LFM_SET_ATLASES, binding = LFM_BINDING_VIEW_ATLAS) uniform sampler2D view_atlas;

vec3 sampleSurfaceMap(GpuMapRef ref, vec2 uv) {
  const vec2 size = vec2(textureSize(surface_atlas, 0));
  return decodeMap(ref, textureLod(surface_atlas, texelOf(ref, uv) / size, 0.0).rgb);
}

vec3 sampleViewMap(GpuMapRef ref, vec2 uv) {
  const vec2 size = vec2(textureSize(view_atlas, 0));
  return decodeMap(ref, textureLod(view_atlas, texelOf(ref, uv) / size, 0.0).rgb);
}

// A corner adds in this draw only when both its maps lie in the bound pair.
bool drawsCorner(GpuMapRef sref, GpuMapRef vref) {
  return sref.atlas == push.surface_atlas && vref.atlas == push.view_atlas;
}
