#version 460
// Depth of alpha-masked casters from the light, with their texture coordinates for the alpha test
// (opaque casters use shadow_map.vert without a fragment shader).
#extension GL_GOOGLE_include_directive : require
#include "common/frame.glsl"
#define TAVS_MATERIAL_VERTEX
#include "common/material.glsl"

layout(location = 0) in vec3 inPosition;
layout(push_constant) uniform Push { DrawPush draw; };
layout(location = 0) out vec2 uv;

void main() {
    uv = vertexTexcoord(draw);
    vec4 world = draw.model * vec4(inPosition, 1.0);
    if (frame.lightPos.w == float(kLightPoint))  // relative to the light, as pointShadowCoord (frame.glsl) looks it up
        gl_Position = frame.lightFaceProjFromLight[draw.flags.z] * vec4(world.xyz - frame.lightPos.xyz, 1.0);
    else
        gl_Position = frame.lightViewProj * world;
}
