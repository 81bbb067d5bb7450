// The in-scatter of several lights at pixel p: the sum of the first n lights' scatter images, in light
// order (scatter_sum.comp for every pixel, scatter_sum_masked.frag for the motion mask's). Each binding is
// read through its own constant index, so the shader needs no dynamic indexing.
#include "common/shared_types.h"

layout(set = 0, binding = kBindingLightScatter + 0, rgba32f) uniform readonly image2D light0;
layout(set = 0, binding = kBindingLightScatter + 1, rgba32f) uniform readonly image2D light1;
layout(set = 0, binding = kBindingLightScatter + 2, rgba32f) uniform readonly image2D light2;
layout(set = 0, binding = kBindingLightScatter + 3, rgba32f) uniform readonly image2D light3;
layout(set = 0, binding = kBindingLightScatter + 4, rgba32f) uniform readonly image2D light4;
layout(set = 0, binding = kBindingLightScatter + 5, rgba32f) uniform readonly image2D light5;
layout(set = 0, binding = kBindingLightScatter + 6, rgba32f) uniform readonly image2D light6;
layout(set = 0, binding = kBindingLightScatter + 7, rgba32f) uniform readonly image2D light7;

vec4 scatterSumAt(ivec2 p, uint n) {
    vec4 s = imageLoad(light0, p);
    if (n > 1u) s += imageLoad(light1, p);
    if (n > 2u) s += imageLoad(light2, p);
    if (n > 3u) s += imageLoad(light3, p);
    if (n > 4u) s += imageLoad(light4, p);
    if (n > 5u) s += imageLoad(light5, p);
    if (n > 6u) s += imageLoad(light6, p);
    if (n > 7u) s += imageLoad(light7, p);
    return s;
}
