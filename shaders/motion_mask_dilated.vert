#version 460
// Motion mask, a high-polygon mover's footprint from its proxy (passes/proxy_footprint.h): the proxy's
// vertex at one pose, its projection scaled about footprint.dilation.xy (NDC) by footprint.dilation.z, so
// the drawn footprint holds the mover's with a margin of pixels.
#extension GL_GOOGLE_include_directive : require
#include "common/frame.glsl"

layout(location = 0) in vec3 inPosition;
layout(push_constant) uniform Push { FootprintPush footprint; };

void main() {
    vec4 clip = frame.viewProj * (footprint.model * vec4(inPosition, 1.0));
    // ndc -> centre + (ndc - centre) * scale, in clip space (w > 0: passes::proxyFootprint checks it).
    vec2 centre = footprint.dilation.xy * clip.w;
    clip.xy = centre + (clip.xy - centre) * footprint.dilation.z;
    gl_Position = clip;
}
