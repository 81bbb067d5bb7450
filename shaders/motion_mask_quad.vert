#version 460
// One quad of a mover's mask pyramid (passes/mask_pyramid.h): the motion mask's region of a convex caster
// as one polytope from the light, drawn instead of its slabs. Six vertices, no vertex input; stencil only,
// no fragment shader, depth test off and depth clamp on like the slabs.
#extension GL_GOOGLE_include_directive : require
#include "common/frame.glsl"

layout(push_constant) uniform Push { MaskQuadPush quad; };

void main() {
    const int kCorner[6] = int[6](0, 1, 2, 1, 3, 2);
    gl_Position = frame.viewProj * quad.corner[kCorner[gl_VertexIndex % 6]];
}
