// The view ray and its cell grid, shared by the scatter shaders (scatter.frag marches a pixel's cells,
// scatter_delta.frag corrects a kept pixel by the cells whose visibility changed). One discretization
// (docs/scattering.md): the lit part [c0, c1] of the ray is split into push.steps cells of equal length
// anchored at c0; a cell adds the exact unshadowed integral over it times the shadow-map visibility at its
// midpoint.
#ifndef TAVS_SCATTER_RAY_GLSL
#define TAVS_SCATTER_RAY_GLSL
#include "common/frame.glsl"
#include "common/light_kind.glsl"
#include "common/scatter_math.glsl"
#include "common/lowres.glsl"

layout(set = 0, binding = kBindingShadowMap) uniform sampler2DShadow shadowMap;
layout(set = 0, binding = kBindingSceneDepth) uniform sampler2D sceneDistance;
layout(push_constant) uniform Push { ScatterPush push; };
layout(location = 0) out vec4 outScatter;

// The full-resolution pixel this fragment marches: its own, or at reduced resolution (push.pixelScale > 1)
// its block's sample pixel (common/lowres.glsl).
ivec2 marchedPixel() {
    ivec2 p = ivec2(gl_FragCoord.xy);
    int s = int(push.pixelScale);
    return s > 1 ? lowresSamplePixel(p, s, ivec2(frame.screen.xy)) : p;
}

SmMedium medium() {
    SmMedium m;
    m.sigmaS = frame.sigmaS.xyz;
    m.sigmaT = frame.sigmaT.xyz;
    m.g = clamp(frame.sigmaS.w, -0.999, 0.999);
    return m;
}

SmSpotLight spotLight() {
    SmSpotLight l;
    l.position = frame.lightPos.xyz;
    l.direction = frame.lightDir.xyz;
    l.cosInner = frame.lightRadiance.w;
    l.cosOuter = frame.lightDir.w;
    l.intensity = 1.0;
    l.color = frame.lightRadiance.rgb;
    l.radius = frame.sigmaT.w;
    l.range = frame.lightPlane.w;
    return l;
}

SmDirLight dirLight() {
    SmDirLight l;
    l.direction = frame.lightDir.xyz;
    l.planePoint = frame.lightPlane.xyz;
    l.intensity = 1.0;
    l.color = frame.lightRadiance.rgb;
    return l;
}

// Visibility of a medium point given in light clip space in `map`: one hardware-filtered comparison
// (bilinear 2x2), outside the map lit.
float visibilityIn(sampler2DShadow map, vec4 c) {
    if (c.w <= 0.0) return 1.0;
    vec3 ndc = c.xyz / c.w;
    if (beyondShadowFar(ndc.z)) return 1.0;
    return texture(map, vec3(ndc.xy * 0.5 + 0.5, ndc.z));
}
float mediumVisibility(vec4 c) { return visibilityIn(shadowMap, c); }

// The same for the point light at world point x: one comparison in the face x falls on (frame.glsl).
float pointMediumVisibility(vec3 x) {
    PointShadowCoord c = pointShadowCoord(x);
    return c.lit ? 1.0 : pointShadowTap(shadowMap, c, vec2(0.0));
}

// Clips [t0, t1] to the directional light's orthographic shadow frustum (slabs in light clip space).
bool clipToLightBox(vec3 o, vec3 w, inout float t0, inout float t1) {
    vec3 a = (frame.lightViewProj * vec4(o, 1.0)).xyz;
    vec3 d = (frame.lightViewProj * vec4(w, 0.0)).xyz;
    vec3 lo = vec3(-1.0, -1.0, 0.0), hi = vec3(1.0);
    for (int i = 0; i < 3; ++i) {
        if (abs(d[i]) < 1e-20) {
            if (a[i] < lo[i] || a[i] > hi[i]) return false;
            continue;
        }
        float ta = (lo[i] - a[i]) / d[i], tb = (hi[i] - a[i]) / d[i];
        t0 = max(t0, min(ta, tb));
        t1 = min(t1, max(ta, tb));
    }
    return t1 > t0;
}

// ------------------------------------------------------------------------------------- the cell grid
// Per-ray constants shared by every cell: the ray, the light's per-ray setup and the grid of `cells` cells
// over [c0, c1], of which [first, end) are marched.
struct Ray {
    vec3 o, w;
    vec4 clipO, clipW;  // the ray in light clip space: lightViewProj * (o + t w, 1) = clipO + t clipW
    bool directional;
    bool point;  // a point light: each midpoint is looked up in its own cube face
    SmSpotRay sr;
    SmSpotLight sl;
    SmDirLight dl;
    SmMedium m;
    float c0, c1, dt;
    int cells;
    int first, end;
};

// precise (no contraction, no reassociation): a cell's ends and midpoint must come out bit for bit the same
// in every shader that evaluates the cell (scatter_delta.frag corrects values scatter.frag computed).
float cellStart(Ray r, int i) {
    precise float t = i >= r.cells ? r.c1 : r.c0 + r.dt * float(i);
    return t;
}
float cellMid(Ray r, int i) {
    precise float t = 0.5 * (cellStart(r, i) + cellStart(r, i + 1));
    return t;
}
// The cell midpoint tm in light clip space (a spot or directional light's lookup coordinate).
vec4 cellClip(Ray r, float tm) {
    precise vec4 c = r.clipO + tm * r.clipW;
    return c;
}

// The exact unshadowed integral over a stretch of the ray (the segment quadrature) and over one cell: the
// cheap per-step rule where it applies (benign), else the quadrature, so a cell's value is
//   cellLight(r, ta, tb) = benign ? cellRule(r, ta, tb, benign) : runLight(r, ta, tb).
// Marchers call cellRule in their loops and integrate the cells it does not cover after them (on a SIMD
// rasteriser a quadrature inside the loop would cost every cell of every ray, whichever lane needed it).
vec3 runLight(Ray r, float ta, float tb) {
    return r.directional ? smDirSegment(r.o, r.w, r.dl, r.m, ta, tb) : smSpotSegment(r.sr, r.sl, r.m, ta, tb);
}
vec3 cellRule(Ray r, float ta, float tb, inout bool benign) {
    benign = true;
    return r.directional ? smDirSegment(r.o, r.w, r.dl, r.m, ta, tb) : smSpotStepRule(r.sr, r.sl, r.m, ta, tb, benign);
}
// A cell's value (isCell) or a stretch's, through one call site of the quadrature.
vec3 cellOrStretchLight(Ray r, float ta, float tb, bool isCell) {
    if (isCell) {
        bool benign = false;
        vec3 rule = cellRule(r, ta, tb, benign);
        if (benign) return rule;
    }
    return runLight(r, ta, tb);
}

// The shadow-map visibility at the midpoint of cell [ta, tb].
float cellVisibility(Ray r, float ta, float tb) {
    precise float tm = 0.5 * (ta + tb);
    return r.point ? pointMediumVisibility(r.o + tm * r.w) : mediumVisibility(cellClip(r, tm));
}

// The cells of the grid that overlap [m0, m1] (none when it is empty): cell i spans [cellStart(i),
// cellStart(i + 1)]. The index from the division is corrected against cellStart itself, so that rounding
// never drops a cell the bounds reach into.
void markedRange(inout Ray r, float m0, float m1) {
    if (!(m1 > m0)) {
        r.first = r.end = r.cells;
        return;
    }
    int i0 = clamp(int(floor((m0 - r.c0) / r.dt)), 0, r.cells - 1);
    SM_ROLLED for (int k = 0; k < 2 && i0 > 0 && cellStart(r, i0) > m0; ++k) --i0;
    SM_ROLLED for (int k = 0; k < 2 && i0 < r.cells - 1 && cellStart(r, i0 + 1) <= m0; ++k) ++i0;
    int i1 = clamp(int(ceil((m1 - r.c0) / r.dt)), i0 + 1, r.cells);
    SM_ROLLED for (int k = 0; k < 2 && i1 < r.cells && cellStart(r, i1) < m1; ++k) ++i1;
    r.first = i0;
    r.end = i1;
}

// The ray through full-resolution pixel p, its light-space setup and its grid over the lit part [c0, c1]
// (every cell marked: [first, end) = [0, cells)). False when the ray never enters the light's cone or
// frustum: it gets no light.
bool setupRay(ivec2 p, float tHit, out Ray r) {
    cameraRay(vec2(p), r.o, r.w);
    r.clipO = frame.lightViewProj * vec4(r.o, 1.0);
    r.clipW = frame.lightViewProj * vec4(r.w, 0.0);
    r.m = medium();
    r.directional = kLightKind == kLightDirectional;
    r.point = kLightKind == kLightPoint;
    r.sl = spotLight();
    r.dl = dirLight();
    // The lit part of the ray: inside the spot cone / the directional light's frustum (a point light: all of it).
    float c0 = 0.0, c1 = tHit;
    if (r.directional) {
        if (!clipToLightBox(r.o, r.w, c0, c1)) return false;
    } else {
        r.sr = smSpotRaySetup(r.o, r.w, r.sl, tHit);
        c0 = r.sr.tOut0;
        c1 = r.sr.tOut1;
        if (!(c1 > c0)) return false;  // the ray never enters the cone: no work
    }
    int steps = max(int(push.steps), 1);
    r.c0 = c0;
    r.c1 = c1;
    r.cells = steps;
    r.dt = (c1 - c0) / float(steps);
    r.first = 0;
    r.end = steps;
    return true;
}

#endif
