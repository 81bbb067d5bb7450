// The directional light's closed form against the double reference and against its own limits.
#include "math_test_util.h"

#include <gtest/gtest.h>

namespace tavs::mathtest {
namespace {

// MEASURED: max relative error 2.1e-6 over the grid (fp32 rounding of the exponent and of phi).
constexpr double kDirTolerance = 1e-5;

TEST(Directional, MatchesDoubleReferenceOnGrid) {
    double worst = 0.0;
    const glm::vec3 dirs[] = {{0.0f, -1.0f, 0.0f}, {0.3f, -1.0f, 0.2f}, {1.0f, -0.05f, 0.0f}};
    const glm::vec3 views[] = {{1.0f, 0.0f, 0.0f},
                               {0.0f, 1.0f, 0.0f},
                               {0.0f, -1.0f, 0.0f},
                               glm::normalize(glm::vec3(0.2f, 0.9f, -0.1f)),
                               glm::normalize(glm::vec3(1.0f, -0.3f, 0.4f))};
    // plane y = 4: the camera at y = 0 is inside; at y = 6 it starts outside (before the plane).
    const glm::vec3 origins[] = {{0.0f, 0.0f, 0.0f}, {0.0f, 6.0f, 0.0f}};
    for (glm::vec3 ld : dirs)
        for (float g : {-0.9f, 0.0f, 0.7f, 0.99f})
            for (float sig : {0.0f, 1e-4f, 0.05f, 1.0f, 20.0f}) {
                SmDirLight light = dirLight(ld, {0.0f, 4.0f, 0.0f}, 2.0f);
                SmMedium m = medium(glm::vec3(0.3f, 0.2f, 0.1f), glm::vec3(1.0f, 2.0f, 0.5f) * sig, g);
                ref::Scene scene = dirScene(light, m);
                for (glm::vec3 o : origins)
                    for (glm::vec3 w : views)
                        for (float t1 : {0.5f, 10.0f, 300.0f}) {
                            glm::vec3 f = smDirSegment(o, w, light, m, 0.0f, t1);
                            dvec3 r = ref::scatterUnshadowed(scene, toRef(o, w), 0.0, t1);
                            double e = relError(f, r);
                            worst = std::max(worst, e);
                            EXPECT_LE(e, kDirTolerance) << "g=" << g << " sigma=" << sig << " t1=" << t1;
                        }
            }
    std::printf("[ measured ] directional vs reference: max relative error %.3g\n", worst);
}

TEST(Directional, NoExtinctionIsLength) {
    SmDirLight light = dirLight({0.0f, -1.0f, 0.0f}, {0.0f, 100.0f, 0.0f}, 2.0f);
    SmMedium m = medium(glm::vec3(0.5f), glm::vec3(0.0f), 0.0f);
    glm::vec3 f = smDirSegment(glm::vec3(0.0f), {1.0f, 0.0f, 0.0f}, light, m, 1.0f, 4.0f);
    EXPECT_FLOAT_EQ(f.x, 0.5f * 2.0f * SM_INV_4PI * 3.0f);
}

TEST(Directional, StepsSumToWholeAndAdditive) {
    SmDirLight light = dirLight({0.2f, -1.0f, 0.1f}, {0.0f, 4.0f, 0.0f}, 2.0f);
    SmMedium m = medium(glm::vec3(0.2f), glm::vec3(0.3f, 1.0f, 3.0f), 0.5f);
    glm::vec3 o(0.0f, 7.0f, 0.0f);
    glm::vec3 w = glm::normalize(glm::vec3(1.0f, -0.8f, 0.1f));  // starts before the plane, crosses it
    glm::vec3 whole = smDirSegment(o, w, light, m, 0.0f, 12.0f);
    for (int n : {1, 3, 100, 1000}) {
        glm::dvec3 sum(0.0);
        for (int i = 0; i < n; ++i)
            sum += dvec3(smDirSegment(o, w, light, m, 12.0f * float(i) / float(n), 12.0f * float(i + 1) / float(n)));
        EXPECT_LE(relError(glm::vec3(sum), dvec3(whole)), kDirTolerance) << n;
    }
}

}  // namespace
}  // namespace tavs::mathtest
