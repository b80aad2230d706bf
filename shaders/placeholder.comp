#version 450
// Placeholder that proves the build rule (GLSL -> SPIR-V header in the build tree); the real
// passes arrive with the renderer.
layout(local_size_x = 64) in;
layout(std430, binding = 0) buffer Values { float values[]; };
layout(push_constant) uniform Push { float scale; } push;

void main() {
  uint i = gl_GlobalInvocationID.x;
  if (i < values.length()) values[i] *= push.scale;
}
