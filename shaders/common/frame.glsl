// The per-frame uniform block and helpers every pass shares (layout in common/shared_types.h).
#ifndef TAVS_FRAME_GLSL
#define TAVS_FRAME_GLSL
#include "common/shared_types.h"

layout(std140, set = 0, binding = kBindingFrame) uniform Frame {
    FrameUniforms frame;
};

// World-space ray through the centre of pixel `pixel` (integer coordinates, row 0 at the top).
// Unprojected relative to the eye: through the inverse of viewProj the two points would carry world coordinates of
// size |eye| but lie only ~znear apart, so their fp32 rounding would tilt the direction by ~eps |eye| / znear.
void cameraRay(vec2 pixel, out vec3 origin, out vec3 dir) {
    vec2 ndc = (pixel + 0.5) * frame.screen.zw * 2.0 - 1.0;
    vec4 nearP = frame.invViewProjFromEye * vec4(ndc, 0.0, 1.0);
    // A second point at ndc z = 0.5, not on the far plane: for zfar / znear > ~1e7 the fp32 projection
    // rounds f / (f - n) to 1, so ndc z = 1 unprojects to infinity (w = 0) and the ray would be NaN.
    vec4 midP = frame.invViewProjFromEye * vec4(ndc, 0.5, 1.0);
    origin = frame.cameraPos.xyz;
    dir = normalize(midP.xyz / midP.w - nearP.xyz / nearP.w);
}

// KHR_lights_punctual recommended spot falloff, squared (glTF spec, KHR_lights_punctual "Inner and Outer Cone Angles").
float spotConeFactor(vec3 toPoint) {
    if (frame.lightPos.w == float(kLightDirectional)) return 1.0;
    float cd = dot(frame.lightDir.xyz, toPoint);
    float cosOuter = frame.lightDir.w, cosInner = frame.lightRadiance.w;
    float scale = 1.0 / max(0.001, cosInner - cosOuter);
    float a = clamp(cd * scale - cosOuter * scale, 0.0, 1.0);
    return a * a;
}

// Whether light-clip depth z lies beyond the shadow map's far plane, where nothing was rasterised
// (shadowParams.w = 1: a reversed-Z map, whose far plane is depth 0).
bool beyondShadowFar(float z) { return frame.shadowParams.w > 0.5 ? z <= 0.0 : z >= 1.0; }

// PCF visibility of world point p from the light: (2r+1)^2 hardware comparisons. Outside the map = lit.
float shadowVisibility(sampler2DShadow shadowMap, vec3 p) {
    vec4 c = frame.lightViewProj * vec4(p, 1.0);
    if (c.w <= 0.0) return 1.0;
    vec3 ndc = c.xyz / c.w;
    vec2 uv = ndc.xy * 0.5 + 0.5;
    if (beyondShadowFar(ndc.z)) return 1.0;
    int r = int(frame.shadowParams.y);
    float texel = frame.shadowParams.x;
    float sum = 0.0;
    for (int y = -r; y <= r; ++y)
        for (int x = -r; x <= r; ++x) sum += texture(shadowMap, vec3(uv + vec2(x, y) * texel, ndc.z));
    return sum / float((2 * r + 1) * (2 * r + 1));
}
#endif
