#version 460
// beauty = surface + scatter (scatter optional), linear HDR. NaN/Inf never leave this pass.
#extension GL_GOOGLE_include_directive : require
#include "common/shared_types.h"

layout(local_size_x = 8, local_size_y = 8) in;
layout(set = 0, binding = kBindingSurfaceImage, rgba32f) uniform readonly image2D surfaceImage;
layout(set = 0, binding = kBindingScatterImage, rgba32f) uniform readonly image2D scatterImage;
layout(set = 0, binding = kBindingOutput, rgba32f) uniform writeonly image2D beautyImage;
layout(push_constant) uniform Push { uvec4 params; };  // x = width, y = height, z = has scatter

void main() {
    ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    if (p.x >= int(params.x) || p.y >= int(params.y)) return;
    vec3 c = imageLoad(surfaceImage, p).rgb;
    if (params.z != 0u) c += imageLoad(scatterImage, p).rgb;
    if (any(isnan(c)) || any(isinf(c))) c = vec3(0.0);
    imageStore(beautyImage, p, vec4(c, 1.0));
}
