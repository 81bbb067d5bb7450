#version 460
// The in-scatter of several lights: the sum of each light's scatter image (count = push x), in light order.
#extension GL_GOOGLE_include_directive : require
#include "common/scatter_sum.glsl"

layout(local_size_x = 8, local_size_y = 8) in;
layout(set = 0, binding = kBindingOutput, rgba32f) uniform writeonly image2D sumImage;
layout(push_constant) uniform Push { uvec4 params; };  // x = light count, y = width, z = height

void main() {
    ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    if (p.x >= int(params.y) || p.y >= int(params.z)) return;
    imageStore(sumImage, p, scatterSumAt(p, params.x));
}
