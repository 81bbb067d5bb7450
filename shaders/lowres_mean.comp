#version 460
// Reduced-resolution marching: the mean of the reduced grid's samples per channel (one workgroup, written to
// a 1 x 1 image; w = the largest channel's mean). The refine rule measures how much samples may differ
// against it, so dark parts of the image, which add little to the error, are not refined for relative
// differences of tiny values.
#extension GL_GOOGLE_include_directive : require
#include "common/shared_types.h"

layout(local_size_x = 256) in;
layout(set = 0, binding = kBindingLowresScatter) uniform sampler2D lowresScatter;
layout(set = 0, binding = kBindingOutput, rgba32f) uniform writeonly image2D meanImage;

shared vec3 partial[256];

void main() {
    ivec2 n = textureSize(lowresScatter, 0);
    int count = n.x * n.y;
    vec3 sum = vec3(0.0);
    for (int i = int(gl_LocalInvocationIndex); i < count; i += 256) sum += texelFetch(lowresScatter, ivec2(i % n.x, i / n.x), 0).rgb;
    partial[gl_LocalInvocationIndex] = sum;
    barrier();
    for (uint stride = 128u; stride > 0u; stride >>= 1) {
        if (gl_LocalInvocationIndex < stride) partial[gl_LocalInvocationIndex] += partial[gl_LocalInvocationIndex + stride];
        barrier();
    }
    if (gl_LocalInvocationIndex == 0u) {
        vec3 mean = partial[0] / float(max(count, 1));
        imageStore(meanImage, ivec2(0), vec4(mean, max(mean.r, max(mean.g, mean.b))));
    }
}
