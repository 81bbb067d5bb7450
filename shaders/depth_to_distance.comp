#version 460
// Host integration: the host's depth buffer -> distance from the camera to the visible surface along
// each pixel-centre ray (what the scatter passes integrate to). Pixels at the clear depth hit nothing:
// they get the camera's far distance.
#extension GL_GOOGLE_include_directive : require
#include "common/frame.glsl"

layout(local_size_x = 8, local_size_y = 8) in;
layout(set = 0, binding = kBindingSceneDepth) uniform sampler2D hostDepth;
layout(set = 0, binding = kBindingOutput, r32f) uniform writeonly image2D distanceImage;
layout(push_constant) uniform Push { vec4 params; };  // x = clear depth

void main() {
    ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    if (p.x >= int(frame.screen.x) || p.y >= int(frame.screen.y)) return;
    float z = texelFetch(hostDepth, p, 0).r;
    float dist = frame.cameraPos.w;
    if (z != params.x) {
        vec2 ndc = (vec2(p) + 0.5) * frame.screen.zw * 2.0 - 1.0;
        // Relative to the eye: the offset's length loses no precision to the camera's world position.
        vec4 e = frame.invViewProjFromEye * vec4(ndc, z, 1.0);
        float d = length(e.xyz / e.w);
        if (!isnan(d) && !isinf(d)) dist = min(d, frame.cameraPos.w);
    }
    imageStore(distanceImage, p, vec4(dist));
}
