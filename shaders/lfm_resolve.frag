#version 450
#extension GL_GOOGLE_include_directive : require
// Resolve: accumulated linear radiance × exposure; the sRGB attachment encodes on write.
#include "lfm_layout.h"

layout(set = 0, binding = LFM_BINDING_ACCUMULATION) uniform sampler2D accumulation;
layout(std430, push_constant) uniform Push { GpuPush push; };
layout(location = 0) out vec4 out_colour;

void main() {
  const vec4 radiance = texelFetch(accumulation, ivec2(gl_FragCoord.xy), 0);
  out_colour = vec4(radiance.rgb * push.exposure, radiance.a);
}
