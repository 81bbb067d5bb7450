#version 460
// Depth of every shadow caster from the light (perspective for spot, orthographic for directional).
#extension GL_GOOGLE_include_directive : require
#include "common/frame.glsl"

layout(location = 0) in vec3 inPosition;
layout(push_constant) uniform Push { DrawPush draw; };

void main() {
    gl_Position = frame.lightViewProj * (draw.model * vec4(inPosition, 1.0));
}
