// scatter_math.glsl -- the single-scattering maths of tavs, ONE text for GLSL and C++.
//
// GLSL: `#include "common/scatter_math.glsl"` (GL_GOOGLE_include_directive). C++: include
// engine/src/core/scatter_math.h, which includes this file inside namespace tavs::sm with glm in scope and
// defines SM_CPP, SM_FN (= inline) and SM_INOUT(T) (= T&). The text therefore keeps to the common subset of
// GLSL 4.50 and C++20/glm: float literals carry an `f`, no arrays, no constructors of structs, no `out`,
// no implicit int->float conversions, no identifiers reserved in either language.
//
// ------------------------------------------------------------------------------------------------------
// THE QUANTITY (the `scatter` AOV). View ray r(t) = o + t w, |w| = 1, t in [t0, t1]:
//
//   L = integral sigma_s * p(cos theta) * I * color * A(x) * V(x) * exp(-sigma_t (d(x) + t)) / d(x)^2 dt
//
// d(x) = |x - Lpos| (directional: distance of x from the light's bounding plane, and no 1/d^2).
// PHASE SIGN CONVENTION: theta is the angle between the direction the light travels at x, (x - Lpos)/d,
// and the direction the scattered light leaves towards the eye, -w:
//
//   cos theta = dot((x - Lpos)/d, -w) = dot((Lpos - x)/d, w)      (directional: dot(lightDir, -w))
//
// so cos theta = 1 when the camera looks straight at the light (light travelling towards the eye) and
// forward scattering (g > 0) brightens that view, as it must.
// HG (Henyey & Greenstein 1941): p(c) = (1 - g^2) / (4 pi (1 + g^2 - 2 g c)^{3/2}), integrates to 1 over
// the sphere. A(x) is the KHR_lights_punctual spot falloff (see smSpotCone), times the range window
// (smRangeWindow) for a light with a range.
//
// ------------------------------------------------------------------------------------------------------
// THE SUBSTITUTION (spot / point light). q = Lpos - o, t_c = dot(q, w) (closest approach on the line),
// h = |q x w| (distance of the light from the line, computed as a cross product, never as
// sqrt(|q|^2 - t_c^2)), n = unit vector from the closest point towards the light, u = t - t_c. Then
// x - Lpos = u w - h n and d^2 = h^2 + u^2. Wyman & Ramsey / Sun et al. (2005) use the angle
// xi = atan(u / h): t = t_c + h tan xi, d = h / cos xi, dt / d^2 = dxi / h, so the 1/d^2 peak becomes a
// bounded integrand on (-pi/2, pi/2). We use the equivalent half-angle psi = (xi + pi/2) / 2 = theta / 2
// and its tangent scaled by h:
//
//   E(t) = d + u = d + t - t_c = h tan psi,  E in (0, inf), strictly increasing along the ray,
//   u = (E^2 - h^2) / (2E),   d = (E^2 + h^2) / (2E),   dt / d^2 = 2 dE / (E^2 + h^2) = (2 / h) dpsi,
//   cos theta = -u / d = (h^2 - E^2) / (h^2 + E^2) = cos 2psi,  sin theta = h / d = 2 E h / (h^2 + E^2),
//   1 - cos theta = 2E^2 / (E^2 + h^2),  1 + cos theta = 2h^2 / (E^2 + h^2)   (used in HG: no cancellation),
//   dot(spotDir, (x - Lpos)/d) = (u sw - h sn) / d = -(sw cos theta + sn sin theta),  sw = dot(spotDir, w),
//                                                                               sn = dot(spotDir, n),
//   d + t = t_c + E     (Sun et al.'s "T_sv + T_vp" path; >= 0, so exp(-sigma_t (t_c + E)) only decays)
//
//   L_segment = sigma_s I color (2 / h) integral_{psi(t0)}^{psi(t1)} p(cos 2psi) A exp(-sigma_t (t_c + E)) dpsi.
//
// Everything is a rational function of E / max(E, h) and h / max(E, h): no trig of the global angle and no
// overflow for any scene scale. The integrand in psi is smooth and bounded (|.| <= max p), except for the
// kink of A at the inner cone (we split there) and sharp features we grade panels for (below).
//
// QUADRATURE (smSpotPiece). Composite 4-point Gauss-Legendre in psi. Panel boundaries are the union of
//   (a) a uniform grid in psi, spacing <= SM_PANEL_PSI (pi/16)           -- the smooth geometry/cone part;
//   (b) a uniform grid in optical path sigma_t,max * (t_c + E), spacing SM_PANEL_TAU optical units, up to
//       SM_TAU_CUTOFF                                                    -- extinction (dense media);
//   (c) for |g| > 0.1 a geometric grid E = h 2^(-+j/2) towards the HG peak (theta -> 0 is E -> 0 for g > 0,
//       theta -> pi is E -> inf for g < 0), down to the peak width (1 - |g|) / sqrt(|g|);
//   (d) when the extinction varies over the piece, Eb <= 2 max(Ea, h): psi -> pi/2 is a pole of E(psi),
//       so exp(-sigma_t E) is far from polynomial in psi on a panel reaching towards it (log2(E/h) panels).
// Each panel [Ea, Eb] is integrated in its own local angle delta = psi - psi(Ea) in [0, dpsi]:
//   dpsi = atan(h (Eb - Ea), h^2 + Ea Eb)           (exact angle difference, no global angle),
//   E(delta) = h (Ea cos delta + h sin delta) / (h cos delta - Ea sin delta)   (tan addition theorem),
// which keeps fp32 accurate for segments far from the closest approach, where psi itself is within an ulp
// of pi/2 (a plain tan(psi) loses everything there). The cancellation in the denominator is bounded by
// 1/0.07 (a Gauss node is never closer than 0.07 dpsi to the panel end). Panel boundaries need not be
// accurate: the panels always tile [E(t0), E(t1)] exactly.
// Measured against the double-precision reference (tests/support/reference_integrator.h) on 990 rays x
// cones x g x sigma_t (tests/math/spot_segment_test.cpp): max relative error 6.7e-6 per channel, ~1e-6
// typical; scenes of scale 1e-3 .. 1e4: 3.9e-6; sigma_t = 0 vs the atan closed form: 2.5e-6.
// Cost (x86-64, -O2): ~2.4 us for a whole lit segment (~10-30 panels), ~0.16 us for a marching step.
//
// API (all prefixed sm; C++: tavs::sm::):
//   float smHgPhase(float cosTheta, float g)
//   float smSpotCone(float cosAngle, float cosInner, float cosOuter)
//   float smRangeWindow(float d, float invRange)
//   bool  smClipRayToCone(vec3 o, vec3 w, vec3 apex, vec3 axis, float cosA, inout float t0, inout float t1)
//   bool  smClipRayToSpotCone(vec3 o, vec3 w, vec3 lightPos, vec3 spotDir, float cosOuter, inout t0, inout t1)
//   SmSpotRay smSpotRaySetup(vec3 o, vec3 w, SmSpotLight light, float tMax)      once per ray, tMax finite
//   vec3  smSpotSegment(SmSpotRay r, SmSpotLight light, SmMedium m, float t0, float t1)  lit integral
//   vec3  smSpotStep(SmSpotRay r, SmSpotLight light, SmMedium m, float t0, float t1)     cheap step
//   vec3  smSpotStepRule(SmSpotRay r, ..., float t0, float t1, inout bool benign)      its cheap case alone
//   vec3  smSpotLitSegment(vec3 o, vec3 w, SmSpotLight light, SmMedium m, float t0, float t1)
//   vec3  smSpotIntegrand(vec3 o, vec3 w, SmSpotLight light, SmMedium m, float t)   per unit length
//   vec3  smDirSegment(vec3 o, vec3 w, SmDirLight light, SmMedium m, float t0, float t1)   closed form
//   vec3  smDirIntegrand(vec3 o, vec3 w, SmDirLight light, SmMedium m, float t)
// Marching (both methods): L = sum_i smSpotStep(r, .., t_i, t_i+1) * V(x(mid_i)); hybrid: smSpotSegment
// over the parts outside [front, back], steps inside.
//
// GUARDS. h is clamped below by the light's physical radius (SmSpotLight.radius, e.g. 1e-4 x scene size):
// for a light on the ray the integral of 1/d^2 diverges, so the light is treated as never closer than
// its radius to the line (the camera at the light is the same case). The clamp applies to d (1/d^2,
// extinction) and to the phase angle; the spot cone factor keeps the true light position, so the cone's
// boundaries stay where the ray really crosses them (for a ray through the light: at the light). A tiny relative floor keeps the
// normalised quantities clear of fp32 denormals for a radius of 0. sigma_t is never divided by (the
// optical grid divides only when sigma_t,max * span exceeds SM_PANEL_TAU); sigma_t = 0 and sigma_s = 0
// are exact. No exp() of a positive argument is ever formed.
// ------------------------------------------------------------------------------------------------------
#ifndef TAVS_SCATTER_MATH_GLSL
#define TAVS_SCATTER_MATH_GLSL

#ifndef SM_CPP
#define SM_FN
#define SM_INOUT(T) inout T
// A loop the shader compiler must keep rolled: every inlined copy of a heavy body costs pipeline creation
// time (each call site of a function is a copy after inlining), and keeping one copy costs nothing at run time.
#extension GL_EXT_control_flow_attributes : require
#define SM_ROLLED [[dont_unroll]]
#endif

const float SM_PI = 3.14159265358979f;
const float SM_INV_4PI = 0.0795774715459477f;
const float SM_PANEL_PSI = 0.19634954f;  // pi / 16: widest panel in psi (psi spans at most pi / 2)
const float SM_PANEL_TAU = 2.0f;         // widest panel in optical units of the densest channel
const float SM_TAU_CUTOFF = 60.0f;       // optical depth after which every channel is negligible (e^-60)
const int SM_MAX_PANELS = 64;            // per piece; the last panel takes the rest if ever reached
// 4-point Gauss-Legendre on [-1, 1] (Abramowitz & Stegun 25.4.30).
const float SM_GL4_X1 = 0.339981043584856f;
const float SM_GL4_X2 = 0.861136311594053f;
const float SM_GL4_W1 = 0.652145154862546f;
const float SM_GL4_W2 = 0.347854845137454f;

// ---------------------------------------------------------------------------------------------- inputs
struct SmMedium {
    vec3 sigmaS;  // scattering coefficient per unit length, RGB
    vec3 sigmaT;  // extinction coefficient per unit length, RGB (>= sigmaS)
    float g;      // HG asymmetry, clamped to [-0.999, 0.999]
};

struct SmSpotLight {  // a spot (or, with cosOuter = -1, a point) light
    vec3 position;
    vec3 direction;   // unit spot axis (the direction the light travels on the axis)
    float cosInner;   // cos(innerConeAngle)
    float cosOuter;   // cos(outerConeAngle), outer angle <= pi/2 (cosOuter >= 0) for a spot; -1: point light
    float intensity;  // scalar intensity I
    vec3 color;       // RGB colour
    float radius;     // physical radius: the light is never closer than this to a ray (> 0)
    float range;      // KHR_lights_punctual range (smRangeWindow); 0: infinite
};

struct SmDirLight {
    vec3 direction;   // unit direction the light travels
    vec3 planePoint;  // a point on the bounding plane (perpendicular to direction) where light enters
    float intensity;
    vec3 color;
};

// Per-ray constants of the spot substitution (smSpotRaySetup), shared by every segment / step of the ray.
struct SmSpotRay {
    float tc;         // closest approach t_c = dot(Lpos - o, w)
    float h;          // max(|(Lpos - o) x w|, radius)
    float sw;         // dot(spotDir, w)
    float sn;         // dot(spotDir, n)
    float hRatio;     // |(Lpos - o) x w| / h in [0, 1]: < 1 only when the light is within its radius of the line
    float cosOuter;   // cone factor parameters (copied from the light)
    float coneScale;  // 1 / max(0.001, cosInner - cosOuter)
    float tOut0;      // [tOut0, tOut1]: the part of [0, tMax] inside the outer cone (empty: tOut1 <= tOut0)
    float tOut1;
    float tIn0;       // [tIn0, tIn1]: the part where A == 1 (the KHR falloff's kink), empty likewise
    float tIn1;
    float invRange;   // 1 / range, 0 for an infinite range; [tOut0, tOut1] then also lies within the range
};

// ------------------------------------------------------------------------------------------ elementary
// sqrt(a^2 + b^2) without overflow / underflow of the squares.
SM_FN float smHypot(float a, float b) {
    float m = max(abs(a), abs(b));
    float r = min(abs(a), abs(b)) / max(m, 1e-37f);
    return m * sqrt(1.0f + r * r);
}

// a*b - c*d to ~1.5 ulp (Kahan's algorithm with fma; Jeannerod, Louvet & Muller 2013).
SM_FN float smDiffOfProducts(float a, float b, float c, float d) {
    float cd = c * d;
    float err = fma(-c, d, cd);
    float dop = fma(a, b, -cd);
    return dop + err;
}

// Cross product with the Kahan difference of products: h = |q x w| stays accurate when the light is
// nearly on the ray (plain a*b - c*d loses all digits there: the products are ~|q|, the result ~h).
SM_FN vec3 smCrossAccurate(vec3 a, vec3 b) {
    return vec3(smDiffOfProducts(a.y, b.z, a.z, b.y), smDiffOfProducts(a.z, b.x, a.x, b.z),
                smDiffOfProducts(a.x, b.y, a.y, b.x));
}

// Some unit vector perpendicular to the unit vector w (Duff et al. 2017, "Building an orthonormal basis,
// revisited").
SM_FN vec3 smAnyPerpendicular(vec3 w) {
    float s = w.z >= 0.0f ? 1.0f : -1.0f;
    float a = -1.0f / (s + w.z);
    float b = w.x * w.y * a;
    return vec3(1.0f + s * w.x * w.x * a, s * b, -s * w.x);
}

// (1 - exp(-x)) / x for x >= 0, without cancellation near 0 and without dividing by 0: Taylor series
// sum_k (-x)^k / (k+1)! below 0.5 (8 terms, truncation x^8/9! < 1.1e-8), direct formula above (relative
// rounding <= 2 eps / x <= 2.4e-7). Equals 1 at x = 0 (the sigma_t -> 0 limit).
SM_FN float smOneMinusExpOverX(float x) {
    float xs = max(x, 0.0f);
    if (xs < 0.5f) {
        float s = 1.0f / 40320.0f;
        s = 1.0f / 5040.0f - xs * s;
        s = 1.0f / 720.0f - xs * s;
        s = 1.0f / 120.0f - xs * s;
        s = 1.0f / 24.0f - xs * s;
        s = 1.0f / 6.0f - xs * s;
        s = 0.5f - xs * s;
        return 1.0f - xs * s;
    }
    return (1.0f - exp(-xs)) / xs;
}

// ------------------------------------------------------------------------------------------- phase
// HG from 1 - cos theta and 1 + cos theta (callers that know them without cancellation pass them):
// 1 + g^2 - 2 g c = (1 - g)^2 + 2 g (1 - c) for g >= 0 and (1 + g)^2 - 2 g (1 + c) for g < 0, both sums of
// non-negative terms, so the base never cancels and is >= (1 - |g|)^2 > 0. g = 0 gives exactly 1/(4 pi).
SM_FN float smHgPhaseSplit(float oneMinusCos, float onePlusCos, float g) {
    float gc = clamp(g, -0.999f, 0.999f);
    float base = gc >= 0.0f ? (1.0f - gc) * (1.0f - gc) + 2.0f * gc * max(oneMinusCos, 0.0f)
                            : (1.0f + gc) * (1.0f + gc) - 2.0f * gc * max(onePlusCos, 0.0f);
    return SM_INV_4PI * ((1.0f - gc) * (1.0f + gc)) / (base * sqrt(base));
}

// Henyey-Greenstein phase function of cos theta (sign convention in the header comment).
SM_FN float smHgPhase(float cosTheta, float g) {
    float c = clamp(cosTheta, -1.0f, 1.0f);
    return smHgPhaseSplit(1.0f - c, 1.0f + c, g);
}

// ------------------------------------------------------------------------------------------ spot cone
// KHR_lights_punctual recommended falloff: scale = 1 / max(0.001, cosInner - cosOuter),
// offset = -cosOuter * scale, a = clamp(cd * scale + offset, 0, 1), A = a^2. Evaluated as
// (cd - cosOuter) * scale (the same value, one rounding fewer near the outer edge).
SM_FN float smSpotConeScale(float cosInner, float cosOuter) {
    return 1.0f / max(0.001f, cosInner - cosOuter);
}
SM_FN float smSpotConeScaled(float cosAngle, float cosOuter, float scale) {
    float a = clamp((cosAngle - cosOuter) * scale, 0.0f, 1.0f);
    return a * a;
}
// cosAngle = dot(spotDir, (x - Lpos) / d).
SM_FN float smSpotCone(float cosAngle, float cosInner, float cosOuter) {
    return smSpotConeScaled(cosAngle, cosOuter, smSpotConeScale(cosInner, cosOuter));
}

// ------------------------------------------------------------------------------------------- range
// KHR_lights_punctual recommended range attenuation, the window that multiplies 1/d^2:
// clamp(1 - (d / range)^4, 0, 1)^2. It is a polynomial in d, 1 at the light and 0 from d = range on
// with a zero derivative there, so the quadrature integrates it with the rest of the node on the part of
// the ray within the range (the ray is clipped to that sphere, so no panel straddles its edge).
// invRange = 1 / range; 0: no range, the window is 1.
SM_FN float smRangeWindow(float d, float invRange) {
    float x = d * invRange;
    float x2 = x * x;
    float a = clamp(1.0f - x2 * x2, 0.0f, 1.0f);
    return a * a;
}

// F(t) = dot(v, axis) - cosA |v| with v = p + t w: >= 0 exactly inside the cone's forward nappe. F is
// concave in t (linear minus convex), so {t : F >= 0} is one interval.
SM_FN float smConeF(vec3 p, vec3 w, vec3 axis, float cosA, float t) {
    vec3 v = p + t * w;
    return dot(v, axis) - cosA * length(v);
}

// Clips the ray segment o + t w, t in [t0, t1] (finite), to the convex cone {x : dot(x - apex, axis) >=
// cosA |x - apex|} (cosA >= 0: half-angle <= pi/2). Returns false (t0, t1 untouched) if the intersection
// is empty or a point. Method: the cone's quadric (dot(v, axis))^2 - cosA^2 |v|^2 = 0 gives at most two
// crossing candidates (both nappes); they cut [t0, t1] into at most three pieces on each of which F has
// one sign, decided by F at the piece's midpoint; the result is the hull of the inside pieces. This needs
// no case analysis and is robust for rays through the apex (a double root), camera at the apex (p = 0),
// rays parallel to the surface (a = 0: the far root goes to +-inf, or the linear case), grazing rays
// (disc < 0: no candidates) and the camera inside or outside. Roots use the cancellation-free form
// qq = -(b + sign(b) sqrt(disc)), r = qq / a, c / qq.
// The quadric is written around the line's closest point to the apex, t = tp + s with tp = dot(apex - o, w)
// and p' = w x ((o - apex) x w) (accurate cross products): its coefficients are then O(|p'|), O(|p'|^2),
// so a ray passing close to the apex from far away does not lose the discriminant to cancellation (with
// p itself, b^2 and a c are ~|p|^2 and their difference ~|p'|^2: all digits gone for |p'| / |p| < 1e-3).
SM_FN bool smClipRayToCone(vec3 o, vec3 w, vec3 apex, vec3 axis, float cosA, SM_INOUT(float) t0,
                           SM_INOUT(float) t1) {
    if (!(t1 > t0)) return false;
    vec3 p0 = o - apex;
    float tp = -dot(p0, w);
    vec3 p = cross(w, smCrossAccurate(p0, w));  // o + tp w - apex, the perpendicular from the apex
    float s0 = t0 - tp;
    float s1 = t1 - tp;
    float ws = dot(w, axis);
    float ps = dot(p, axis);
    float c2 = cosA * cosA;
    float qa = ws * ws - c2;
    float qb = ws * ps - c2 * dot(w, p);
    float qc = ps * ps - c2 * dot(p, p);
    float ra = s1;
    float rb = s1;
    if (qa != 0.0f) {
        float disc = qb * qb - qa * qc;
        if (disc >= 0.0f) {
            float sq = sqrt(disc);
            float qq = -(qb + (qb >= 0.0f ? sq : -sq));
            ra = qq / qa;
            rb = qq != 0.0f ? qc / qq : ra;
        }
    } else if (qb != 0.0f) {
        ra = -0.5f * qc / qb;
        rb = ra;
    }
    float b1 = clamp(min(ra, rb), s0, s1);
    float b2 = clamp(max(ra, rb), s0, s1);
    float lo = s1;
    float hi = s0;
    if (b1 > s0 && smConeF(p, w, axis, cosA, 0.5f * (s0 + b1)) >= 0.0f) {
        lo = min(lo, s0);
        hi = max(hi, b1);
    }
    if (b2 > b1 && smConeF(p, w, axis, cosA, 0.5f * (b1 + b2)) >= 0.0f) {
        lo = min(lo, b1);
        hi = max(hi, b2);
    }
    if (s1 > b2 && smConeF(p, w, axis, cosA, 0.5f * (b2 + s1)) >= 0.0f) {
        lo = min(lo, b2);
        hi = max(hi, s1);
    }
    if (!(hi > lo)) return false;
    float n0 = lo == s0 ? t0 : clamp(tp + lo, t0, t1);  // untouched ends stay bit-exact
    float n1 = hi == s1 ? t1 : clamp(tp + hi, t0, t1);
    if (!(n1 > n0)) return false;
    t0 = n0;
    t1 = n1;
    return true;
}

// Spot cone clip of the brief's signature: the cone of the light's outer angle.
SM_FN bool smClipRayToSpotCone(vec3 o, vec3 w, vec3 lightPos, vec3 spotDir, float cosOuter,
                               SM_INOUT(float) t0, SM_INOUT(float) t1) {
    if (cosOuter < 0.0f) return t1 > t0;  // a point light: no cone
    return smClipRayToCone(o, w, lightPos, spotDir, cosOuter, t0, t1);
}

// ------------------------------------------------------------------------------------ spot: per ray
// E(u) = d + u with d = sqrt(h^2 + u^2), without cancellation for u < 0 (far before the light, where
// d + u -> h^2 / (2|u|)): d + u = h^2 / (d - u).
SM_FN float smSpotE(float h, float u) {
    float d = smHypot(h, u);
    return u >= 0.0f ? d + u : h * (h / (d - u));
}

// Per-ray setup for smSpotSegment: closest approach, distance to the line, cone intervals on [0, tMax]
// (tMax finite: the view ray's hit distance, or the far distance for the sky).
SM_FN SmSpotRay smSpotRaySetup(vec3 o, vec3 w, SmSpotLight light, float tMax) {
    SmSpotRay r;
    vec3 q = light.position - o;
    r.tc = dot(q, w);
    vec3 c = smCrossAccurate(q, w);
    float cm = max(abs(c.x), max(abs(c.y), abs(c.z)));
    vec3 cs = c / max(cm, 1e-37f);
    float hTrue = cm * length(cs);
    // n = w x (q x w) / |q x w| = (q - t_c w) / h; any perpendicular if the light is exactly on the line.
    vec3 n = cm > 0.0f ? normalize(cross(w, cs)) : smAnyPerpendicular(w);
    // The relative floor only matters for radius <= 0: it keeps h / max(E, h) >= ~5e-18 (no denormals).
    float hFloor = max(light.radius, 1e-17f * (length(q) + abs(tMax)));
    r.h = max(max(hTrue, hFloor), 1e-30f);
    r.hRatio = min(hTrue / r.h, 1.0f);
    r.sw = dot(light.direction, w);
    r.sn = dot(light.direction, n);
    bool isSpot = light.cosOuter >= 0.0f;
    r.cosOuter = isSpot ? light.cosOuter : -2.0f;
    r.coneScale = isSpot ? smSpotConeScale(light.cosInner, light.cosOuter) : 1.0f;
    r.tOut0 = 0.0f;
    r.tOut1 = tMax;
    r.tIn0 = 0.0f;
    r.tIn1 = tMax;
    r.invRange = light.range > 0.0f ? 1.0f / light.range : 0.0f;
    if (light.range > 0.0f) {
        // The half chord of the sphere d = range (d with the clamped h, as the nodes evaluate it).
        float chord = light.range > r.h ? sqrt((light.range - r.h) * (light.range + r.h)) : 0.0f;
        r.tOut0 = max(r.tOut0, r.tc - chord);
        r.tOut1 = min(r.tOut1, r.tc + chord);
        if (!(r.tOut1 > r.tOut0)) {
            r.tOut0 = 0.0f;
            r.tOut1 = 0.0f;
        }
    }
    if (isSpot) {
        if (!(r.tOut1 > r.tOut0) ||
            !smClipRayToCone(o, w, light.position, light.direction, light.cosOuter, r.tOut0, r.tOut1)) {
            r.tOut0 = 0.0f;
            r.tOut1 = 0.0f;
        }
        // A reaches 1 where cd >= cosOuter + 1 / scale (= cosInner unless inner and outer are < 0.001 apart).
        float cosKink = light.cosOuter + 1.0f / r.coneScale;
        if (cosKink >= 1.0f ||
            !smClipRayToCone(o, w, light.position, light.direction, cosKink, r.tIn0, r.tIn1)) {
            r.tIn0 = 0.0f;
            r.tIn1 = 0.0f;
        }
    }
    return r;
}

// -------------------------------------------------------------------------------- spot: quadrature
// The integrand in psi, without the constant factor sigma_s I color (2/h): p * A * exp(-sigma_t (t_c + E)).
SM_FN vec3 smSpotNode(SmSpotRay r, SmMedium m, float E) {
    float mx = max(E, r.h);
    float eh = E / mx;
    float hh = r.h / mx;
    float e2 = eh * eh;
    float h2 = hh * hh;
    float inv = 1.0f / (e2 + h2);  // e2 + h2 in [1, 2]
    float cosT = (h2 - e2) * inv;
    float sinT = 2.0f * eh * hh * inv;
    float phase = smHgPhaseSplit(2.0f * e2 * inv, 2.0f * h2 * inv, m.g);
    // cd = dot(spotDir, x - Lpos) / |x - Lpos| with the TRUE light position (distance hRatio h from the line),
    // so the cone's boundaries are exactly where smClipRayToCone puts them even when h is clamped:
    // x - Lpos = u w - hRatio h n, u / d = -cos theta, h / d = sin theta (d with the clamped h).
    float cone = 1.0f;
    if (r.cosOuter >= -1.0f) {
        float hs = r.hRatio * sinT;
        float len = r.hRatio < 1.0f ? sqrt(cosT * cosT + hs * hs) : 1.0f;
        float cd = len > 0.0f ? -(r.sw * cosT + r.sn * hs) / len : 0.0f;
        cone = smSpotConeScaled(cd, r.cosOuter, r.coneScale);
    }
    if (r.invRange > 0.0f) cone *= smRangeWindow(mx * (e2 + h2) / (2.0f * eh), r.invRange);  // d = (E^2 + h^2) / 2E
    float path = max(r.tc + E, 0.0f);  // = d + t >= 0
    return exp(-m.sigmaT * path) * (phase * cone);
}

// Exact angle psi(Eb) - psi(Ea) in [0, pi/2), from atan(Eb/h) - atan(Ea/h) = atan(h (Eb - Ea), h^2 + Ea Eb),
// computed on quantities normalised by max(Eb, h) (no overflow, x >= (h/Eb)^2 > 0 so atan(y, x) is defined).
SM_FN float smSpotDeltaPsi(float h, float Ea, float Eb) {
    float mx = max(Eb, h);
    float hh = h / mx;
    return atan(hh * ((Eb - Ea) / mx), hh * hh + (Ea / mx) * (Eb / mx));
}

// E at local angle delta past Ea: h tan(psi(Ea) + delta) by the tan addition theorem (see header).
SM_FN float smSpotEAdvance(float h, float Ea, float delta) {
    float c = cos(delta);
    float s = sin(delta);
    float den = h * c - Ea * s;
    return den > 0.0f ? h * (Ea * c + h * s) / den : 3.0e38f;
}

SM_FN vec3 smSpotPanelNode(SmSpotRay r, SmMedium m, float Ea, float Eb, float delta) {
    return smSpotNode(r, m, clamp(smSpotEAdvance(r.h, Ea, delta), Ea, Eb));
}

// 4-point Gauss-Legendre over one panel [Ea, Eb], in the local angle.
SM_FN vec3 smSpotPanel(SmSpotRay r, SmMedium m, float Ea, float Eb) {
    float hw = 0.5f * smSpotDeltaPsi(r.h, Ea, Eb);
    vec3 s = SM_GL4_W1 * (smSpotPanelNode(r, m, Ea, Eb, hw * (1.0f - SM_GL4_X1)) +
                          smSpotPanelNode(r, m, Ea, Eb, hw * (1.0f + SM_GL4_X1))) +
             SM_GL4_W2 * (smSpotPanelNode(r, m, Ea, Eb, hw * (1.0f - SM_GL4_X2)) +
                          smSpotPanelNode(r, m, Ea, Eb, hw * (1.0f + SM_GL4_X2)));
    return s * hw;
}

// Next point of the HG grid above E (see header, grid (c)); 3e38 if none. Ratio sqrt(2) between points:
// on [x, sqrt(2) x] the HG tail ~ theta^-3 has its pole 5.8 panel half-widths away, so 4-point GL is
// good to ~1e-8 (ratio 2 measured 4e-5 against the reference).
SM_FN float smSpotHgNext(float h, float g, float E) {
    float ag = abs(g);
    if (ag <= 0.1f) return 3.0e38f;
    float width = (1.0f - min(ag, 0.999f)) / sqrt(ag);  // HG peak half-width in theta
    int jmax = clamp(int(ceil(2.0f * log2(2.0f / width))), 1, 28);
    if (g > 0.0f) {  // points h 2^(-j/2), j = jmax..0, ascending
        float lowest = h * exp2(-0.5f * float(jmax));
        if (E < lowest) return lowest;
        if (E >= h) return 3.0e38f;
        float p = h * exp2(-0.5f * float(clamp(int(ceil(2.0f * log2(h / E))) - 1, 0, jmax)));
        return p > E ? p : 1.41421356f * p;
    }
    // points h 2^(j/2), j = 0..jmax, ascending
    if (E < h) return h;
    float highest = h * exp2(0.5f * float(jmax));
    if (E >= highest) return 3.0e38f;
    float p = h * exp2(0.5f * float(clamp(int(floor(2.0f * log2(E / h))) + 1, 0, jmax)));
    return p > E ? p : min(1.41421356f * p, highest);
}

// The panels of one smooth piece [lo, hi] of E (no cone kink inside), walked one at a time. The grid
// (QUADRATURE in the header) is set up per piece; the walk's state is cheap to start, so that
// smSpotSegment can walk all its pieces in one loop: on a SIMD rasteriser every loop body runs at least
// once for every lane, so a loop per piece would cost a panel for each empty piece.
struct SmPieceGrid {
    float lo;
    float hi;
    int nUni;        // the uniform psi grid: nUni panels of stepPsi from lo
    float stepPsi;
    float firstUni;  // its first point above lo (3e38: none)
};

SM_FN SmPieceGrid smPieceGrid(SmSpotRay r, float lo, float hi) {
    SmPieceGrid g;
    g.lo = lo;
    g.hi = hi;
    float dpsi = smSpotDeltaPsi(r.h, lo, hi);
    g.nUni = clamp(int(ceil(dpsi / SM_PANEL_PSI)), 1, 16);
    g.stepPsi = dpsi / float(g.nUni);
    g.firstUni = g.nUni > 1 ? smSpotEAdvance(r.h, lo, g.stepPsi) : 3.0e38f;
    return g;
}

struct SmPanelWalk {
    SmPieceGrid g;
    float Ecur;     // start of the next panel
    int it;         // panels done in this piece
    int kUni;       // next point of each grid
    float nextUni;
    int kOpt;
    bool optGrid;   // optical-depth grid (dense media)
    float optStep;
    bool geoGrid;   // E-doubling grid towards the pole (varying extinction)
};

SM_FN SmPanelWalk smPanelWalkStart(SmPieceGrid g, SmMedium m) {
    SmPanelWalk w;
    w.g = g;
    w.Ecur = g.lo;
    w.it = 0;
    w.kUni = 1;
    w.nextUni = g.firstUni;
    w.kOpt = 1;
    float sigMax = max(m.sigmaT.x, max(m.sigmaT.y, m.sigmaT.z));
    w.optGrid = sigMax * (g.hi - g.lo) > SM_PANEL_TAU;
    w.optStep = w.optGrid ? SM_PANEL_TAU / sigMax : 0.0f;  // guarded: sigMax > 0 here
    // E = h tan(psi) has a pole at psi = pi/2: a function of E that varies there (the extinction) is not
    // polynomial-like in psi on a panel reaching towards the pole, so panels past E = h keep Eb <= 2 Ea.
    w.geoGrid = sigMax * (g.hi - g.lo) > 1e-6f;
    return w;
}

// The integral over the walk's next panel, without the factor sigma_s I color 2/h; done is set once the
// piece is finished (its end reached, or every channel decayed by e^-60 since its start).
SM_FN vec3 smPanelWalkNext(SmSpotRay r, SmMedium m, SM_INOUT(SmPanelWalk) w, SM_INOUT(bool) done) {
    float h = r.h;
    float Ea = w.g.lo;
    float Eb = w.g.hi;
    float limit = w.Ecur * 1.000001f;  // grid points closer than this are skipped (relative: E spans decades)
    while (w.kUni < w.g.nUni && w.nextUni <= limit) {
        ++w.kUni;
        w.nextUni = w.kUni < w.g.nUni ? smSpotEAdvance(h, Ea, w.g.stepPsi * float(w.kUni)) : 3.0e38f;
    }
    float sigMax = max(m.sigmaT.x, max(m.sigmaT.y, m.sigmaT.z));
    float sigMin = min(m.sigmaT.x, min(m.sigmaT.y, m.sigmaT.z));
    float nextOpt = 3.0e38f;
    if (w.optGrid && sigMax * (w.Ecur - Ea) < SM_TAU_CUTOFF) {  // quotient below < 30: no int overflow
        w.kOpt = max(w.kOpt, int(floor((w.Ecur - Ea) / w.optStep)) + 1);
        nextOpt = Ea + w.optStep * float(w.kOpt);
        if (nextOpt <= limit) nextOpt += w.optStep;
    }
    float nextHg = smSpotHgNext(h, m.g, limit);
    float nextGeo = w.geoGrid ? 2.0f * max(w.Ecur, h) : 3.0e38f;
    float Enext = min(min(Eb, nextGeo), min(w.nextUni, min(nextOpt, nextHg)));
    if (w.it == SM_MAX_PANELS - 1) Enext = Eb;
    vec3 panel = smSpotPanel(r, m, w.Ecur, Enext);
    ++w.it;
    // Every channel has decayed by e^-60 relative to the start of the piece: the rest is negligible.
    done = Enext >= Eb || sigMin * (Enext - Ea) > SM_TAU_CUTOFF;
    w.Ecur = Enext;
    return panel;
}

// Integral over one smooth piece [Ea, Eb] of E, without the factor sigma_s I color 2/h.
SM_FN vec3 smSpotPiece(SmSpotRay r, SmMedium m, float Ea, float Eb) {
    vec3 sum = vec3(0.0f);
    if (!(Eb > Ea)) return sum;
    SmPanelWalk w = smPanelWalkStart(smPieceGrid(r, Ea, Eb), m);
    bool done = false;
    for (int it = 0; it < SM_MAX_PANELS; ++it) {
        sum += smPanelWalkNext(r, m, w, done);
        if (done) break;
    }
    return sum;
}

// THE UNSHADOWED (lit) SPOT INTEGRAL over [t0, t1] (inside [0, tMax] of the setup), RGB radiance. Clips to
// the outer cone, splits at the inner-cone kink, integrates each piece. Also the per-step primitive of
// the marcher: sum over steps of smSpotSegment(r, ..., t_i, t_i+1) * V(x_mid) (docs/design.md, "The method", step 4); the
// steps then equal the whole to the quadrature accuracy.
SM_FN vec3 smSpotSegment(SmSpotRay r, SmSpotLight light, SmMedium m, float t0, float t1) {
    float a = max(t0, r.tOut0);
    float b = min(t1, r.tOut1);
    if (!(b > a)) return vec3(0.0f);
    float ia = b;
    float ib = b;
    if (r.tIn1 > r.tIn0) {
        ia = clamp(r.tIn0, a, b);
        ib = clamp(r.tIn1, a, b);
    }
    float Ea = smSpotE(r.h, a - r.tc);
    float Eia = max(smSpotE(r.h, ia - r.tc), Ea);
    float Eib = max(smSpotE(r.h, ib - r.tc), Eia);
    float Eb = max(smSpotE(r.h, b - r.tc), Eib);
    // The pieces [Ea, Eia], [Eia, Eib], [Eib, Eb]; the empty ones are skipped. Each piece's panels are
    // summed on their own and the pieces' sums added in order (the same sums as smSpotPiece per piece).
    SmPieceGrid g0 = smPieceGrid(r, Ea, Eia);
    SmPieceGrid g1 = smPieceGrid(r, Eia, Eib);
    SmPieceGrid g2 = smPieceGrid(r, Eib, Eb);
    bool has1 = Eib > Eia;
    bool has2 = Eb > Eib;
    int k = Eia > Ea ? 0 : (has1 ? 1 : (has2 ? 2 : 3));
    SmPanelWalk w = smPanelWalkStart(k == 0 ? g0 : (k == 1 ? g1 : g2), m);
    vec3 s = vec3(0.0f);
    vec3 sum = vec3(0.0f);
    for (int n = 0; n < 3 * SM_MAX_PANELS && k < 3; ++n) {
        bool done = false;
        sum += smPanelWalkNext(r, m, w, done);
        if (done) {
            s += sum;
            sum = vec3(0.0f);
            k = k == 0 ? (has1 ? 1 : (has2 ? 2 : 3)) : (k == 1 && has2 ? 2 : 3);
            w = smPanelWalkStart(k == 1 ? g1 : g2, m);
        }
    }
    return s * (m.sigmaS * light.color) * (light.intensity * (2.0f / r.h));
}

// CHEAP PER-STEP PRIMITIVE for the marcher: 2-point Gauss-Legendre in the local angle when the step is
// benign (no cone kink inside, dpsi <= pi/64, extinction change <= 0.5 optical units of the densest
// channel, E changes by at most 5-50% depending on the phase lobe's width), else the full smSpotSegment. Same units and
// constant factor as smSpotSegment. 2-point GL on such a step: relative error <~ 1e-5 (measured in
// tests/math/spot_segment_test.cpp, StepsFastSumToWhole).
// smSpotStepRule is the benign case alone: it sets benign to false (and returns 0) for a step that needs
// smSpotSegment, so that a marcher can integrate those steps after its loop. On a SIMD rasteriser every
// lane runs a branch any lane takes, so a fallback inside the loop would cost every step of every ray.
SM_FN vec3 smSpotStepRule(SmSpotRay r, SmSpotLight light, SmMedium m, float t0, float t1, SM_INOUT(bool) benign) {
    float a = max(t0, r.tOut0);
    float b = min(t1, r.tOut1);
    benign = true;
    if (!(b > a)) return vec3(0.0f);
    bool kinkInside = r.tIn1 > r.tIn0 && ((r.tIn0 > a && r.tIn0 < b) || (r.tIn1 > a && r.tIn1 < b));
    float Ea = smSpotE(r.h, a - r.tc);
    float Eb = max(smSpotE(r.h, b - r.tc), Ea);
    float dpsi = smSpotDeltaPsi(r.h, Ea, Eb);
    float sigMax = max(m.sigmaT.x, max(m.sigmaT.y, m.sigmaT.z));
    // E ratio: the pole of E(psi) at pi/2 and, for an anisotropic phase, the HG peaks at E -> 0 / E -> inf
    // (theta ~ 2E/h, pi - theta ~ 2h/E) are resolved when E changes by at most a fraction of the peak's
    // width (1 - |g|) / sqrt(|g|) within the step: 5% for g = 0.99, up to 50% for broad lobes.
    bool aniso = abs(m.g) > 0.1f;
    float ratioBase = aniso ? Ea : max(Ea, r.h);
    float allow = aniso ? clamp(0.25f * (1.0f - abs(m.g)) / sqrt(abs(m.g)), 0.05f, 0.5f) : 0.5f;
    benign = !kinkInside && dpsi <= 0.25f * SM_PANEL_PSI && sigMax * (Eb - Ea) <= 0.5f &&
             Eb <= (1.0f + allow) * ratioBase;
    if (!benign) return vec3(0.0f);
    float hw = 0.5f * dpsi;
    const float x = 0.577350269189626f;  // 2-point Gauss-Legendre node on [-1, 1], weights 1
    vec3 s = (smSpotPanelNode(r, m, Ea, Eb, hw * (1.0f - x)) + smSpotPanelNode(r, m, Ea, Eb, hw * (1.0f + x))) * hw;
    return s * (m.sigmaS * light.color) * (light.intensity * (2.0f / r.h));
}

SM_FN vec3 smSpotStep(SmSpotRay r, SmSpotLight light, SmMedium m, float t0, float t1) {
    bool benign = true;
    vec3 s = smSpotStepRule(r, light, m, t0, t1, benign);
    return benign ? s : smSpotSegment(r, light, m, t0, t1);
}

// Convenience: setup + segment for one call.
SM_FN vec3 smSpotLitSegment(vec3 o, vec3 w, SmSpotLight light, SmMedium m, float t0, float t1) {
    return smSpotSegment(smSpotRaySetup(o, w, light, t1), light, m, t0, t1);
}

// The integrand itself at t (radiance per unit length), straight from the definition, for a naive
// midpoint-rule marcher (sample * dt) and for tests. d is clamped to the light's radius.
SM_FN vec3 smSpotIntegrand(vec3 o, vec3 w, SmSpotLight light, SmMedium m, float t) {
    vec3 v = o + t * w - light.position;
    float d = max(length(v), max(light.radius, 1e-30f));
    vec3 l = v / d;
    float cone = light.cosOuter < 0.0f ? 1.0f : smSpotCone(dot(light.direction, l), light.cosInner, light.cosOuter);
    if (light.range > 0.0f) cone *= smRangeWindow(d, 1.0f / light.range);
    float phase = smHgPhase(-dot(l, w), m.g);
    return m.sigmaS * light.color * exp(-m.sigmaT * max(d + t, 0.0f)) *
           (light.intensity * phase * cone / (d * d));
}

// ------------------------------------------------------------------------------------- directional
// DIRECTIONAL CLOSED FORM. l = travel direction, k = dot(w, l), d(t) = max(0, d0 + k t) with
// d0 = dot(o - planePoint, l) (distance past the bounding plane). Phase and A are constant
// (cos theta = dot(l, -w) = -k, A = 1), there is no 1/d^2, so on a piece where d is linear or zero the
// exponent sigma_t (d + t) = alpha + beta t is linear with beta = sigma_t (1 + k) or sigma_t, both >= 0:
//
//   int_ta^tb exp(-(alpha + beta t)) dt = exp(-(alpha + beta ta)) (tb - ta) phi(beta (tb - ta)),
//   phi(x) = (1 - e^-x) / x  (smOneMinusExpOverX; phi(0) = 1 is the no-extinction limit),
//
// so only exp of a non-positive argument appears and nothing is divided by sigma_t. The piece boundary
// is where the ray crosses the plane (d0 + k t = 0), found by interpolation of the signed distances at
// the ends (no division by k).
SM_FN vec3 smExpLinearIntegral(vec3 startExponent, vec3 slope, float len) {
    vec3 x = slope * len;
    return exp(-max(startExponent, vec3(0.0f))) * len *
           vec3(smOneMinusExpOverX(x.x), smOneMinusExpOverX(x.y), smOneMinusExpOverX(x.z));
}

SM_FN vec3 smDirSegment(vec3 o, vec3 w, SmDirLight light, SmMedium m, float t0, float t1) {
    if (!(t1 > t0)) return vec3(0.0f);
    float k = clamp(dot(w, light.direction), -1.0f, 1.0f);
    float onePlusK = max(1.0f + k, 0.0f);
    float d0 = dot(o - light.planePoint, light.direction);
    float dA = d0 + k * t0;
    float dB = d0 + k * t1;
    // Two pieces [t0, tp] and [tp, t1] (either may be empty); zeroFirst: d = 0 on the first, linear on the
    // second (the ray enters the lit region through the plane), else the other way round.
    float tp = t0;
    bool zeroFirst = true;
    if (dA <= 0.0f && dB <= 0.0f) {
        tp = t1;
    } else if ((dA < 0.0f) != (dB < 0.0f)) {
        tp = clamp(t0 + (t1 - t0) * (dA / (dA - dB)), t0, t1);  // opposite signs: dA / (dA - dB) in [0, 1]
        zeroFirst = dA < 0.0f;
    }
    vec3 sigLin = m.sigmaT * onePlusK;
    vec3 sum = vec3(0.0f);
    if (zeroFirst) {
        sum += smExpLinearIntegral(m.sigmaT * t0, m.sigmaT, tp - t0);
        sum += smExpLinearIntegral(m.sigmaT * (max(d0 + k * tp, 0.0f) + tp), sigLin, t1 - tp);
    } else {
        sum += smExpLinearIntegral(m.sigmaT * (max(dA, 0.0f) + t0), sigLin, tp - t0);
        sum += smExpLinearIntegral(m.sigmaT * tp, m.sigmaT, t1 - tp);
    }
    float phase = smHgPhase(-k, m.g);
    return sum * m.sigmaS * light.color * (light.intensity * phase);
}

// The directional integrand at t (radiance per unit length), for midpoint marching and tests.
SM_FN vec3 smDirIntegrand(vec3 o, vec3 w, SmDirLight light, SmMedium m, float t) {
    float k = dot(w, light.direction);
    float d = max(dot(o + t * w - light.planePoint, light.direction), 0.0f);
    return m.sigmaS * light.color * exp(-m.sigmaT * max(d + t, 0.0f)) * (light.intensity * smHgPhase(-k, m.g));
}

#endif  // TAVS_SCATTER_MATH_GLSL
