#version 460
// combine.comp's sum for the motion mask's pixels only (stencil-tested before the shader runs): every
// other pixel keeps the beauty of the frame before, whose surface and scatter it still has.
#extension GL_GOOGLE_include_directive : require
#include "common/shared_types.h"

layout(early_fragment_tests) in;
layout(set = 0, binding = kBindingSurfaceImage, rgba32f) uniform readonly image2D surfaceImage;
layout(set = 0, binding = kBindingScatterImage, rgba32f) uniform readonly image2D scatterImage;
layout(location = 0) out vec4 beauty;

void main() {
    ivec2 p = ivec2(gl_FragCoord.xy);
    vec3 c = imageLoad(surfaceImage, p).rgb;
    c += imageLoad(scatterImage, p).rgb;
    if (any(isnan(c)) || any(isinf(c))) c = vec3(0.0);
    beauty = vec4(c, 1.0);
}
