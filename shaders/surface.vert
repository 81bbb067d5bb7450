#version 460
#extension GL_GOOGLE_include_directive : require
#include "common/frame.glsl"

layout(location = 0) in vec3 inPosition;
layout(location = 1) in vec3 inNormal;
layout(push_constant) uniform Push { DrawPush draw; };
layout(location = 0) out vec3 worldPos;
layout(location = 1) out vec3 worldNormal;

void main() {
    vec4 wp = draw.model * vec4(inPosition, 1.0);
    worldPos = wp.xyz;
    worldNormal = transpose(inverse(mat3(draw.model))) * inNormal;
    gl_Position = frame.viewProj * wp;
}
