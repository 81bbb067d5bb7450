#version 460
// Shadow volumes, stage 3: for the view ray through this pixel, the shadow-volume polygons crossed in
// front of the visible surface (t < t_hit):
//   outBounds = (-t, t) into RG32F with MAX blending -> R = -(front-most t), G = back-most t
//               (clear (-3e38, -3e38): no crossing);
//   outCount  = +1 entering a volume, -1 leaving it, into R32F with ADD blending (clear 0).
#extension GL_GOOGLE_include_directive : require
#include "common/frame.glsl"

// The masked variant tests the motion mask's stencil before the shader runs (no effect without one).
layout(early_fragment_tests) in;

layout(set = 0, binding = kBindingSceneDepth) uniform sampler2D sceneDistance;
layout(location = 0) flat in vec4 svPlane;
layout(location = 1) flat in uint svTag;
layout(location = 0) out vec2 outBounds;
layout(location = 1) out float outCount;

void main() {
    ivec2 p = ivec2(gl_FragCoord.xy);
    float tHit = texelFetch(sceneDistance, p, 0).r;
    vec3 o, w;
    cameraRay(vec2(p), o, w);
    float denom = dot(svPlane.xyz, w);
    float num = svPlane.w - dot(svPlane.xyz, o);
    // A polygon seen edge-on gives no usable distance: bound the whole ray (conservative: the marcher
    // then marches all of it, whatever the count says).
    if (abs(denom) < 1e-6) {
        outBounds = vec2(0.0, tHit);
        outCount = 0.0;
        return;
    }
    float t = num / denom;
    // A near cap lies on the caster's own surface: where that surface is what the ray hit, t equals
    // t_hit up to rounding, and the crossing is not in front of the surface. Only a cap clearly in front
    // (the surface itself missing from the depth buffer) counts.
    float limit = svTag == 1u ? tHit * (1.0 - 1e-3) : tHit;
    if (!(t < limit)) {
        outBounds = vec2(-3.0e38);  // crossing behind the visible surface: not on this ray
        outCount = 0.0;
        return;
    }
    t = max(t, 0.0);
    outBounds = vec2(-t, t);
    outCount = denom < 0.0 ? 1.0 : -1.0;
}
