#version 450
// (stub: being written) overlay text quads
void main() { gl_Position = vec4(0.0); }
