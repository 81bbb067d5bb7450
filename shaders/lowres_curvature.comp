#version 460
// Reduced-resolution marching: per sample of the reduced grid, how far the samples around it are from
// linear, the largest second difference along x or y (|v[b - 1] - 2 v[b] + v[b + 1]|, largest channel,
// clamped at the grid's border), and the sample's largest channel. refine_cells.comp compares them.
#extension GL_GOOGLE_include_directive : require
#include "common/shared_types.h"

layout(local_size_x = 8, local_size_y = 8) in;
layout(set = 0, binding = kBindingLowresScatter) uniform sampler2D lowresScatter;
layout(set = 0, binding = kBindingOutput, rg32f) uniform writeonly image2D curvatureImage;

float channelMax(vec3 v) { return max(v.r, max(v.g, v.b)); }

vec3 sampleAt(ivec2 b, ivec2 n) { return texelFetch(lowresScatter, clamp(b, ivec2(0), n - 1), 0).rgb; }

void main() {
    ivec2 b = ivec2(gl_GlobalInvocationID.xy);
    ivec2 n = textureSize(lowresScatter, 0);
    if (b.x >= n.x || b.y >= n.y) return;
    vec3 v = sampleAt(b, n);
    float dx = channelMax(abs(sampleAt(b - ivec2(1, 0), n) - 2.0 * v + sampleAt(b + ivec2(1, 0), n)));
    float dy = channelMax(abs(sampleAt(b - ivec2(0, 1), n) - 2.0 * v + sampleAt(b + ivec2(0, 1), n)));
    imageStore(curvatureImage, b, vec4(max(dx, dy), channelMax(v), 0.0, 0.0));
}
