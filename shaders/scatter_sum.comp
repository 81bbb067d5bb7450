#version 460
// The in-scatter of several lights: the sum of each light's scatter image (count = push x), in light order.
// Each binding is read through its own constant index, so the shader needs no dynamic indexing.
#extension GL_GOOGLE_include_directive : require
#include "common/shared_types.h"

layout(local_size_x = 8, local_size_y = 8) in;
layout(set = 0, binding = kBindingLightScatter + 0, rgba32f) uniform readonly image2D light0;
layout(set = 0, binding = kBindingLightScatter + 1, rgba32f) uniform readonly image2D light1;
layout(set = 0, binding = kBindingLightScatter + 2, rgba32f) uniform readonly image2D light2;
layout(set = 0, binding = kBindingLightScatter + 3, rgba32f) uniform readonly image2D light3;
layout(set = 0, binding = kBindingLightScatter + 4, rgba32f) uniform readonly image2D light4;
layout(set = 0, binding = kBindingLightScatter + 5, rgba32f) uniform readonly image2D light5;
layout(set = 0, binding = kBindingLightScatter + 6, rgba32f) uniform readonly image2D light6;
layout(set = 0, binding = kBindingLightScatter + 7, rgba32f) uniform readonly image2D light7;
layout(set = 0, binding = kBindingOutput, rgba32f) uniform writeonly image2D sumImage;
layout(push_constant) uniform Push { uvec4 params; };  // x = light count, y = width, z = height

void main() {
    ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    if (p.x >= int(params.y) || p.y >= int(params.z)) return;
    uint n = params.x;
    vec4 s = imageLoad(light0, p);
    if (n > 1u) s += imageLoad(light1, p);
    if (n > 2u) s += imageLoad(light2, p);
    if (n > 3u) s += imageLoad(light3, p);
    if (n > 4u) s += imageLoad(light4, p);
    if (n > 5u) s += imageLoad(light5, p);
    if (n > 6u) s += imageLoad(light6, p);
    if (n > 7u) s += imageLoad(light7, p);
    imageStore(sumImage, p, s);
}
