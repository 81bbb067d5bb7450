#version 460
// Depth of every shadow caster from the light (perspective for spot, orthographic for directional, for a
// point light the perspective of the cube face draw.flags.z, drawn into that face's tile of the atlas).
#extension GL_GOOGLE_include_directive : require
#include "common/frame.glsl"

layout(location = 0) in vec3 inPosition;
layout(push_constant) uniform Push { DrawPush draw; };

void main() {
    vec4 world = draw.model * vec4(inPosition, 1.0);
    if (frame.lightPos.w == float(kLightPoint))  // relative to the light, as pointShadowCoord (frame.glsl) looks it up
        gl_Position = frame.lightFaceProjFromLight[draw.flags.z] * vec4(world.xyz - frame.lightPos.xyz, 1.0);
    else
        gl_Position = frame.lightViewProj * world;
}
