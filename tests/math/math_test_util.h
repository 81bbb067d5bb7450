// Helpers shared by the tests of the scattering maths: float <-> double scene conversion and error norms.
#pragma once

#include "core/scatter_math.h"
#include "support/reference_integrator.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace tavs::mathtest {

using namespace tavs::sm;
using glm::dvec3;

inline dvec3 toD(const glm::vec3& v) { return dvec3(v); }

inline ref::Medium toRef(const SmMedium& m) {
    ref::Medium r;
    r.sigmaS = toD(m.sigmaS);
    r.sigmaT = toD(m.sigmaT);
    r.g = m.g;
    return r;
}

// A reference scene without occluders holding the medium and the fields every light type has. The float
// inputs are converted exactly, so the comparison measures the float evaluation, not the input rounding.
template <typename FloatLight>
ref::Scene lightScene(ref::LightType type, const FloatLight& l, const SmMedium& m) {
    ref::Scene s;
    s.light.type = type;
    s.light.direction = toD(l.direction);
    s.light.intensity = l.intensity;
    s.light.color = toD(l.color);
    s.medium = toRef(m);
    return s;
}

inline ref::Scene spotScene(const SmSpotLight& l, const SmMedium& m) {
    ref::Scene s = lightScene(ref::LightType::Spot, l, m);
    s.light.position = toD(l.position);
    s.light.cosInner = l.cosInner;
    s.light.cosOuter = l.cosOuter;
    s.light.radius = l.radius;
    return s;
}

inline ref::Scene dirScene(const SmDirLight& l, const SmMedium& m) {
    ref::Scene s = lightScene(ref::LightType::Directional, l, m);
    s.light.planePoint = toD(l.planePoint);
    return s;
}

// The float direction is unit only to ~1 ulp; the reference gets it normalised in double. (Not doing so
// shifts cos theta by ~6e-8, which near the HG peak of g = 0.99, where 1 - cos theta ~ 1e-6 matters
// against (1 - g)^2 = 1e-4, moves the reference by 1e-3. The float code is immune: it only uses
// h / E ratios, which do not depend on |w|.)
inline ref::Ray toRef(const glm::vec3& o, const glm::vec3& w) { return ref::Ray{toD(o), glm::normalize(toD(w))}; }

// Per-channel relative error; channels whose reference is below `floor` (deep fp32 underflow of the
// extinction) are compared absolutely against the floor.
inline double relError(const glm::vec3& f, const dvec3& r, double floor = 1e-30) {
    double e = 0.0;
    for (int c = 0; c < 3; ++c) e = std::max(e, std::abs(double(f[c]) - r[c]) / std::max(std::abs(r[c]), floor));
    return e;
}

inline bool finiteNonNegative(const glm::vec3& v) {
    for (int c = 0; c < 3; ++c)
        if (!std::isfinite(v[c]) || v[c] < 0.0f) return false;
    return true;
}

inline SmMedium medium(glm::vec3 sigmaS, glm::vec3 sigmaT, float g) {
    SmMedium m;
    m.sigmaS = sigmaS;
    m.sigmaT = sigmaT;
    m.g = g;
    return m;
}

// cosOuter < 0: point light.
inline SmSpotLight spot(glm::vec3 pos, glm::vec3 dir, float innerDeg, float outerDeg, float intensity = 1.0f,
                        float radius = 1e-4f) {
    SmSpotLight l;
    l.position = pos;
    l.direction = glm::normalize(dir);
    l.cosInner = innerDeg < 0.0f ? -1.0f : std::cos(glm::radians(innerDeg));
    l.cosOuter = outerDeg < 0.0f ? -1.0f : std::cos(glm::radians(outerDeg));
    l.intensity = intensity;
    l.color = glm::vec3(1.0f, 0.8f, 0.6f);
    l.radius = radius;
    l.range = 0.0f;
    return l;
}

inline SmDirLight dirLight(glm::vec3 dir, glm::vec3 planePoint, float intensity = 1.0f) {
    SmDirLight l;
    l.direction = glm::normalize(dir);
    l.planePoint = planePoint;
    l.intensity = intensity;
    l.color = glm::vec3(1.0f, 0.8f, 0.6f);
    return l;
}

}  // namespace tavs::mathtest
