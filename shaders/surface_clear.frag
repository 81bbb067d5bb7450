#version 460
// Resets a masked pixel of the persistent surface images to the unmasked pass's clear values (no
// radiance; the camera's far distance) before the meshes are drawn into it again.
#extension GL_GOOGLE_include_directive : require
#include "common/frame.glsl"

layout(early_fragment_tests) in;
layout(location = 0) out vec4 outRadiance;
layout(location = 1) out float outDistance;

void main() {
    outRadiance = vec4(0.0);
    outDistance = frame.cameraPos.w;
}
