#version 450
// The example host's depth pre-pass: positions only, one MVP per draw.
layout(location = 0) in vec3 position;
layout(push_constant) uniform Push { mat4 mvp; } pc;
void main() { gl_Position = pc.mvp * vec4(position, 1.0); }
