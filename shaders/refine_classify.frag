#version 460
// Reduced-resolution marching: marks in the stencil (this light's bit) the pixels the upsample cannot be
// trusted with, which march_refine then marches at full resolution (common/lowres.glsl):
//   a depth edge: the distances of the pixel and of every pixel of its footprint's blocks span more than
//     the depth tolerance (max / min > 1 + tolerance), so the footprint straddles a discontinuity;
//   a shadow or light boundary, or a peak: the samples around the footprint are not close to linear, so
//     bilinear interpolation between them is off. The measure is the largest second difference along x or
//     y at the footprint's samples (|v[b - 1] - 2 v[b] + v[b + 1]|, h^2 f'' for a smooth f, which bilinear
//     interpolation misses by up to an eighth of; a step of height H between two samples gives H), against
//     the value tolerance times the larger of the footprint's brightest sample and the image's mean sample
//     (so dark parts, which add little to the image's error, are not refined for differences of tiny values).
// Unmarked pixels discard, so only marked ones write the stencil.
#extension GL_GOOGLE_include_directive : require
#include "common/shared_types.h"
#include "common/lowres.glsl"

layout(set = 0, binding = kBindingSceneDepth) uniform sampler2D sceneDistance;
layout(set = 0, binding = kBindingLowresScatter) uniform sampler2D lowresScatter;
layout(set = 0, binding = kBindingDistanceMinMax) uniform sampler2D distanceMinMax;
layout(set = 0, binding = kBindingLowresMean) uniform sampler2D lowresMean;
layout(push_constant) uniform Push { LowresPush push; };

float channelMax(vec3 v) { return max(v.r, max(v.g, v.b)); }

vec3 sampleAt(ivec2 b, ivec2 n) { return texelFetch(lowresScatter, clamp(b, ivec2(0), n - 1), 0).rgb; }

// The second difference at sample b along `axis` (clamped at the grid's border), largest channel.
float secondDifference(ivec2 b, ivec2 axis, ivec2 n) {
    return channelMax(abs(sampleAt(b - axis, n) - 2.0 * sampleAt(b, n) + sampleAt(b + axis, n)));
}

void main() {
    ivec2 p = ivec2(gl_FragCoord.xy);
    ivec2 size = ivec2(push.width, push.height);
    int s = int(push.scale);
    ivec2 n = (size + s - 1) / s;
    float d = texelFetch(sceneDistance, p, 0).r;
    LowresFootprint fp = lowresFootprint(p, s, size);
    float lo = d, hi = d, peak = 0.0, curvature = 0.0;
    for (int k = 0; k < 4; ++k) {
        vec2 mm = texelFetch(distanceMinMax, fp.b[k], 0).rg;
        lo = min(lo, mm.x);
        hi = max(hi, mm.y);
        peak = max(peak, channelMax(sampleAt(fp.b[k], n)));
        curvature = max(curvature, max(secondDifference(fp.b[k], ivec2(1, 0), n), secondDifference(fp.b[k], ivec2(0, 1), n)));
    }
    float level = max(peak, texelFetch(lowresMean, ivec2(0), 0).w);
    bool edge = !lowresSameDepth(lo, hi, push.depthTolerance);
    bool boundary = curvature > push.valueTolerance * level;
    if (!edge && !boundary) discard;
}
