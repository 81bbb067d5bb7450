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
    if (frame.lightPos.w != float(kLightSpot)) return 1.0;
    float cd = dot(frame.lightDir.xyz, toPoint);
    float cosOuter = frame.lightDir.w, cosInner = frame.lightRadiance.w;
    float scale = 1.0 / max(0.001, cosInner - cosOuter);
    float a = clamp(cd * scale - cosOuter * scale, 0.0, 1.0);
    return a * a;
}

// KHR_lights_punctual range window of a spot or point light at distance d (lightPlane.w = range, 0:
// infinite), the formula of scatter_math.glsl's smRangeWindow.
float rangeWindow(float d) {
    if (!(frame.lightPlane.w > 0.0)) return 1.0;
    float x = d / frame.lightPlane.w;
    float a = clamp(1.0 - x * x * x * x, 0.0, 1.0);
    return a * a;
}

// Whether light-clip depth z lies beyond the shadow map's far plane, where nothing was rasterised
// (shadowParams.w = 1: a reversed-Z map, whose far plane is depth 0).
bool beyondShadowFar(float z) { return frame.shadowParams.w > 0.5 ? z <= 0.0 : z >= 1.0; }

// ------------------------------------------------------------------ point light: the cube-face atlas
// The cube face whose frustum holds direction v from the light: its major axis (ties go to x, then y),
// so the point projects inside that face's [-1, 1]^2. Faces +X, -X, +Y, -Y, +Z, -Z are 0..5.
uint pointLightFace(vec3 v) {
    vec3 a = abs(v);
    if (a.x >= a.y && a.x >= a.z) return v.x >= 0.0 ? 0u : 1u;
    if (a.y >= a.z) return v.y >= 0.0 ? 2u : 3u;
    return v.z >= 0.0 ? 4u : 5u;
}

struct PointShadowCoord {
    vec2 uv;     // within the face, [0, 1]^2
    float z;     // the face's depth
    vec2 tile;   // the face's (column, row) in the atlas
    bool lit;    // outside every face's depth range (beyond the far plane, or at the light): lit
};

PointShadowCoord pointShadowCoord(vec3 p) {
    PointShadowCoord c;
    vec3 v = p - frame.lightPos.xyz;
    uint f = pointLightFace(v);
    vec4 clip = frame.lightFaceProjFromLight[f] * vec4(v, 1.0);
    c.lit = !(clip.w > 0.0);
    vec3 ndc = clip.xyz / max(clip.w, 1e-37);
    c.lit = c.lit || beyondShadowFar(ndc.z);
    c.uv = ndc.xy * 0.5 + 0.5;
    c.z = ndc.z;
    c.tile = vec2(float(f % kPointFaceColumns), float(f / kPointFaceColumns));
    return c;
}

// One bilinear comparison in the point's face, `offset` texels from its projection. Seams: the tap is
// clamped to half a texel (plus 1/64 for the filter's rounding) inside its face, so its 2x2 footprint
// reads only that face's texels: the neighbouring tile of the atlas is a different direction (another
// face, or no neighbour at all), and reading it would leak its depths into this face. The clamped tap
// reads the face's edge texels, whose directions reach the seam; the other face holds the same
// occluders beyond it, so a shadow crossing a seam continues on both sides.
float pointShadowTap(sampler2DShadow shadowMap, PointShadowCoord c, vec2 offset) {
    float texel = frame.shadowParams.x;  // 1 / the face's size
    float lo = (0.5 + 1.0 / 64.0) * texel;
    vec2 uv = clamp(c.uv + offset * texel, vec2(lo), vec2(1.0 - lo));
    return texture(shadowMap, vec3((c.tile + uv) / vec2(float(kPointFaceColumns), float(kPointFaceRows)), c.z));
}

// PCF visibility of world point p from the light: (2r+1)^2 hardware comparisons. Outside the map = lit.
// point: the light is a point light (callers pass a constant, common/light_kind.glsl, so the other
// kind's lookup is compiled out).
float shadowVisibility(sampler2DShadow shadowMap, vec3 p, bool point) {
    int r = int(frame.shadowParams.y);
    if (point) {
        PointShadowCoord pc = pointShadowCoord(p);
        if (pc.lit) return 1.0;
        float sum = 0.0;
        for (int y = -r; y <= r; ++y)
            for (int x = -r; x <= r; ++x) sum += pointShadowTap(shadowMap, pc, vec2(x, y));
        return sum / float((2 * r + 1) * (2 * r + 1));
    }
    vec4 c = frame.lightViewProj * vec4(p, 1.0);
    if (c.w <= 0.0) return 1.0;
    vec3 ndc = c.xyz / c.w;
    vec2 uv = ndc.xy * 0.5 + 0.5;
    if (beyondShadowFar(ndc.z)) return 1.0;
    float texel = frame.shadowParams.x;
    float sum = 0.0;
    for (int y = -r; y <= r; ++y)
        for (int x = -r; x <= r; ++x) sum += texture(shadowMap, vec3(uv + vec2(x, y) * texel, ndc.z));
    return sum / float((2 * r + 1) * (2 * r + 1));
}
#endif
