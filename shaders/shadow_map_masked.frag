#version 460
// The alpha test of alpha-masked casters in the shadow map: a discarded fragment lets the light through.
#extension GL_GOOGLE_include_directive : require
#include "common/shared_types.h"
#include "common/material.glsl"

layout(push_constant) uniform Push { DrawPush draw; };
layout(location = 0) in vec2 uv;

void main() {
    if (alphaMasked(draw, baseColor(draw, uv).a)) discard;
}
