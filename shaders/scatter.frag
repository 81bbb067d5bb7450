#version 460
// The in-scatter term of the paper's Eq. 1 for the view ray through this pixel (the `scatter` AOV):
//   L = integral_0^t_hit sigma_s p(theta) I color A(x) V(x) exp(-sigma_t (d(x) + t)) / d(x)^2 dt
// (common/scatter_math.glsl defines every factor). Two methods:
//   full   (push.method = kScatterFull): march [0, t_hit], clipped to the light's cone / frustum, in push.steps steps;
//   hybrid (push.method = kScatterBounded): Wyman & Ramsey 2008: outside [front, back] from the shadow-volume pass the ray
//           is lit and integrated in closed form / quadrature, only [front, back] is marched, at the
//           step length full would use.
// Each step adds the exact unshadowed integral over the step times the shadow-map visibility at its
// midpoint (docs/design.md, "The method", step 4), so steps only switch light on and off.
// early_fragment_tests: the temporal method's stencil mask rejects unchanged pixels before shading.
#extension GL_GOOGLE_include_directive : require
#include "common/frame.glsl"
#include "common/scatter_math.glsl"

layout(early_fragment_tests) in;
layout(set = 0, binding = kBindingShadowMap) uniform sampler2DShadow shadowMap;
layout(set = 0, binding = kBindingSceneDepth) uniform sampler2D sceneDistance;
layout(set = 0, binding = kBindingVolumeBounds) uniform sampler2D volumeBounds;  // RG: (-front, back)
layout(set = 0, binding = kBindingVolumeCount) uniform sampler2D volumeCount;   // R: entries - exits before t_hit
// x = method, y = steps, z = 1 when shadow volumes were rasterised (else no caster: all lit),
// w = number of shadow volumes containing the camera (computed on the CPU).
layout(push_constant) uniform Push { ScatterPush push; };
layout(location = 0) out vec4 outScatter;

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

// Visibility of a medium point: one hardware-filtered comparison (bilinear 2x2), outside the map lit.
float mediumVisibility(vec3 x) {
    vec4 c = frame.lightViewProj * vec4(x, 1.0);
    if (c.w <= 0.0) return 1.0;
    vec3 ndc = c.xyz / c.w;
    if (beyondShadowFar(ndc.z)) return 1.0;
    return texture(shadowMap, vec3(ndc.xy * 0.5 + 0.5, ndc.z));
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

void main() {
    ivec2 p = ivec2(gl_FragCoord.xy);
    float tHit = texelFetch(sceneDistance, p, 0).r;
    vec3 o, w;
    cameraRay(vec2(p), o, w);
    SmMedium m = medium();
    bool directional = frame.lightPos.w == float(kLightDirectional);
    SmSpotLight sl = spotLight();
    SmDirLight dl = dirLight();
    SmSpotRay sr;
    // The lit part of the ray: inside the spot cone / the directional light's frustum.
    float c0 = 0.0, c1 = tHit;
    if (directional) {
        if (!clipToLightBox(o, w, c0, c1)) {
            outScatter = vec4(0.0);
            return;
        }
    } else {
        sr = smSpotRaySetup(o, w, sl, tHit);
        c0 = sr.tOut0;
        c1 = sr.tOut1;
        if (!(c1 > c0)) {  // the ray never enters the cone: no work
            outScatter = vec4(0.0);
            return;
        }
    }

    float m0 = c0, m1 = c1;  // the part to march
    vec3 lit = vec3(0.0);
    if (push.method == kScatterBounded) {
        float front = 3.0e38, back = -3.0e38;
        if (push.hasVolumes != 0u) {
            vec2 b = texelFetch(volumeBounds, p, 0).rg;
            front = -b.r;
            back = b.g;
            if (push.cameraVolumeCount > 0u) front = 0.0;                                                   // camera starts in shadow
            if (float(push.cameraVolumeCount) + texelFetch(volumeCount, p, 0).r > 0.5) back = tHit;          // surface point in shadow
        }
        m0 = clamp(front, c0, c1);
        m1 = clamp(back, c0, c1);
        if (!(m1 > m0)) {
            m0 = c1;
            m1 = c1;
        }
        // Closed form / quadrature on the lit pieces [c0, m0] and [m1, c1].
        if (directional) {
            lit = smDirSegment(o, w, dl, m, c0, m0) + smDirSegment(o, w, dl, m, m1, c1);
        } else {
            lit = smSpotSegment(sr, sl, m, c0, m0) + smSpotSegment(sr, sl, m, m1, c1);
        }
    }
    vec3 marched = vec3(0.0);
    // push.steps steps span the whole lit part of the ray [c0, c1]; hybrid marches only [m0, m1] at the
    // same step length (at least 2 steps), so both methods resolve shadows alike and hybrid's saving is
    // the part of the ray it does not march.
    int steps = max(int(push.steps), 1);
    if (push.method == kScatterBounded && c1 > c0) steps = clamp(int(ceil(float(steps) * (m1 - m0) / (c1 - c0))), min(2, steps), steps);
    if (m1 > m0) {
        float dt = (m1 - m0) / float(steps);
        for (int i = 0; i < steps; ++i) {
            float ta = m0 + dt * float(i);
            float tb = i == steps - 1 ? m1 : ta + dt;
            float v = mediumVisibility(o + (0.5 * (ta + tb)) * w);
            if (v <= 0.0) continue;
            vec3 seg = directional ? smDirSegment(o, w, dl, m, ta, tb) : smSpotStep(sr, sl, m, ta, tb);
            marched += seg * v;
        }
    }
    vec3 L = lit + marched;
    if (any(isnan(L)) || any(isinf(L))) L = vec3(0.0);  // never let a NaN into an image or the history
    outScatter = vec4(max(L, vec3(0.0)), 1.0);
}
