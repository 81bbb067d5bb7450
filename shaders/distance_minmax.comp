#version 460
// Reduced-resolution marching: per block of scale x scale pixels (clipped to the image), the minimum and
// maximum camera distance, which the refine rule compares (common/lowres.glsl).
#extension GL_GOOGLE_include_directive : require
#include "common/shared_types.h"

layout(local_size_x = 8, local_size_y = 8) in;
layout(set = 0, binding = kBindingSceneDepth) uniform sampler2D sceneDistance;
layout(set = 0, binding = kBindingOutput, rg32f) uniform writeonly image2D minMaxImage;
layout(push_constant) uniform Push { LowresPush push; };

void main() {
    ivec2 b = ivec2(gl_GlobalInvocationID.xy);
    int s = int(push.scale);
    ivec2 size = ivec2(push.width, push.height);
    ivec2 n = (size + s - 1) / s;
    if (b.x >= n.x || b.y >= n.y) return;
    ivec2 lo = b * s, hi = min(lo + s, size);
    float dmin = 3.0e38, dmax = 0.0;
    for (int y = lo.y; y < hi.y; ++y)
        for (int x = lo.x; x < hi.x; ++x) {
            float d = texelFetch(sceneDistance, ivec2(x, y), 0).r;
            dmin = min(dmin, d);
            dmax = max(dmax, d);
        }
    imageStore(minMaxImage, b, vec4(dmin, dmax, 0.0, 0.0));
}
