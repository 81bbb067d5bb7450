#version 460
// The motion mask's refresh band (differential re-marching, docs/temporal.md): one quad covering exactly
// the pixel centres of rows push.first .. push.first + push.count - 1, so that those pixels are marched
// whole this frame. Six vertices, no vertex input; stencil only, no fragment shader.
#extension GL_GOOGLE_include_directive : require
#include "common/frame.glsl"

layout(push_constant) uniform Push { MaskRowsPush rows; };

void main() {
    int corner = gl_VertexIndex % 6;  // two triangles: (0, 0) (1, 0) (0, 1) and (1, 0) (1, 1) (0, 1)
    const ivec2 kCorner[6] = ivec2[6](ivec2(0, 0), ivec2(1, 0), ivec2(0, 1), ivec2(1, 0), ivec2(1, 1), ivec2(0, 1));
    ivec2 c = kCorner[corner];
    // The band's edges lie on pixel edges: centres row + 0.5 of its rows inside, no other.
    float y = float(rows.first + uint(c.y) * rows.count) * frame.screen.w * 2.0 - 1.0;
    gl_Position = vec4(float(c.x) * 2.0 - 1.0, y, 0.5, 1.0);
}
