#version 450
// (stub: being written)
layout(location = 0) out vec4 out_colour;
void main() { out_colour = vec4(1.0); }
