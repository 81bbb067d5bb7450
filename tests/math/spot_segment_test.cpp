// The float smSpotSegment (the hybrid method's closed-form part and the marcher's per-step primitive)
// against the double reference on unshadowed rays, plus consistency of steps and segments.
#include "math_test_util.h"

#include <gtest/gtest.h>

#include <initializer_list>
#include <utility>
#include <vector>

namespace tavs::mathtest {
namespace {

struct RayCase {
    const char* name;
    glm::vec3 o;
    glm::vec3 w;
    float t0;
    float t1;
};

// Light at (0, 5, 0) pointing down; scene scale ~10.
std::vector<RayCase> rayCases() {
    const glm::vec3 L(0.0f, 5.0f, 0.0f);
    glm::vec3 toL = glm::vec3(0.3f, -5.0f, 0.2f);
    return {
        {"across_cone", {-10.0f, 0.0f, 0.5f}, {1.0f, 0.0f, 0.0f}, 0.0f, 20.0f},
        {"across_cone_high", {-10.0f, 3.0f, -0.4f}, glm::normalize(glm::vec3(1.0f, 0.05f, 0.02f)), 0.0f, 20.0f},
        {"near_light_below", {-10.0f, 4.99f, 0.0f}, {1.0f, 0.0f, 0.0f}, 0.0f, 20.0f},
        {"towards_light", toL, glm::normalize(L - toL + glm::vec3(0.01f, 0.0f, 0.0f)), 0.0f, 4.5f},
        {"past_light_down_axis", {1e-3f, 10.0f, 0.0f}, {0.0f, -1.0f, 0.0f}, 0.0f, 16.0f},
        {"from_under_light_away", {0.0f, 4.0f, 0.0f}, {0.0f, -1.0f, 0.0f}, 0.0f, 10.0f},
        {"inside_cone_sideways", {0.5f, 0.0f, 0.0f}, glm::normalize(glm::vec3(1.0f, 0.3f, 0.5f)), 0.0f, 12.0f},
        {"parallel_to_surface", {0.2f, 5.0f, 0.0f}, glm::normalize(glm::vec3(0.5f, -0.8660254f, 0.0f)), 0.0f, 9.0f},
        {"start_after_closest", {1.0f, 1.0f, 0.0f}, {1.0f, 0.0f, 0.0f}, 0.0f, 50.0f},
        {"long_far", {-300.0f, 1.0f, 2.0f}, glm::normalize(glm::vec3(1.0f, 0.001f, -0.002f)), 0.0f, 1000.0f},
        {"sub_segment", {-10.0f, 2.0f, 0.3f}, glm::normalize(glm::vec3(1.0f, -0.1f, 0.0f)), 8.5f, 11.0f},
    };
}

struct ConeCase {
    const char* name;
    float inner, outer;  // degrees; < 0: point light
};
const ConeCase kCones[] = {{"point", -1.0f, -1.0f}, {"spot30", 20.0f, 30.0f}, {"spot45_hard", 44.99f, 45.0f}};
const float kG[] = {-0.99f, -0.5f, 0.0f, 0.5f, 0.9f, 0.99f};
const float kSigma[] = {0.0f, 1e-3f, 0.1f, 1.0f, 10.0f};

// MEASURED (RelWithDebInfo, x86-64 gcc 12, this grid of 990 cases): max relative error 6.7e-6 per
// channel (spot30/inside_cone_sideways, g = 0.99, sigma_t = 10: optical depths ~100, where fp32 rounding
// of the path length, ~eps * sigma_t (d + t), dominates). Elsewhere ~1e-6: the Gauss-Legendre error of
// the graded panels is below fp32 rounding. Sum of steps vs the whole: 2.6e-6. Tolerance 2e-5 (3x).
constexpr double kSpotTolerance = 2e-5;

// Step i of [t0, t1] cut into n equal steps, the marcher's way (the last step ends exactly at t1).
std::pair<float, float> marchStep(float t0, float t1, int i, int n) {
    const float a = t0 + (t1 - t0) * float(i) / float(n);
    const float b = i + 1 == n ? t1 : t0 + (t1 - t0) * float(i + 1) / float(n);
    return {a, b};
}

// Calls check(ray case, its setup, medium, the whole segment) for every ray case of `light` in the media
// of phase asymmetry gs x extinction scale sigmas (sigma_s = 0.2, sigma_t = (s, 2 s, s / 2)).
template <typename Check>
void forEachRayAndMedium(const SmSpotLight& light, std::initializer_list<float> gs, std::initializer_list<float> sigmas,
                         Check check) {
    for (float g : gs) {
        for (float sig : sigmas) {
            const SmMedium m = medium(glm::vec3(0.2f), glm::vec3(sig, 2.0f * sig, 0.5f * sig), g);
            for (const RayCase& rc : rayCases()) {
                const SmSpotRay r = smSpotRaySetup(rc.o, rc.w, light, rc.t1);
                check(rc, r, m, smSpotSegment(r, light, m, rc.t0, rc.t1));
            }
        }
    }
}

TEST(SpotSegment, MatchesDoubleReferenceOnGrid) {
    double worst = 0.0;
    std::string worstName;
    int count = 0;
    for (const ConeCase& cone : kCones) {
        SmSpotLight light = spot({0.0f, 5.0f, 0.0f}, {0.0f, -1.0f, 0.0f}, cone.inner, cone.outer, 3.0f, 1e-4f);
        for (float g : kG) {
            for (float sig : kSigma) {
                SmMedium m = medium(glm::vec3(0.3f, 0.2f, 0.1f) * (sig > 0.0f ? sig : 1.0f),
                                    glm::vec3(1.0f, 2.0f, 0.5f) * sig, g);
                ref::Scene scene = spotScene(light, m);
                for (const RayCase& rc : rayCases()) {
                    SmSpotRay r = smSpotRaySetup(rc.o, rc.w, light, rc.t1);
                    glm::vec3 f = smSpotSegment(r, light, m, rc.t0, rc.t1);
                    dvec3 ref = ref::scatterUnshadowed(scene, toRef(rc.o, rc.w), rc.t0, rc.t1);
                    double e = relError(f, ref);
                    ++count;
                    if (e > worst) {
                        worst = e;
                        worstName = std::string(cone.name) + "/" + rc.name + " g=" + std::to_string(g) +
                                    " sigma=" + std::to_string(sig);
                    }
                    EXPECT_LE(e, kSpotTolerance)
                        << cone.name << "/" << rc.name << " g=" << g << " sigma=" << sig << " float=" << f.x << ","
                        << f.y << "," << f.z << " ref=" << ref.x << "," << ref.y << "," << ref.z;
                }
            }
        }
    }
    std::printf("[ measured ] spot segment vs reference: %d cases, max relative error %.3g (%s)\n", count, worst,
                worstName.c_str());
}

// Additivity: [a, c] = [a, b] + [b, c] for cuts anywhere (inside, outside the cone, at the closest
// approach). Both sides carry quadrature error, so the same tolerance as against the reference applies.
TEST(SpotSegment, IsAdditive) {
    const SmSpotLight light = spot({0.0f, 5.0f, 0.0f}, {0.0f, -1.0f, 0.0f}, 20.0f, 30.0f, 3.0f);
    forEachRayAndMedium(
        light, {-0.9f, 0.0f, 0.99f}, {0.0f, 0.5f, 20.0f},
        [&](const RayCase& rc, const SmSpotRay& r, const SmMedium& m, glm::vec3 whole) {
            for (float frac : {0.01f, 0.25f, 0.5f, 0.77f, 0.999f}) {
                float b = rc.t0 + frac * (rc.t1 - rc.t0);
                glm::vec3 parts = smSpotSegment(r, light, m, rc.t0, b) + smSpotSegment(r, light, m, b, rc.t1);
                EXPECT_LE(relError(parts, dvec3(whole), 1e-30), kSpotTolerance) << rc.name << " cut " << b;
            }
            float tcCut = glm::clamp(r.tc, rc.t0, rc.t1);  // cut exactly at the closest approach
            glm::vec3 parts = smSpotSegment(r, light, m, rc.t0, tcCut) + smSpotSegment(r, light, m, tcCut, rc.t1);
            EXPECT_LE(relError(parts, dvec3(whole), 1e-30), kSpotTolerance) << rc.name << " cut at tc";
        });
}

// The marcher's form: sum over N equal steps of the exact per-step integral equals the whole segment.
TEST(SpotSegment, StepsSumToWhole) {
    const SmSpotLight light = spot({0.0f, 5.0f, 0.0f}, {0.0f, -1.0f, 0.0f}, 20.0f, 30.0f, 3.0f);
    double worst = 0.0;
    forEachRayAndMedium(light, {-0.5f, 0.0f, 0.9f}, {0.0f, 0.3f, 5.0f},
                        [&](const RayCase& rc, const SmSpotRay& r, const SmMedium& m, glm::vec3 whole) {
                            for (int n : {1, 2, 7, 64, 256}) {
                                glm::dvec3 sum(0.0);
                                for (int i = 0; i < n; ++i) {
                                    const auto [a, b] = marchStep(rc.t0, rc.t1, i, n);
                                    sum += dvec3(smSpotSegment(r, light, m, a, b));
                                }
                                double e = relError(glm::vec3(sum), dvec3(whole), 1e-30);
                                worst = std::max(worst, e);
                                EXPECT_LE(e, kSpotTolerance)
                                    << rc.name << " n=" << n << " g=" << m.g << " sigma=" << m.sigmaT.x;
                            }
                        });
    std::printf("[ measured ] sum of steps vs whole segment: max relative difference %.3g\n", worst);
}

// The cheap step (2-point GL where benign, else the full segment) summed over N steps. MEASURED: max
// relative difference 4.1e-6 against the whole segment; tolerance 2e-5 as for the segment itself.
TEST(SpotSegment, StepsFastSumToWhole) {
    const SmSpotLight light = spot({0.0f, 5.0f, 0.0f}, {0.0f, -1.0f, 0.0f}, 20.0f, 30.0f, 3.0f);
    double worst = 0.0;
    int fastSteps = 0;
    int total = 0;
    forEachRayAndMedium(
        light, {-0.99f, 0.0f, 0.9f}, {0.0f, 0.3f, 5.0f},
        [&](const RayCase& rc, const SmSpotRay& r, const SmMedium& m, glm::vec3 whole) {
            for (int n : {8, 64, 512}) {
                glm::dvec3 sum(0.0);
                for (int i = 0; i < n; ++i) {
                    const auto [a, b] = marchStep(rc.t0, rc.t1, i, n);
                    glm::vec3 fast = smSpotStep(r, light, m, a, b);
                    glm::vec3 full = smSpotSegment(r, light, m, a, b);
                    if (n == 512 && full != glm::vec3(0.0f)) {  // steps outside the cone are 0 both ways
                        if (fast != full) ++fastSteps;
                        ++total;
                    }
                    sum += dvec3(fast);
                }
                double e = relError(glm::vec3(sum), dvec3(whole), 1e-30);
                worst = std::max(worst, e);
                EXPECT_LE(e, kSpotTolerance) << rc.name << " n=" << n << " g=" << m.g << " sigma=" << m.sigmaT.x;
            }
        });
    EXPECT_GT(fastSteps, total / 3);  // the cheap path is actually taken for fine steps
    std::printf(
        "[ measured ] fast steps vs whole segment: max relative difference %.3g (%d of %d steps fast at n=512)\n",
        worst, fastSteps, total);
}

// smSpotSegment walks the panels of its three pieces (outer cone to the kink, inside it, back out) in one
// loop; each piece's panels must be exactly those smSpotPiece takes for the piece alone, summed the same way.
TEST(SpotSegment, OneLoopOverThePiecesEqualsEachPieceAlone) {
    for (const ConeCase& cone : kCones) {
        const SmSpotLight light = spot({0.0f, 5.0f, 0.0f}, {0.0f, -1.0f, 0.0f}, cone.inner, cone.outer, 3.0f, 1e-4f);
        forEachRayAndMedium(
            light, {-0.9f, 0.0f, 0.5f, 0.99f}, {0.0f, 0.3f, 20.0f},
            [&](const RayCase& rc, const SmSpotRay& r, const SmMedium& m, glm::vec3 whole) {
                const float a = std::max(rc.t0, r.tOut0), b = std::min(rc.t1, r.tOut1);
                glm::vec3 pieces(0.0f);
                if (b > a) {
                    const bool kink = r.tIn1 > r.tIn0;
                    const float ia = kink ? glm::clamp(r.tIn0, a, b) : b, ib = kink ? glm::clamp(r.tIn1, a, b) : b;
                    const float Ea = smSpotE(r.h, a - r.tc);
                    const float Eia = std::max(smSpotE(r.h, ia - r.tc), Ea);
                    const float Eib = std::max(smSpotE(r.h, ib - r.tc), Eia);
                    const float Eb = std::max(smSpotE(r.h, b - r.tc), Eib);
                    pieces = smSpotPiece(r, m, Ea, Eia);
                    pieces += smSpotPiece(r, m, Eia, Eib);
                    pieces += smSpotPiece(r, m, Eib, Eb);
                    pieces = pieces * (m.sigmaS * light.color) * (light.intensity * (2.0f / r.h));
                }
                EXPECT_EQ(whole, pieces) << cone.name << "/" << rc.name << " g=" << m.g << " sigma=" << m.sigmaT.x;
            });
    }
}

// smSpotStepRule is smSpotStep's cheap case alone: where it says benign it gives smSpotStep's value, and
// elsewhere smSpotStep is the whole segment quadrature.
TEST(SpotSegment, StepRuleIsTheCheapCaseOfTheStep) {
    const SmSpotLight light = spot({0.0f, 5.0f, 0.0f}, {0.0f, -1.0f, 0.0f}, 20.0f, 30.0f, 3.0f);
    int benignSteps = 0, otherSteps = 0;
    forEachRayAndMedium(light, {-0.99f, 0.0f, 0.9f}, {0.0f, 0.3f, 5.0f},
                        [&](const RayCase& rc, const SmSpotRay& r, const SmMedium& m, glm::vec3) {
                            for (int n : {8, 64, 512}) {
                                for (int i = 0; i < n; ++i) {
                                    const auto [a, b] = marchStep(rc.t0, rc.t1, i, n);
                                    bool benign = false;
                                    const glm::vec3 rule = smSpotStepRule(r, light, m, a, b, benign);
                                    const glm::vec3 step = smSpotStep(r, light, m, a, b);
                                    if (benign) {
                                        EXPECT_EQ(rule, step) << rc.name << " step " << i << "/" << n;
                                        ++benignSteps;
                                    } else {
                                        EXPECT_EQ(rule, glm::vec3(0.0f));
                                        EXPECT_EQ(step, smSpotSegment(r, light, m, a, b)) << rc.name << " step " << i;
                                        ++otherSteps;
                                    }
                                }
                            }
                        });
    EXPECT_GT(benignSteps, 0);
    EXPECT_GT(otherSteps, 0);
}

// Shadowed marching against the reference: a sphere occluder; the float marcher adds
// smSpotSegment(step) * V(step midpoint) with V from the analytic test, so the only error is V's
// quantisation: at most the step that contains each shadow boundary is misassigned, i.e. the error is
// bounded by sum over boundaries of (integrand near the boundary) * dt, plus the segment tolerance.
TEST(SpotSegment, MarchingWithAnalyticVisibilityIsBoundedByBoundarySteps) {
    SmSpotLight light = spot({0.0f, 5.0f, 0.0f}, {0.0f, -1.0f, 0.0f}, 30.0f, 40.0f, 3.0f);
    SmMedium m = medium(glm::vec3(0.1f), glm::vec3(0.2f, 0.3f, 0.4f), 0.3f);
    ref::Scene scene = spotScene(light, m);
    scene.spheres.push_back(ref::Sphere{dvec3(0.0, 2.5, 0.0), 0.8});
    glm::vec3 o(-6.0f, 0.5f, 0.2f);
    glm::vec3 w = glm::normalize(glm::vec3(1.0f, 0.02f, 0.0f));
    float t1 = 12.0f;
    ref::Ray ray = toRef(o, w);
    dvec3 truth = ref::scatter(scene, ray, 0.0, t1);
    std::vector<std::pair<double, double>> lit = ref::litIntervals(scene, ray, 0.0, t1);
    ASSERT_EQ(lit.size(), 2u);  // the sphere's shadow cuts the lit cone section in two
    std::vector<double> boundaries = {lit[0].second, lit[1].first};
    SmSpotRay r = smSpotRaySetup(o, w, light, t1);
    for (int n : {16, 61, 256, 1000, 4096}) {
        double dt = t1 / n;
        double bound = 0.0;
        for (double b : boundaries)
            for (double x : {b - dt, b, b + dt}) bound = std::max(bound, ref::integrand(scene, ray, x).x * dt);
        bound = 2.0 * bound / truth.x + kSpotTolerance;
        glm::dvec3 sum(0.0);
        for (int i = 0; i < n; ++i) {
            const auto [a, b] = marchStep(0.0f, t1, i, n);
            if (ref::visible(scene, toD(o + 0.5f * (a + b) * w))) sum += dvec3(smSpotSegment(r, light, m, a, b));
        }
        EXPECT_LE(std::abs(sum.x / truth.x - 1.0), bound) << "n=" << n;
        EXPECT_LT(bound, 40.0 / n) << "n=" << n;  // the bound itself shrinks like 1/n
    }
}

}  // namespace
}  // namespace tavs::mathtest
