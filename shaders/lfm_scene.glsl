// Descriptor set and push constants of the scene passes, and the map lookup of
// docs/light-field-maps.md. Included by every scene-pass shader.
#include "lfm_layout.h"

layout(std430, set = LFM_SET_SCENE, binding = LFM_BINDING_VERTICES) readonly buffer Vertices { GpuVertex vertices[]; };
layout(std430, set = LFM_SET_SCENE, binding = LFM_BINDING_TRIANGLES) readonly buffer Triangles { GpuTriangle triangles[]; };
layout(std430, set = LFM_SET_SCENE, binding = LFM_BINDING_DIFFUSE_REFS) readonly buffer DiffuseRefs { GpuMapRef diffuse_refs[]; };
layout(std430, set = LFM_SET_SCENE, binding = LFM_BINDING_SURFACE_REFS) readonly buffer SurfaceRefs { GpuMapRef surface_refs[]; };
layout(std430, set = LFM_SET_SCENE, binding = LFM_BINDING_VIEW_REFS) readonly buffer ViewRefs { GpuMapRef view_refs[]; };
layout(std430, push_constant) uniform Push { GpuPush push; };

// Bilinear lookup of docs/light-field-maps.md through the sampler (VK_FILTER_LINEAR, no mips,
// clamp to edge) at map coordinates uv, decoded with the tile's scale/bias after filtering, as the
// CPU decoder does.
vec3 decodeMap(GpuMapRef ref, vec3 stored) { return stored * ref.scale.rgb + ref.bias.rgb; }
vec2 texelOf(GpuMapRef ref, vec2 uv) { return ref.origin + uv * ref.node_scale; }
