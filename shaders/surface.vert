#version 460
#extension GL_GOOGLE_include_directive : require
#include "common/frame.glsl"
#define TAVS_MATERIAL_VERTEX
#include "common/material.glsl"

layout(location = 0) in vec3 inPosition;
layout(location = 1) in vec3 inNormal;
layout(push_constant) uniform Push { DrawPush draw; };
layout(location = 0) out vec3 worldPos;
layout(location = 1) out vec3 worldNormal;
layout(location = 2) out vec2 uv;

void main() {
    // precise (no contraction into FMAs), with the identical expression in surface.vert and
    // motion_mask.vert: both produce bit-identical positions, so the mask's footprint is this coverage.
    precise vec4 wp = draw.model * vec4(inPosition, 1.0);
    precise vec4 clip = frame.viewProj * wp;
    worldPos = wp.xyz;
    worldNormal = transpose(inverse(mat3(draw.model))) * inNormal;
    uv = vertexTexcoord(draw);
    gl_Position = clip;
}
