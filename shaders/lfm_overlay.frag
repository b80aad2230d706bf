#version 450
// Overlay text: the rectangle's colour, alpha-blended over the frame by the pipeline; the sRGB
// attachment encodes it on write.
layout(location = 0) in vec4 v_colour;
layout(location = 0) out vec4 out_colour;

void main() { out_colour = v_colour; }
