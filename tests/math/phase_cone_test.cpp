// Phase function, spot falloff and cone clipping of scatter_math.
#include "math_test_util.h"

#include <gtest/gtest.h>

#include <random>

namespace tavs::mathtest {
namespace {

TEST(Phase, IsotropicIsExactlyInv4Pi) {
    for (float c : {-1.0f, -0.3f, 0.0f, 0.5f, 1.0f}) EXPECT_EQ(smHgPhase(c, 0.0f), SM_INV_4PI);
    EXPECT_FLOAT_EQ(SM_INV_4PI, float(1.0 / (4.0 * 3.14159265358979323846)));
}

// The split form (no cancellation in 1 + g^2 - 2gc) against the textbook formula in double, and
// normalisation: 2 pi int_0^pi p(cos theta) sin theta dtheta = 1 (midpoint rule in theta, 2e5 cells).
TEST(Phase, MatchesTextbookAndIsNormalised) {
    for (float g : {-0.99f, -0.5f, 0.0f, 0.3f, 0.9f, 0.99f}) {
        double worst = 0.0;
        double integral = 0.0;
        const int n = 200000;
        for (int i = 0; i < n; ++i) {
            double th = (i + 0.5) * 3.14159265358979323846 / n;
            double c = std::cos(th);
            double f = smHgPhase(float(c), g);
            worst = std::max(worst, std::abs(f / ref::hgPhase(double(float(c)), g) - 1.0));
            integral += f * std::sin(th) * (3.14159265358979323846 / n) * 2.0 * 3.14159265358979323846;
        }
        EXPECT_LE(worst, 1e-6) << "g=" << g;            // measured <= 3.6e-7
        EXPECT_NEAR(integral, 1.0, 2e-5) << "g=" << g;  // midpoint error of the g = 0.99 peak ~1e-6
    }
}

// Sign convention: theta is the angle between the light's travel direction and the direction towards
// the eye, so g > 0 must brighten a view looking towards the light, g < 0 a view looking away.
TEST(Phase, ForwardScatteringBrightensViewTowardsTheLight) {
    SmSpotLight light = spot({0.0f, 5.0f, 0.0f}, {0.0f, -1.0f, 0.0f}, -1.0f, -1.0f);
    glm::vec3 o(0.3f, -5.0f, 0.0f);
    glm::vec3 towards = glm::normalize(light.position - o);
    auto L = [&](glm::vec3 w, float g) {
        return smSpotLitSegment(o, w, light, medium(glm::vec3(0.1f), glm::vec3(0.1f), g), 0.0f, 9.0f).x;
    };
    EXPECT_GT(L(towards, 0.8f), 5.0f * L(towards, -0.8f));
    EXPECT_GT(L(-towards, -0.8f), 5.0f * L(-towards, 0.8f));
    SmDirLight sun = dirLight({0.0f, -1.0f, 0.0f}, {0.0f, 10.0f, 0.0f});
    SmMedium fwd = medium(glm::vec3(0.1f), glm::vec3(0.1f), 0.8f);
    SmMedium bwd = medium(glm::vec3(0.1f), glm::vec3(0.1f), -0.8f);
    glm::vec3 up(0.0f, 1.0f, 0.0f);  // looking up into the sun
    EXPECT_GT(smDirSegment(glm::vec3(0.0f), up, sun, fwd, 0.0f, 5.0f).x,
              5.0f * smDirSegment(glm::vec3(0.0f), up, sun, bwd, 0.0f, 5.0f).x);
}

TEST(SpotCone, MatchesKhrFormula) {
    for (float inner : {0.0f, 0.3f, 0.5f, 0.7849f}) {
        float outer = 0.785f;
        for (float ang = 0.0f; ang < 1.2f; ang += 0.01f) {
            double cd = std::cos(double(ang));
            double scale = 1.0 / std::max(0.001, std::cos(double(inner)) - std::cos(double(outer)));
            double a = std::clamp(cd * scale - std::cos(double(outer)) * scale, 0.0, 1.0);
            EXPECT_NEAR(smSpotCone(float(cd), std::cos(inner), std::cos(outer)), a * a, 2e-4)
                << "inner " << inner << " angle " << ang;  // fp32 cosines near the edge; scale <= 1000
        }
    }
    EXPECT_EQ(smSpotCone(1.0f, 0.9f, 0.8f), 1.0f);
    EXPECT_EQ(smSpotCone(0.7f, 0.9f, 0.8f), 0.0f);
}

// Brute force: the hull of the inside samples of F on a dense grid. The clip's ends must lie within a
// grid spacing (+ fp32 slack) of it, and emptiness must agree unless the interval is below the spacing.
void checkClip(glm::vec3 o, glm::vec3 w, glm::vec3 apex, glm::vec3 axis, float cosA, float t0, float t1,
               const char* what) {
    const int n = 20000;
    double h = double(t1 - t0) / n;
    double lo = 1e300;
    double hi = -1e300;
    glm::dvec3 p = toD(o) - toD(apex);
    for (int i = 0; i <= n; ++i) {
        double t = t0 + i * h;
        glm::dvec3 v = p + t * toD(w);
        if (glm::dot(v, toD(axis)) >= double(cosA) * glm::length(v)) {
            lo = std::min(lo, t);
            hi = std::max(hi, t);
        }
    }
    float a = t0;
    float b = t1;
    bool hit = smClipRayToCone(o, w, apex, axis, cosA, a, b);
    double slack = h + 1e-4 * std::max(1.0, double(std::abs(t1)));
    if (hi < lo) {  // brute force found nothing: the clip may at most return a sliver
        if (hit) {
            EXPECT_LE(b - a, slack) << what;
        }
        return;
    }
    if (hi - lo > 2.0 * slack) {
        ASSERT_TRUE(hit) << what;
    }
    if (!hit) return;
    EXPECT_NEAR(a, lo, slack) << what;
    EXPECT_NEAR(b, hi, slack) << what;
}

TEST(ConeClip, SpecialCases) {
    glm::vec3 apex(0.0f, 5.0f, 0.0f);
    glm::vec3 axis(0.0f, -1.0f, 0.0f);
    float c30 = std::cos(glm::radians(30.0f));
    checkClip({-10.0f, 0.0f, 0.0f}, {1.0f, 0.0f, 0.0f}, apex, axis, c30, 0.0f, 20.0f, "across");
    checkClip({0.0f, 10.0f, 0.0f}, {0.0f, -1.0f, 0.0f}, apex, axis, c30, 0.0f, 20.0f, "through apex along axis");
    checkClip({-3.0f, 8.0f, 0.0f}, glm::normalize(glm::vec3(1.0f, -1.0f, 0.0f)), apex, axis, c30, 0.0f, 20.0f,
              "through apex oblique (outside -> apex -> outside)");
    for (float deg : {29.9f, 30.1f}) {  // into the apex just inside / just outside the surface
        float r = glm::radians(deg);
        glm::vec3 dir(std::sin(r), std::cos(r), 0.0f);  // from below-left towards the apex
        checkClip(apex - 6.0f * dir, dir, apex, axis, c30, 0.0f, 20.0f, "into the apex near the surface");
    }
    {  // exactly on the surface (up to rounding): either answer is right, but it must stay in [0, apex]
        glm::vec3 dir = glm::normalize(glm::vec3(1.0f, 1.7320508f, 0.0f));
        float a = 0.0f;
        float b = 20.0f;
        if (smClipRayToCone(apex - 6.0f * dir, dir, apex, axis, c30, a, b)) {
            EXPECT_GE(a, 0.0f);
            EXPECT_LE(b, 6.0f + 1e-3f);
        }
    }
    checkClip(apex, {0.0f, -1.0f, 0.0f}, apex, axis, c30, 0.0f, 20.0f, "camera at apex looking in");
    checkClip(apex, {1.0f, 0.0f, 0.0f}, apex, axis, c30, 0.0f, 20.0f, "camera at apex looking out");
    checkClip(apex, glm::normalize(glm::vec3(0.5f, -0.8660254f, 0.0f)), apex, axis, c30, 0.0f, 20.0f,
              "camera at apex along the surface");
    checkClip({0.0f, 0.0f, 0.0f}, glm::normalize(glm::vec3(1.0f, -0.2f, 0.3f)), apex, axis, c30, 0.0f, 20.0f,
              "camera inside looking out");
    checkClip({0.2f, 5.0f, 0.0f}, glm::normalize(glm::vec3(0.5f, -0.8660254f, 0.0f)), apex, axis, c30, 0.0f, 20.0f,
              "parallel to the surface, inside");
    checkClip({-0.2f, 5.0f, 0.0f}, glm::normalize(glm::vec3(0.5f, -0.8660254f, 0.0f)), apex, axis, c30, 0.0f, 20.0f,
              "parallel to the surface, crossing");
    checkClip({-10.0f, 6.0f, 0.0f}, {1.0f, 0.0f, 0.0f}, apex, axis, c30, 0.0f, 20.0f, "behind the light (back nappe)");
    checkClip({-10.0f, 4.99f, 0.0f}, {1.0f, 0.0f, 0.0f}, apex, axis, c30, 0.0f, 20.0f, "close under the apex");
    checkClip({-1e4f, 4.9f, 0.0f}, {1.0f, 0.0f, 0.0f}, apex, axis, c30, 9000.0f, 11000.0f, "far camera, close pass");
    checkClip({0.0f, 0.0f, 0.0f}, {0.0f, 1.0f, 0.0f}, apex, axis, 0.0f, 0.0f, 20.0f, "hemisphere cone (cos 0)");
    checkClip({-10.0f, 0.0f, 0.0f}, {1.0f, 0.0f, 0.0f}, apex, axis, c30, 0.0f, 5.0f, "segment ends before the cone");
    checkClip({-1.0f, 0.0f, 0.0f}, {1.0f, 0.0f, 0.0f}, apex, axis, c30, 0.0f, 1.5f, "segment inside");
    // Exact contracts.
    float a = 0.0f;
    float b = 20.0f;
    EXPECT_FALSE(smClipRayToCone({-10.0f, 6.0f, 0.0f}, {1.0f, 0.0f, 0.0f}, apex, axis, c30, a, b));
    EXPECT_EQ(a, 0.0f);
    EXPECT_EQ(b, 20.0f);  // untouched on a miss
    a = 1.0f;
    b = 1.5f;
    EXPECT_TRUE(smClipRayToCone({-1.0f, 0.0f, 0.0f}, {1.0f, 0.0f, 0.0f}, apex, axis, c30, a, b));
    EXPECT_EQ(a, 1.0f);
    EXPECT_EQ(b, 1.5f);  // fully inside: bit-exact
    a = 3.0f;
    b = 2.0f;
    EXPECT_FALSE(smClipRayToCone({-1.0f, 0.0f, 0.0f}, {1.0f, 0.0f, 0.0f}, apex, axis, c30, a, b));
}

TEST(ConeClip, RandomRaysAgreeWithBruteForce) {
    std::mt19937 rng(1234);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    for (int i = 0; i < 400; ++i) {
        glm::vec3 apex(u(rng), 3.0f + u(rng), u(rng));
        glm::vec3 axis = glm::normalize(glm::vec3(0.3f * u(rng), -1.0f, 0.3f * u(rng)));
        float cosA = std::cos(0.05f + 0.7f * (0.5f + 0.5f * u(rng)));
        glm::vec3 o(6.0f * u(rng), 6.0f * u(rng), 6.0f * u(rng));
        glm::vec3 w = glm::normalize(glm::vec3(u(rng), u(rng), u(rng)) + 1e-3f);
        checkClip(o, w, apex, axis, cosA, 0.0f, 15.0f, "random");
    }
}

}  // namespace
}  // namespace tavs::mathtest
