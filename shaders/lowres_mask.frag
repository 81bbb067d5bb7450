#version 460
// The temporal method at a reduced march scale: the motion mask on the reduced grid. Sample b is marched
// again where the motion mask has this light's bit (LowresPush::mode) at its sample pixel (common/lowres.glsl),
// because the sample is that pixel's value; the rest discard, so only those write the bit.
#extension GL_GOOGLE_include_directive : require
#include "common/shared_types.h"
#include "common/lowres.glsl"

layout(set = 0, binding = kBindingMotionMask) uniform usampler2D motionMask;
layout(push_constant) uniform Push { LowresPush push; };

void main() {
    ivec2 p = lowresSamplePixel(ivec2(gl_FragCoord.xy), int(push.scale), ivec2(push.width, push.height));
    if ((texelFetch(motionMask, p, 0).r & push.mode) == 0u) discard;
}
