#version 460
// The shadow map's min/max pyramid (layout and keys: common/shadow_minmax.glsl). Dispatched once per
// level: level 0 reduces the 2x2 bilinear footprints of the depth map, level k the 2x2 texels of level k-1.
// A dispatch writes one rectangle of its level (all of it, or what a change of the map can have touched).
#extension GL_GOOGLE_include_directive : require
#include "common/shared_types.h"
#include "common/shadow_minmax.glsl"

layout(local_size_x = 8, local_size_y = 8) in;
layout(set = 0, binding = kBindingShadowDepth) uniform sampler2D shadowDepth;
layout(set = 0, binding = kBindingOutput, rg32f) uniform image2D pyramid;
layout(push_constant) uniform Push { MinMaxPush push; };

float depthKey(ivec2 t, ivec2 size) {
    float sign = push.reversedZ != 0u ? -1.0 : 1.0;
    bool inside = all(greaterThanEqual(t, ivec2(0))) && all(lessThan(t, size));
    float d = inside ? texelFetch(shadowDepth, t, 0).r : (push.reversedZ != 0u ? 0.0 : 1.0);  // border colour
    return sign * d;
}

void main() {
    ivec2 size = textureSize(shadowDepth, 0);
    ivec2 size0 = size + 1;
    int k = int(push.level);
    ivec2 p = ivec2(push.firstX, push.firstY) + ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThan(p, ivec2(push.lastX, push.lastY))) || any(greaterThanEqual(p, minmaxLevelSize(size0, k)))) return;
    vec2 mm;
    if (k == 0) {
        float a = depthKey(p - ivec2(1, 1), size), b = depthKey(p - ivec2(0, 1), size);
        float c = depthKey(p - ivec2(1, 0), size), d = depthKey(p, size);
        mm = vec2(min(min(a, b), min(c, d)), max(max(a, b), max(c, d)));
    } else {
        ivec2 below = minmaxLevelSize(size0, k - 1), from = minmaxLevelOrigin(size0, k - 1);
        ivec2 q = 2 * p, q1 = min(q + 1, below - 1);
        mm = imageLoad(pyramid, from + q).rg;
        mm = minmaxCombine(mm, imageLoad(pyramid, from + ivec2(q1.x, q.y)).rg);
        mm = minmaxCombine(mm, imageLoad(pyramid, from + ivec2(q.x, q1.y)).rg);
        mm = minmaxCombine(mm, imageLoad(pyramid, from + q1).rg);
    }
    imageStore(pyramid, minmaxLevelOrigin(size0, k) + p, vec4(mm, 0.0, 0.0));
}
