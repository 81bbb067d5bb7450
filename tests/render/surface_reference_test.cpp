// The surface and depth AOVs against a double-precision CPU reference (analytic_surface.h) on a scene
// built in code: a floor, a back wall and a box floating above the floor, in an absorbing, scattering
// medium, lit by a spot light (and directional and point variants; the point light's PCF reads its
// cube faces, clamped inside each).
//
// Compared pixels: only those whose 3x3 neighbourhood has one face and one analytic visibility
// (rasterisation coverage at silhouettes and face edges never enters), and whose shadow-map filter
// footprint (PCF radius + 1 for the 2x2 hardware compare + 1 for shadow-map coverage, in texels) sees
// one visibility and one face (shadow edges, and the top face's depth leaking into the PCF taps of a
// grazing side face, never enter). What is left is the shading formula evaluated in fp32 at an interpolated
// position: a few ulps per operation (world position from perspective-correct interpolation ~1e-6
// relative, exp/pow ~1e-6), so kRelTol = 1e-4 has ~20x headroom on lavapipe's measured 5e-6 and
// still catches any missing or wrong factor (the smallest one in this scene, exp(-sigma_t d_light),
// is ~0.7, a 30% error). kAbsTol covers values near zero (the cone's edge, where A -> 0).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <vector>

#include <gtest/gtest.h>

#include "render/analytic_surface.h"
#include "render/box_scene.h"
#include "support/gpu_test.h"

namespace tavs::test {
namespace {

constexpr double kRelTol = 1e-4;
constexpr double kAbsTol = 1e-6;
constexpr double kDepthRelTol = 1e-5;  // |p - camera| in fp32 from an interpolated position: ~1e-6 measured
constexpr uint32_t kSize = 128;

render::RendererSettings settings() {
    render::RendererSettings r;
    r.width = r.height = kSize;
    r.surface.ambient = {0.03f, 0.02f, 0.01f};
    // The default slope bias (4) covers the PCF kernel: DefaultBiasIsAcneFree below checks it.
    return r;
}

const char* lightName(scene::LightType t) {
    return t == scene::LightType::Spot ? "Spot" : t == scene::LightType::Point ? "Point" : "Directional";
}

struct Comparison {
    size_t compared = 0, misses = 0, bad = 0, badDepth = 0, darker = 0;
    size_t byState[3] = {0, 0, 0};  // unlit, lit, in a shadow
    double worstRel = 0.0, worstDepthRel = 0.0;
};

// Renders b with rs and compares the surface and depth AOVs with the reference; reports up to
// `maxReports` failing pixels through gtest when `report` is set.
Comparison compare(const Built& b, const render::RendererSettings& rs, bool report) {
    const RenderResult r = renderScene(b.scene, rs);
    const auto ref = analytic::Scene::from(b.scene, b.boxes, rs.surface.ambient);
    const int W = int(rs.width), H = int(rs.height);
    const double footprintTexels = rs.surface.pcfRadius + 2.0;
    const double spotFov =
        std::min(2.0 * b.scene.lights[0].outerConeAngle * 1.05 + 0.02, 170.0 * 3.14159265358979 / 180.0);

    // Analytic hit, visibility and radiance per pixel; key = face * 2 + V, -1 for a miss.
    const size_t n = size_t(W) * size_t(H);
    std::vector<int> key(n), state(n, 0);
    std::vector<char> uniformFootprint(n, 1);
    std::vector<std::optional<analytic::Hit>> hits(n);
    std::vector<glm::dvec3> expected(n, glm::dvec3(0.0));
    for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x) {
            glm::dvec3 o, d;
            analytic::cameraRay(b.scene.camera, x, y, W, H, o, d);
            const size_t i = size_t(y * W + x);
            hits[i] = ref.trace(o, d);
            if (!hits[i]) {
                key[i] = -1;
                continue;
            }
            expected[i] = ref.surface(*hits[i], &state[i]);
            key[i] = hits[i]->face * 2 + (ref.visible(hits[i]->p) ? 1 : 0);
            if (state[i] != 0)
                uniformFootprint[i] =
                    ref.shadowFootprintUniform(*hits[i], footprintTexels, double(rs.shadow.size), spotFov);
        }
    auto comparable = [&](int x, int y) {
        if (x < 1 || y < 1 || x >= W - 1 || y >= H - 1 || !uniformFootprint[size_t(y * W + x)]) return false;
        const int k = key[size_t(y * W + x)];
        for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx)
                if (key[size_t((y + dy) * W + x + dx)] != k) return false;
        return true;
    };

    Comparison c;
    const int maxReports = report ? 5 : 0;
    for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x) {
            const size_t i = size_t(y * W + x);
            if (!comparable(x, y)) continue;
            const float* s = &r.surface[4 * i];
            const float depth = r.depth[4 * i];
            if (!hits[i]) {
                // A miss: exactly the camera's far distance (the clear value) and no surface radiance.
                ++c.misses;
                if ((depth != b.scene.camera.zfar || s[0] != 0.0f || s[1] != 0.0f || s[2] != 0.0f) &&
                    int(++c.bad) <= maxReports)
                    ADD_FAILURE() << "miss at (" << x << "," << y << "): depth " << depth << ", surface " << s[0] << " "
                                  << s[1] << " " << s[2];
                continue;
            }
            ++c.compared;
            ++c.byState[state[i]];
            bool pixelBad = false, pixelDarker = false;
            for (int ch = 0; ch < 3; ++ch) {
                const double e = expected[i][ch], err = std::abs(double(s[ch]) - e);
                c.worstRel = std::max(c.worstRel, err / std::max(std::abs(e), 1e-3));
                if (err > kRelTol * std::abs(e) + kAbsTol) {
                    pixelBad = true;
                    pixelDarker = pixelDarker || double(s[ch]) < e;
                    if (int(c.bad) < maxReports)
                        ADD_FAILURE() << "surface at (" << x << "," << y << ") channel " << ch << ": got " << s[ch]
                                      << ", expected " << e << " (face " << hits[i]->face << ", state " << state[i]
                                      << ")";
                }
            }
            c.bad += pixelBad ? 1 : 0;
            c.darker += pixelDarker ? 1 : 0;
            const double t = hits[i]->t, derr = std::abs(double(depth) - t) / t;
            c.worstDepthRel = std::max(c.worstDepthRel, derr);
            if (derr > kDepthRelTol && int(++c.badDepth) <= maxReports)
                ADD_FAILURE() << "depth at (" << x << "," << y << "): got " << depth << ", expected " << t;
        }
    std::printf(
        "surface reference (%s, slope bias %.2f): %zu hit pixels compared (%zu lit, %zu in a shadow, %zu unlit), "
        "%zu misses; %zu outside tolerance (%zu darker); worst relative error %.3g (tol %.g), depth %.3g (tol %.g)\n",
        lightName(b.scene.lights[0].type), double(rs.shadow.biasSlope), c.compared, c.byState[1], c.byState[2],
        c.byState[0], c.misses, c.bad, c.darker, c.worstRel, kRelTol, c.worstDepthRel, kDepthRelTol);
    return c;
}

class SurfaceReference : public GpuTest, public ::testing::WithParamInterface<scene::LightType> {};

TEST_P(SurfaceReference, MatchesAnalyticSurfaceAndDepth) {
    const Comparison c = compare(buildScene(GetParam()), settings(), true);
    EXPECT_EQ(c.bad, 0u);
    EXPECT_EQ(c.badDepth, 0u);
    // The comparison must cover the image: most pixels, lit, shadowed and missing ones.
    const size_t n = size_t(kSize) * kSize;
    EXPECT_GT(c.compared + c.misses, n / 2);
    EXPECT_GT(c.byState[1], n / 10);
    EXPECT_GT(c.byState[2], n / 200);
    EXPECT_GT(c.misses, size_t(kSize));
}

// PCF radius r reads (r + 1/2) texels along x and y, where a receiver's depth changes by 2 (r + 1/2)
// slopes: a smaller default slope bias (1.75 was) self-shadows diagonal-slope receivers (acne).
TEST_P(SurfaceReference, DefaultBiasIsAcneFree) {
    render::RendererSettings rs = settings();
    ASSERT_EQ(rs.shadow.biasSlope, render::RendererSettings{}.shadow.biasSlope);
    const Comparison c = compare(buildScene(GetParam()), rs, false);
    EXPECT_EQ(c.bad, 0u) << c.darker << " of " << c.compared << " pixels darker than the reference (shadow acne)";
}

INSTANTIATE_TEST_SUITE_P(Lights, SurfaceReference,
                         ::testing::Values(scene::LightType::Spot, scene::LightType::Directional,
                                           scene::LightType::Point),
                         [](const ::testing::TestParamInfo<scene::LightType>& p) {
                             return std::string(lightName(p.param));
                         });

}  // namespace
}  // namespace tavs::test
