// Every atlas of the file (set 1 of the fused pass). The atlas varies per triangle, and without
// non-uniform indexing a sampler array may only be indexed by constants: hence the switch, whose
// case count must equal LFM_FUSED_MAX_ATLASES.
#if LFM_FUSED_MAX_ATLASES != 24
#error "sampleAtlas below has one case per atlas: update it with LFM_FUSED_MAX_ATLASES"
#endif

layout(set = LFM_SET_ATLASES, binding = LFM_BINDING_ALL_ATLASES) uniform sampler2D atlases[LFM_FUSED_MAX_ATLASES];

vec3 sampleAtlas(uint atlas, vec2 texel) {
  switch (atlas) {
    case 0u: return textureLod(atlases[0], texel / vec2(textureSize(atlases[0], 0)), 0.0).rgb;
    case 1u: return textureLod(atlases[1], texel / vec2(textureSize(atlases[1], 0)), 0.0).rgb;
    case 2u: return textureLod(atlases[2], texel / vec2(textureSize(atlases[2], 0)), 0.0).rgb;
    case 3u: return textureLod(atlases[3], texel / vec2(textureSize(atlases[3], 0)), 0.0).rgb;
    case 4u: return textureLod(atlases[4], texel / vec2(textureSize(atlases[4], 0)), 0.0).rgb;
    case 5u: return textureLod(atlases[5], texel / vec2(textureSize(atlases[5], 0)), 0.0).rgb;
    case 6u: return textureLod(atlases[6], texel / vec2(textureSize(atlases[6], 0)), 0.0).rgb;
    case 7u: return textureLod(atlases[7], texel / vec2(textureSize(atlases[7], 0)), 0.0).rgb;
    case 8u: return textureLod(atlases[8], texel / vec2(textureSize(atlases[8], 0)), 0.0).rgb;
    case 9u: return textureLod(atlases[9], texel / vec2(textureSize(atlases[9], 0)), 0.0).rgb;
    case 10u: return textureLod(atlases[10], texel / vec2(textureSize(atlases[10], 0)), 0.0).rgb;
    case 11u: return textureLod(atlases[11], texel / vec2(textureSize(atlases[11], 0)), 0.0).rgb;
    case 12u: return textureLod(atlases[12], texel / vec2(textureSize(atlases[12], 0)), 0.0).rgb;
    case 13u: return textureLod(atlases[13], texel / vec2(textureSize(atlases[13], 0)), 0.0).rgb;
    case 14u: return textureLod(atlases[14], texel / vec2(textureSize(atlases[14], 0)), 0.0).rgb;
    case 15u: return textureLod(atlases[15], texel / vec2(textureSize(atlases[15], 0)), 0.0).rgb;
    case 16u: return textureLod(atlases[16], texel / vec2(textureSize(atlases[16], 0)), 0.0).rgb;
    case 17u: return textureLod(atlases[17], texel / vec2(textureSize(atlases[17], 0)), 0.0).rgb;
    case 18u: return textureLod(atlases[18], texel / vec2(textureSize(atlases[18], 0)), 0.0).rgb;
    case 19u: return textureLod(atlases[19], texel / vec2(textureSize(atlases[19], 0)), 0.0).rgb;
    case 20u: return textureLod(atlases[20], texel / vec2(textureSize(atlases[20], 0)), 0.0).rgb;
    case 21u: return textureLod(atlases[21], texel / vec2(textureSize(atlases[21], 0)), 0.0).rgb;
    case 22u: return textureLod(atlases[22], texel / vec2(textureSize(atlases[22], 0)), 0.0).rgb;
    case 23u: return textureLod(atlases[23], texel / vec2(textureSize(atlases[23], 0)), 0.0).rgb;
    default: return vec3(0.0);
  }
}

vec3 sampleSurfaceMap(GpuMapRef ref, vec2 uv) { return decodeMap(ref, sampleAtlas(ref.atlas, texelOf(ref, uv))); }
vec3 sampleViewMap(GpuMapRef ref, vec2 uv) { return decodeMap(ref, sampleAtlas(ref.atlas, texelOf(ref, uv))); }
