#version 460
// The shadow map's min/max pyramid (layout and keys: common/shadow_minmax.glsl). Dispatched once per
// level: the first dispatch (push.level 0) writes levels 0 and 1, level 0 reducing the 2x2 bilinear
// footprints of the depth map; each later one (level k >= 2) reduces the 2x2 texels of level k-1.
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
    // Level 0 is written together with level 1: p is a level-1 texel, and its four footprints 2p .. 2p + 1
    // come from the 3 x 3 texels 2p - 1 .. 2p + 1 (each texel read once instead of four times).
    if (any(greaterThan(p, ivec2(push.lastX, push.lastY))) || any(greaterThanEqual(p, minmaxLevelSize(size0, max(k, 1)))))
        return;
    vec2 mm;
    if (k == 0) {
        float key[9];
        for (int t = 0; t < 9; ++t) key[t] = depthKey(2 * p - 1 + ivec2(t % 3, t / 3), size);
        mm = vec2(3.0e38, -3.0e38);
        for (int f = 0; f < 4; ++f) {
            ivec2 o = ivec2(f & 1, f >> 1);
            if (any(greaterThanEqual(2 * p + o, size0))) continue;
            float a = key[o.y * 3 + o.x], b = key[o.y * 3 + o.x + 1];
            float c = key[o.y * 3 + o.x + 3], d = key[o.y * 3 + o.x + 4];
            vec2 fm = vec2(min(min(a, b), min(c, d)), max(max(a, b), max(c, d)));
            imageStore(pyramid, 2 * p + o, vec4(fm, 0.0, 0.0));
            mm = minmaxCombine(mm, fm);
        }
        k = 1;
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
