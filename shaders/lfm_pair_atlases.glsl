// The atlas pair of a diffuse or term draw (set 1).
layout(set = LFM_SET_ATLASES, binding = LFM_BINDING_SURFACE_ATLAS) uniform sampler2D surface_atlas;
layout(set = LFM_SET_ATLASES, binding = LFM_BINDING_VIEW_ATLAS) uniform sampler2D view_atlas;
