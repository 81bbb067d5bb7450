// No NaN or Inf can enter the temporal history, under the numerical extremes of the stress
// tests: extreme media, phase functions, intensities and a very long far plane, on a moving
// scene. Every frame of the temporal method is the persistent history image itself; each one must be
// finite and non-negative at every pixel, and equal the per-frame hybrid result (within 1e-4 of the
// peak, exactly where hybrid is exactly 0) -- so nothing non-finite was written and then reused.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>

#include <gtest/gtest.h>

#include "temporal/temporal_scenes.h"
#include "temporal/temporal_sequence.h"

namespace tavs::test {
namespace {

struct StressCase {
    const char* name;
    std::function<void(scene::Scene&)> apply;
};

void setSigmaT(scene::Scene& s, float sigmaT) {
    s.medium.sigmaS = glm::vec3(0.8f * sigmaT);
    s.medium.sigmaA = glm::vec3(0.2f * sigmaT);
}

const StressCase kCases[] = {
    {"Sigma1em7", [](scene::Scene& s) { setSigmaT(s, 1e-7f); }},
    {"Sigma50", [](scene::Scene& s) { setSigmaT(s, 50.0f); }},
    {"Sigma1e3", [](scene::Scene& s) { setSigmaT(s, 1e3f); }},
    {"GMinus099", [](scene::Scene& s) { s.medium.g = -0.99f; }},
    {"GPlus099", [](scene::Scene& s) { s.medium.g = 0.99f; }},
    {"Intensity1em6", [](scene::Scene& s) { s.lights[0].intensity = 1e-6f; }},
    {"Intensity1e6", [](scene::Scene& s) { s.lights[0].intensity = 1e6f; }},
    {"Far1e6", [](scene::Scene& s) { s.camera.zfar = 1e6f; }},
};

class TemporalStress : public GpuTest, public ::testing::WithParamInterface<size_t> {};

TEST_P(TemporalStress, HistoryStaysFiniteAndExact) {
    const StressCase& c = kCases[GetParam()];
    scene::Scene scene = temporalScene(Motion::Fast);
    c.apply(scene);
    const int frames = 10;
    const uint32_t size = 48;
    const Sequence temporal = renderSequence(scene, frame::ScatterMethod::Temporal, frames, size, 16, 256);
    const Sequence hybrid = renderSequence(scene, frame::ScatterMethod::Hybrid, frames, size, 16, 256);
    int masked = 0;
    for (int k = 0; k < frames; ++k) {
        const auto& t = temporal.scatter[size_t(k)];
        const auto& h = hybrid.scatter[size_t(k)];
        size_t bad = 0;
        for (size_t i = 0; i < t.size(); ++i)
            if (i % 4 != 3) bad += !std::isfinite(t[i]) || t[i] < 0.0f;
        EXPECT_EQ(bad, 0u) << c.name << " frame " << k << ": non-finite or negative history pixels";
        const ImageDiff d = diffAgainst(t, h);
        EXPECT_LE(d.worst, 1e-4f * d.peak)
            << c.name << " frame " << k << " (" << temporal.decisions[size_t(k)].reason << ")";
        masked += temporal.decisions[size_t(k)].mode == render::TemporalMode::Masked;
    }
    std::printf("[ temporal stress ] %s: %d masked frames of %d\n", c.name, masked, frames);
}

INSTANTIATE_TEST_SUITE_P(Extremes, TemporalStress, ::testing::Range(size_t(0), std::size(kCases)),
                         [](const ::testing::TestParamInfo<size_t>& p) { return std::string(kCases[p.param].name); });

}  // namespace
}  // namespace tavs::test
