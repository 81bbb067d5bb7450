// Stress: every extreme of DESIGN.md's "Known pitfalls" must give finite, non-negative radiance; exact
// zeros and closed-form limits where they exist; scale invariance against the reference.
#include "math_test_util.h"

#include <gtest/gtest.h>

namespace tavs::mathtest {
namespace {

const float kSigmas[] = {0.0f, 1e-7f, 1e-3f, 1.0f, 50.0f, 1e3f};
const float kGs[] = {-0.99f, 0.0f, 0.99f};
const float kScales[] = {1e-3f, 1.0f, 1e4f};
const float kIntensities[] = {1e-6f, 1e6f};

struct StressRay {
    const char* name;
    glm::vec3 o;  // in units of the scene scale; light at (0, 5, 0) pointing down
    glm::vec3 w;
    float t1;  // in units of the scene scale (t_hit up to 1e6 is reached with the scale 1e4)
};

std::vector<StressRay> stressRays() {
    return {
        {"light_exactly_on_ray", {0.0f, 10.0f, 0.0f}, {0.0f, -1.0f, 0.0f}, 20.0f},
        {"light_exactly_on_ray_horizontal", {-5.0f, 5.0f, 0.0f}, {1.0f, 0.0f, 0.0f}, 100.0f},
        {"light_1e-6_away", {-5.0f, 5.0f + 1e-6f, 0.0f}, {1.0f, 0.0f, 0.0f}, 10.0f},
        {"camera_at_light", {0.0f, 5.0f, 0.0f}, glm::normalize(glm::vec3(0.1f, -1.0f, 0.0f)), 50.0f},
        {"camera_at_light_looking_out", {0.0f, 5.0f, 0.0f}, {1.0f, 0.0f, 0.0f}, 50.0f},
        {"grazing_cone", {0.2f, 5.0f, 0.0f}, glm::normalize(glm::vec3(0.5f, -0.8660254f, 0.0f)), 30.0f},
        {"grazing_tangent", {-10.0f, 0.0f, 2.8867513f}, {1.0f, 0.0f, 0.0f}, 30.0f},
        {"very_long", {-50.0f, 0.0f, 0.3f}, glm::normalize(glm::vec3(1.0f, 0.01f, 0.0f)), 100.0f},
        {"towards_light_from_far", {0.0f, -95.0f, 1e-3f}, {0.0f, 1.0f, 0.0f}, 99.0f},
    };
}

TEST(Stress, SpotNeverNanInfOrNegative) {
    int count = 0;
    for (float scale : kScales)
        for (float sig : kSigmas)
            for (float g : kGs)
                for (float intensity : kIntensities)
                    for (const StressRay& sr : stressRays()) {
                        for (float outer : {-1.0f, 30.0f}) {
                            SmSpotLight light =
                                spot(glm::vec3(0.0f, 5.0f, 0.0f) * scale, {0.0f, -1.0f, 0.0f},
                                     outer < 0.0f ? -1.0f : 20.0f, outer, intensity * scale * scale, 1e-4f * scale);
                            SmMedium m = medium(glm::vec3(0.5f, 0.3f, 0.1f) * (sig / scale),
                                                glm::vec3(1.0f, 2.0f, 0.5f) * (sig / scale), g);
                            glm::vec3 o = sr.o * scale;
                            float t1 = sr.t1 * scale;
                            SmSpotRay r = smSpotRaySetup(o, sr.w, light, t1);
                            glm::vec3 whole = smSpotSegment(r, light, m, 0.0f, t1);
                            ASSERT_TRUE(finiteNonNegative(whole))
                                << sr.name << " scale " << scale << " sigma " << sig << " g " << g << " I " << intensity
                                << " -> " << whole.x << "," << whole.y << "," << whole.z;
                            for (int i = 0; i < 16; ++i) {  // steps too
                                glm::vec3 s =
                                    smSpotSegment(r, light, m, t1 * float(i) / 16.0f, t1 * float(i + 1) / 16.0f);
                                ASSERT_TRUE(finiteNonNegative(s)) << sr.name << " step " << i;
                            }
                            ASSERT_TRUE(finiteNonNegative(smSpotIntegrand(o, sr.w, light, m, 0.5f * t1))) << sr.name;
                            ++count;
                        }
                    }
    EXPECT_GT(count, 1000);
}

TEST(Stress, DirectionalNeverNanInfOrNegative) {
    for (float scale : kScales)
        for (float sig : kSigmas)
            for (float g : kGs)
                for (float intensity : kIntensities)
                    for (glm::vec3 w : {glm::vec3(0.0f, 1.0f, 0.0f), glm::vec3(0.0f, -1.0f, 0.0f),
                                        glm::normalize(glm::vec3(1.0f, 1e-7f, 0.0f)), glm::vec3(1.0f, 0.0f, 0.0f)}) {
                        SmDirLight light =
                            dirLight({0.0f, -1.0f, 0.0f}, glm::vec3(0.0f, 5.0f, 0.0f) * scale, intensity);
                        SmMedium m =
                            medium(glm::vec3(0.5f) * (sig / scale), glm::vec3(1.0f, 2.0f, 0.5f) * (sig / scale), g);
                        for (float t1 : {1e-6f, 1.0f, 100.0f})
                            for (glm::vec3 o :
                                 {glm::vec3(0.0f), glm::vec3(0.0f, 5.0f, 0.0f), glm::vec3(0.0f, 9.0f, 0.0f)}) {
                                glm::vec3 f = smDirSegment(o * scale, w, light, m, 0.0f, t1 * scale);
                                ASSERT_TRUE(finiteNonNegative(f)) << scale << " " << sig << " " << t1;
                            }
                    }
}

TEST(Stress, ZeroScatteringIsExactlyZero) {
    for (float sig : kSigmas)
        for (const StressRay& sr : stressRays()) {
            SmSpotLight light = spot({0.0f, 5.0f, 0.0f}, {0.0f, -1.0f, 0.0f}, 20.0f, 30.0f, 1e6f);
            SmMedium m = medium(glm::vec3(0.0f), glm::vec3(sig), 0.99f);
            EXPECT_EQ(smSpotLitSegment(sr.o, sr.w, light, m, 0.0f, sr.t1), glm::vec3(0.0f)) << sr.name;
            SmDirLight sun = dirLight({0.0f, -1.0f, 0.0f}, {0.0f, 5.0f, 0.0f}, 1e6f);
            EXPECT_EQ(smDirSegment(sr.o, sr.w, sun, m, 0.0f, sr.t1), glm::vec3(0.0f)) << sr.name;
        }
}

// sigma_t = 0, g = 0, no cone: I sigma_s / (4 pi h) (atan((t1 - t_c)/h) - atan((t0 - t_c)/h)).
// MEASURED: max relative error 2.5e-6 (scales 1e-3 .. 1e4, rays through / next to / from the light);
// tolerance 1e-5.
TEST(Stress, NoExtinctionMatchesClosedForm) {
    double worst = 0.0;
    for (float scale : kScales)
        for (const StressRay& sr : stressRays()) {
            SmSpotLight light =
                spot(glm::vec3(0.0f, 5.0f, 0.0f) * scale, {0.0f, -1.0f, 0.0f}, -1.0f, -1.0f, 1.0f, 1e-4f * scale);
            SmMedium m = medium(glm::vec3(0.7f), glm::vec3(0.0f), 0.0f);
            glm::vec3 o = sr.o * scale;
            float t0 = 0.1f * sr.t1 * scale;
            float t1 = sr.t1 * scale;
            glm::dvec3 q = toD(light.position) - toD(o);
            glm::dvec3 w = glm::normalize(toD(sr.w));
            double tc = glm::dot(q, w);
            double h = std::max(glm::length(glm::cross(q, w)), double(light.radius));
            double exact =
                0.7 / (4.0 * 3.14159265358979323846 * h) * (std::atan((t1 - tc) / h) - std::atan((t0 - tc) / h));
            glm::vec3 f = smSpotLitSegment(o, sr.w, light, m, t0, t1);
            double e = std::abs(f.x / (exact * light.color.x) - 1.0);
            worst = std::max(worst, e);
            EXPECT_LE(e, 1e-5) << sr.name << " scale " << scale;
        }
    std::printf("[ measured ] sigma_t = 0 vs atan closed form: max relative error %.3g\n", worst);
}

// The physics is scale invariant (positions * s, sigma / s, intensity * s^2 gives the same radiance);
// the float code must be too, and must match the reference at every scale.
// MEASURED: max relative error 3.9e-6 (scales 1e-3, 1 and 1e4 alike); tolerance 2e-5.
TEST(Stress, ScaleInvariantAgainstReference) {
    double worst = 0.0;
    for (float scale : kScales)
        for (float g : {-0.9f, 0.0f, 0.9f})
            for (float sig : {0.0f, 0.3f}) {
                SmSpotLight light = spot(glm::vec3(0.0f, 5.0f, 0.0f) * scale, {0.0f, -1.0f, 0.0f}, 20.0f, 30.0f,
                                         3.0f * scale * scale, 1e-4f * scale);
                SmMedium m = medium(glm::vec3(0.2f) / scale, glm::vec3(sig, 2.0f * sig, 0.5f * sig) / scale, g);
                ref::Scene scene = spotScene(light, m);
                for (const StressRay& sr : stressRays()) {
                    if (std::string(sr.name).find("exactly") != std::string::npos) continue;  // n is arbitrary there
                    glm::vec3 o = sr.o * scale;
                    float t1 = sr.t1 * scale;
                    glm::vec3 f = smSpotLitSegment(o, sr.w, light, m, 0.0f, t1);
                    dvec3 r = ref::scatterUnshadowed(scene, toRef(o, sr.w), 0.0, t1);
                    double e = relError(f, r, 1e-10);  // results are O(1) at every scale: 1e-10 is "zero"
                    worst = std::max(worst, e);
                    EXPECT_LE(e, 2e-5) << sr.name << " scale " << scale << " g " << g << " sigma " << sig << " " << f.x
                                       << " vs " << r.x;
                }
            }
    std::printf("[ measured ] scaled scenes vs reference: max relative error %.3g\n", worst);
}

}  // namespace
}  // namespace tavs::mathtest
