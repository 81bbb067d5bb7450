#version 460
// Shadow volumes, stage 1: object -> world. The geometry shader extrudes in world space.
#extension GL_GOOGLE_include_directive : require
#include "common/frame.glsl"

layout(location = 0) in vec3 inPosition;
layout(push_constant) uniform Push { DrawPush draw; };
layout(location = 0) out vec3 worldPos;

void main() {
    worldPos = (draw.model * vec4(inPosition, 1.0)).xyz;
}
