#version 450
// Overlay text: one instance per rectangle (renderer/present_target.h's OverlayRect: pixel corners
// x0, y0, x1, y1 from the top-left, then a linear RGBA colour), two triangles each. The instance
// attributes' offsets and the push constant are fixed by present_target.cpp's static_asserts.
layout(location = 0) in vec4 rect;
layout(location = 1) in vec4 colour;
layout(push_constant) uniform Push { vec2 target_size; } push;  // pixels
layout(location = 0) out vec4 v_colour;

const vec2 kCorners[6] = vec2[6](vec2(0, 0), vec2(1, 0), vec2(0, 1), vec2(0, 1), vec2(1, 0), vec2(1, 1));

void main() {
  const vec2 pixel = mix(rect.xy, rect.zw, kCorners[gl_VertexIndex]);
  // Vulkan clip space has y down, like pixel rows.
  gl_Position = vec4(pixel / push.target_size * 2.0 - 1.0, 0.0, 1.0);
  v_colour = colour;
}
