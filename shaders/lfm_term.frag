#version 450
#extension GL_GOOGLE_include_directive : require
// Term pass (multi-pass mode): term push.term of the corners whose maps lie in the pass's atlas
// pair, added (ONE, ONE) into the accumulation image; alpha adds 0.
#include "lfm_scene.glsl"
#include "lfm_pair_atlases.glsl"
#include "lfm_term.glsl"

layout(location = 0) out vec4 out_radiance;

void main() { out_radiance = vec4(termSum(push.term), 0.0); }
