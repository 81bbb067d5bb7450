#version 460
// The masked surface pass's clear: one triangle covering the screen at depth 1 (the far value the
// unmasked surface pass clears to), drawn with the stencil test so only masked pixels are reset.
void main() {
    vec2 uv = vec2((gl_VertexIndex << 1) & 2, gl_VertexIndex & 2);
    gl_Position = vec4(uv * 2.0 - 1.0, 1.0, 1.0);
}
