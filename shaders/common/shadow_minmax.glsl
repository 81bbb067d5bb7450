// The shadow map's min/max pyramid (the `shadow_minmax` pass builds it, the scatter marcher reads it), laid
// out as one RG32F atlas image.
//
// Keys: key = sign * depth, sign = +1 for a standard map (LESS_OR_EQUAL: a tap passes when z <= D) and -1
// for a reversed-Z map (GREATER_OR_EQUAL), so in both conventions a tap passes exactly when
// sign * z <= key. Texels outside the map read the sampler's border colour (1.0, reversed 0.0: the far
// plane, always passing).
//
// Level 0 holds, per footprint, the (min, max) key of the 2x2 taps a bilinear comparison reads: a point at
// texel coordinate s = uv * size - 0.5 reads texels floor(s) and floor(s) + 1 on each axis, so footprint
// f = floor(s) + 1 in [0, size] covers texels f - 1 and f (one border texel on each side). Level k holds
// min/max over 2^k x 2^k footprints of level 0. Atlas: level 0 at (0, 0), level k >= 1 at
// (size0.x, sum of the heights of levels 1 .. k-1).
#ifndef TAVS_SHADOW_MINMAX_GLSL
#define TAVS_SHADOW_MINMAX_GLSL

ivec2 minmaxLevelSize(ivec2 size0, int k) { return (size0 + ((1 << k) - 1)) >> k; }

ivec2 minmaxLevelOrigin(ivec2 size0, int k) {
    if (k == 0) return ivec2(0);
    int y = 0;
    for (int j = 1; j < k; ++j) y += minmaxLevelSize(size0, j).y;
    return ivec2(size0.x, y);
}

vec2 minmaxCombine(vec2 a, vec2 b) { return vec2(min(a.x, b.x), max(a.y, b.y)); }

// The (min, max) key over every 2x2 footprint a bilinear comparison at texel coordinates in [lo, hi]
// (s = uv * size - 0.5, size = the map's extent) can read, plus `margin` texels: read at the level where the
// box covers at most 2 x 2 texels (four fetches), so the range is a superset. Clamped footprints outside the
// map cover only border texels and the edge's own, which read at least as far: conservative.
vec2 minmaxOverBox(sampler2D pyramid, ivec2 size, vec2 lo, vec2 hi, float margin) {
    vec2 f0 = floor(lo - margin) + 1.0, f1 = floor(hi + margin) + 1.0;
    ivec2 size0 = size + 1;
    ivec2 i0 = ivec2(clamp(f0, vec2(0.0), vec2(size0 - 1))), i1 = ivec2(clamp(f1, vec2(0.0), vec2(size0 - 1)));
    int span = max(i1.x - i0.x, i1.y - i0.y);
    int k = span <= 1 ? 0 : findMSB(span - 1) + 1;
    ivec2 origin = minmaxLevelOrigin(size0, k), q0 = i0 >> k, q1 = i1 >> k;
    vec2 mm = texelFetch(pyramid, origin + q0, 0).rg;
    mm = minmaxCombine(mm, texelFetch(pyramid, origin + ivec2(q1.x, q0.y), 0).rg);
    mm = minmaxCombine(mm, texelFetch(pyramid, origin + ivec2(q0.x, q1.y), 0).rg);
    mm = minmaxCombine(mm, texelFetch(pyramid, origin + q1, 0).rg);
    return mm;
}
#endif
