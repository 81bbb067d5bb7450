#version 460
// Shadow volumes, the bounds' widening, stage 3 (shadow_silhouettes.comp extracts the slabs, shadow_volume_slab.vert
// draws them): the view ray's interval inside a silhouette edge's slab, before the visible surface, widens [front, back] by MAX blending of (-t0, t1)
// like a volume crossing; the count is left alone. So every point of the ray outside [front, back] is one
// whose shadow-map comparison reads no texel nearer the light than itself: lit in the march exactly as it
// is geometrically (docs/scattering.md, "One discretization").
#extension GL_GOOGLE_include_directive : require
#include "common/frame.glsl"

layout(early_fragment_tests) in;  // the masked variant's stencil test runs first

layout(set = 0, binding = kBindingSceneDepth) uniform sampler2D sceneDistance;
layout(location = 0) flat in vec4 slabPlane[6];  // the record's planes (shadow_volume_slab.vert)
layout(location = 0) out vec2 outBounds;
layout(location = 1) out float outCount;

void main() {
    ivec2 p = ivec2(gl_FragCoord.xy);
    float tHit = texelFetch(sceneDistance, p, 0).r;
    outCount = 0.0;
    vec3 o, w;
    cameraRay(vec2(p), o, w);
    float t0 = 0.0, t1 = tHit;
    for (int k = 0; k < 6; ++k) {
        vec4 plane = slabPlane[k];  // inward normal, offset relative to the camera
        float along = dot(plane.xyz, w);
        float need = plane.w - dot(plane.xyz, o - frame.cameraPos.xyz);  // inside: t along >= need
        if (along > 0.0) t0 = max(t0, need / along);
        else if (along < 0.0) t1 = min(t1, need / along);
        else if (need > 0.0) t1 = -1.0;  // parallel and outside
    }
    outBounds = t1 > t0 ? vec2(-t0, t1) : vec2(-3.0e38);
}
