#version 460
// The motion mask's refresh rows (differential re-marching, docs/temporal.md): one quad per row
// push.first + k * push.period, covering exactly that row of pixel centres, so that those pixels are
// marched whole this frame. Six vertices per row, no vertex input; stencil only, no fragment shader.
#extension GL_GOOGLE_include_directive : require
#include "common/frame.glsl"

layout(push_constant) uniform Push { MaskRowsPush rows; };

void main() {
    int row = int(rows.first + rows.period * uint(gl_VertexIndex / 6));
    int corner = gl_VertexIndex % 6;  // two triangles: (0, 0) (1, 0) (0, 1) and (1, 0) (1, 1) (0, 1)
    const ivec2 kCorner[6] = ivec2[6](ivec2(0, 0), ivec2(1, 0), ivec2(0, 1), ivec2(1, 0), ivec2(1, 1), ivec2(0, 1));
    ivec2 c = kCorner[corner];
    float y = float(row + c.y) * frame.screen.w * 2.0 - 1.0;  // row edges: centres row + 0.5 lie inside
    gl_Position = vec4(float(c.x) * 2.0 - 1.0, y, 0.5, 1.0);
}
