#version 460
// Reduced-resolution marching: the refine rule, decided once per footprint (the 2 x 2 samples a pixel lies
// between, common/lowres.glsl) rather than per pixel, since it depends on nothing else: every pixel of a
// footprint lies in one of its blocks. Cell (b0.x + b1.x, b0.y + b1.y) holds the weight w of the
// footprint's full-resolution march against its upsample (marched where w > 0; upsample.comp blends
// w march + (1 - w) upsample): 1 at
//   a depth edge: the distances of every pixel of the footprint's blocks span more than the depth
//     tolerance (max / min > 1 + tolerance), so the footprint straddles a discontinuity;
//   a shadow or light boundary, or a peak: the samples around the footprint are not close to linear, so
//     bilinear interpolation between them is off. The measure is the largest second difference along x or
//     y at the footprint's samples (lowres_curvature.comp; h^2 f'' for a smooth f, which bilinear
//     interpolation misses by up to an eighth of; a step of height H between two samples gives H), against
//     the value tolerance times the larger of the footprint's brightest sample and the image's mean sample
//     (so dark parts, which add little to the image's error, are not refined for differences of tiny values):
//     w = 1 above it, falling linearly to 0 at (1 - blendBand) times it, so the image is continuous in the
//     samples.
// refine_classify.frag writes the stencil of the pixels of marked cells (w > 0).
#extension GL_GOOGLE_include_directive : require
#include "common/shared_types.h"
#include "common/lowres.glsl"

layout(local_size_x = 8, local_size_y = 8) in;
layout(set = 0, binding = kBindingLowresCurvature) uniform sampler2D lowresCurvature;  // RG: curvature, level
layout(set = 0, binding = kBindingDistanceMinMax) uniform sampler2D distanceMinMax;
layout(set = 0, binding = kBindingLowresMean) uniform sampler2D lowresMean;
layout(set = 0, binding = kBindingOutput, r32f) uniform writeonly image2D cellImage;
layout(push_constant) uniform Push { LowresPush push; };

void main() {
    ivec2 cell = ivec2(gl_GlobalInvocationID.xy);
    int s = int(push.scale);
    ivec2 n = (ivec2(push.width, push.height) + s - 1) / s;
    if (cell.x >= 2 * n.x - 1 || cell.y >= 2 * n.y - 1) return;
    ivec2 b0 = cell / 2, b1 = (cell + 1) / 2;  // even: a one-sample footprint at a border
    ivec2 b[4] = ivec2[4](b0, ivec2(b1.x, b0.y), ivec2(b0.x, b1.y), b1);
    float lo = 3.0e38, hi = 0.0, peak = 0.0, curvature = 0.0;
    for (int k = 0; k < 4; ++k) {
        vec2 mm = texelFetch(distanceMinMax, b[k], 0).rg;
        lo = min(lo, mm.x);
        hi = max(hi, mm.y);
        vec2 c = texelFetch(lowresCurvature, b[k], 0).rg;
        curvature = max(curvature, c.x);
        peak = max(peak, c.y);
    }
    float level = max(peak, texelFetch(lowresMean, ivec2(0), 0).w);
    bool edge = !lowresSameDepth(lo, hi, push.depthTolerance);
    // The weight of the march against the upsample: 1 at and above the tolerance, falling to 0 across the
    // blend band below it (continuous in the samples), 1 at a depth edge.
    float tolerance = push.valueTolerance * level;
    float ratio = tolerance > 0.0 ? curvature / tolerance : (curvature > 0.0 ? 2.0 : 0.0);
    float weight = push.blendBand > 0.0 ? clamp((ratio - (1.0 - push.blendBand)) / push.blendBand, 0.0, 1.0)
                                        : (ratio > 1.0 ? 1.0 : 0.0);
    imageStore(cellImage, cell, vec4(edge ? 1.0 : weight));
}
