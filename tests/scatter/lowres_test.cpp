// Reduced-resolution marching (docs/scattering.md, "Reduced-resolution marching"): march_lowres marches one
// sample pixel per block, upsample interpolates by depth and march_refine re-marches the pixels the refine
// rule marks. The truth is the scale-1 render of the same scene and settings:
//   * every sample is its sample pixel's scale-1 value, and every unrefined pixel is the upsample, here
//     computed on the CPU from those values with the same filter (tight: float rounding only);
//   * the refine mask (the Mask AOV) is the rule computed on the CPU, and contains every depth-edge pixel;
//   * refined pixels are their scale-1 values blended with that upsample by the rule's weight (their
//     scale-1 values at weight 1);
//   * the image is within the error targets of scale 1, and on a thin occluder in front of a bright
//     shaft no depth-edge pixel is worse than the interior;
//   * scale 1 is the unscaled path, bit for bit; every scale stays finite and >= 0 across the medium's range.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "scatter/accuracy_scenes.h"

namespace tavs::test::scatter {
namespace {

struct Images {
    std::vector<float> scatter, depth, mask;  // RGBA each (depth and mask replicated), row 0 at the top
    uint32_t width = 0, height = 0;
    std::vector<std::string> plan, timed;
};

Images renderImages(const scene::Scene& sc, render::RendererSettings settings, int frames = 1) {
    TestRenderer run(sc, settings);
    render::Renderer& r = run.renderer();
    Images out;
    out.width = settings.width;
    out.height = settings.height;
    for (int k = 0; k < frames; ++k) {
        render::FrameRequest req;
        if (k == frames - 1) req.readback = {render::Aov::Scatter, render::Aov::Depth, render::Aov::Mask};
        run.frame(uint64_t(k), req);
    }
    const uint64_t last = uint64_t(frames - 1);
    out.scatter = r.readAov(render::Aov::Scatter, last);
    out.depth = r.readAov(render::Aov::Depth, last);
    out.mask = r.readAov(render::Aov::Mask, last);
    for (const auto& p : r.lastPlan().passes) out.plan.push_back(p.name);
    if (auto t = r.lastTimings())
        for (const auto& p : t->passes) out.timed.push_back(p.name);
    return out;
}

render::RendererSettings scaled(render::RendererSettings s, uint32_t scale) {
    s.marchScale = scale;
    return s;
}

// The CPU twin of shaders/common/lowres.glsl, upsample.comp, lowres_curvature.comp and refine_cells.comp, written from the
// rule in docs/scattering.md, in the shaders' float arithmetic.
class LowresRule {
public:
    LowresRule(const Images& full, uint32_t scale, const frame::RefineRule& rule)
        : img_(full), s_(int(scale)), w_(int(full.width)), h_(int(full.height)), rule_(rule) {
        nx_ = (w_ + s_ - 1) / s_;
        ny_ = (h_ + s_ - 1) / s_;
        double sum[3] = {0, 0, 0};
        for (int by = 0; by < ny_; ++by)
            for (int bx = 0; bx < nx_; ++bx)
                for (int c = 0; c < 3; ++c) sum[c] += sample(bx, by, c);
        mean_ = float(std::max({sum[0], sum[1], sum[2]}) / double(nx_ * ny_));
    }

    int sampleCoord(int b, int size) const { return std::min(b * s_ + s_ / 2, size - 1); }
    float distance(int x, int y) const { return img_.depth[4 * size_t(y * w_ + x)]; }
    // Sample (bx, by): the scale-1 value of its sample pixel.
    float sample(int bx, int by, int c) const {
        bx = std::clamp(bx, 0, nx_ - 1);
        by = std::clamp(by, 0, ny_ - 1);
        return img_.scatter[4 * size_t(sampleCoord(by, h_) * w_ + sampleCoord(bx, w_)) + size_t(c)];
    }

    struct Axis {
        int b0, b1;
        float f;
    };
    Axis axis(int p, int size, int n) const {
        Axis a;
        const int q = p - s_ / 2;
        a.b0 = std::clamp(q >= 0 ? q / s_ : -1, 0, n - 1);
        const int x0 = sampleCoord(a.b0, size);
        a.b1 = p >= x0 ? std::min(a.b0 + 1, n - 1) : a.b0;
        const int x1 = sampleCoord(a.b1, size);
        a.f = x1 > x0 ? std::clamp(float(p - x0) / float(x1 - x0), 0.0f, 1.0f) : 0.0f;
        return a;
    }

    // The upsampled value of pixel (x, y), channel c.
    float upsample(int x, int y, int c) const {
        const Axis ax = axis(x, w_, nx_), ay = axis(y, h_, ny_);
        const int bx[4] = {ax.b0, ax.b1, ax.b0, ax.b1}, by[4] = {ay.b0, ay.b0, ay.b1, ay.b1};
        const float wt[4] = {(1.0f - ax.f) * (1.0f - ay.f), ax.f * (1.0f - ay.f), (1.0f - ax.f) * ay.f, ax.f * ay.f};
        const float d = distance(x, y);
        float bilinear = 0.0f, nearest = 0.0f, gap = 3.0e38f;
        bool same = true;
        for (int k = 0; k < 4; ++k) {
            const float v = sample(bx[k], by[k], c);
            const float ds = distance(sampleCoord(bx[k], w_), sampleCoord(by[k], h_));
            bilinear += wt[k] * v;
            same = same && std::max(d, ds) <= std::min(d, ds) * (1.0f + rule_.depthTolerance);
            if (std::abs(ds - d) < gap) {
                gap = std::abs(ds - d);
                nearest = v;
            }
        }
        return same ? bilinear : nearest;
    }

    // The rule's weight of pixel (x, y)'s full-resolution march against its upsample (refined where > 0).
    float weight(int x, int y) const {
        const Axis ax = axis(x, w_, nx_), ay = axis(y, h_, ny_);
        float lo = distance(x, y), hi = lo, peak = 0.0f, curvature = 0.0f;
        for (int byi : {ay.b0, ay.b1})
            for (int bxi : {ax.b0, ax.b1}) {
                // The block's min and max distance.
                for (int py = byi * s_; py < std::min(byi * s_ + s_, h_); ++py)
                    for (int px = bxi * s_; px < std::min(bxi * s_ + s_, w_); ++px) {
                        lo = std::min(lo, distance(px, py));
                        hi = std::max(hi, distance(px, py));
                    }
                for (int c = 0; c < 3; ++c) {
                    peak = std::max(peak, sample(bxi, byi, c));
                    const float v = sample(bxi, byi, c);
                    curvature =
                        std::max(curvature, std::abs(sample(bxi - 1, byi, c) - 2.0f * v + sample(bxi + 1, byi, c)));
                    curvature =
                        std::max(curvature, std::abs(sample(bxi, byi - 1, c) - 2.0f * v + sample(bxi, byi + 1, c)));
                }
            }
        const bool edge = !(hi <= lo * (1.0f + rule_.depthTolerance));
        if (edge) return 1.0f;
        const float tolerance = rule_.valueTolerance * std::max(peak, mean_);
        const float ratio = tolerance > 0.0f ? curvature / tolerance : (curvature > 0.0f ? 2.0f : 0.0f);
        if (rule_.blendBand <= 0.0f) return ratio > 1.0f ? 1.0f : 0.0f;
        return std::clamp((ratio - (1.0f - rule_.blendBand)) / rule_.blendBand, 0.0f, 1.0f);
    }
    bool refine(int x, int y) const { return weight(x, y) > 0.0f; }

    // Whether (x, y) has an 8-neighbour across a depth edge (distances beyond the rule's ratio).
    bool depthEdge(int x, int y) const {
        const float d = distance(x, y);
        for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx) {
                const int xx = x + dx, yy = y + dy;
                if (xx < 0 || yy < 0 || xx >= w_ || yy >= h_) continue;
                const float e = distance(xx, yy);
                if (std::max(d, e) > std::min(d, e) * (1.0f + rule_.depthTolerance)) return true;
            }
        return false;
    }

private:
    const Images& img_;
    int s_, w_, h_, nx_ = 0, ny_ = 0;
    frame::RefineRule rule_;
    float mean_ = 0.0f;
};

float peakOf(const std::vector<float>& rgba) {
    float p = 0.0f;
    for (size_t i = 0; i < rgba.size(); ++i)
        if (i % 4 != 3) p = std::max(p, rgba[i]);
    return p;
}

// A thin pole (about 2 pixels wide at 96 x 96) close to the camera, in front of the spot light's bright
// shaft, plus the room's box occluder: depth edges with a bright shaft on one side.
TestScene thinOccluderScene() {
    TestScene s = spotRoom("ThinOccluder");
    addBox(s, {-0.6f, 2.2f, -0.5f}, {0.2f, 2.6f, 0.3f});
    addBox(s, {1.20f, 0.0f, 1.28f}, {1.23f, 4.0f, 1.31f});
    return s;
}

struct Case {
    const char* name;
    bool defaultScene;
    frame::ScatterMethod method;
    uint32_t scale;
    uint32_t width, height;  // odd sizes: the last blocks are partial
};

scene::Scene caseScene(const Case& c) {
    return c.defaultScene ? bundledScene("assets/default_scene.glb") : thinOccluderScene().engine;
}

render::RendererSettings caseSettings(const Case& c) {
    render::RendererSettings s = settingsFor(c.width, c.method, 64);
    s.height = c.height;
    return s;
}

class LowresVsScaleOne : public GpuTest, public ::testing::WithParamInterface<Case> {};

TEST_P(LowresVsScaleOne, UpsampleAndRefineMaskFollowTheRule) {
    const Case& c = GetParam();
    const scene::Scene sc = caseScene(c);
    const render::RendererSettings base = caseSettings(c);
    const Images one = renderImages(sc, base);
    const Images low = renderImages(sc, scaled(base, c.scale));
    for (const char* pass : {"march_lowres", "distance_minmax", "upsample", "lowres_mean", "lowres_curvature",
                             "refine_cells", "refine_classify", "march_refine"})
        EXPECT_TRUE(contains(low.plan, pass)) << pass << " is not in the plan";
    EXPECT_FALSE(contains(one.plan, "march_lowres")) << "scale 1 marches every pixel";
    EXPECT_EQ(low.depth, one.depth) << "the surface pass does not depend on the scale";

    const LowresRule rule(one, c.scale, base.refine);
    const float peak = peakOf(one.scatter);
    ASSERT_GT(peak, 0.0f);
    const int w = int(c.width), h = int(c.height);
    size_t refined = 0, ruleMismatch = 0, edges = 0, edgesMissed = 0, upsampleOff = 0, refineOff = 0;
    double worstUpsample = 0.0, worstRefine = 0.0;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const size_t i = size_t(y * w + x);
            const bool marked = low.mask[4 * i] > 0.5f;
            refined += marked;
            ruleMismatch += marked != rule.refine(x, y);
            if (rule.depthEdge(x, y)) {
                ++edges;
                edgesMissed += !marked;
            }
            const float wt = rule.weight(x, y);
            for (int ch = 0; ch < 3; ++ch) {
                const float got = low.scatter[4 * i + size_t(ch)];
                if (marked) {
                    // The march blended with the upsample by the rule's weight (the march itself at weight 1).
                    const float m = one.scatter[4 * i + size_t(ch)];
                    const float want = wt >= 1.0f ? m : wt * m + (1.0f - wt) * rule.upsample(x, y, ch);
                    const double e = std::abs(double(got) - want) / peak;
                    worstRefine = std::max(worstRefine, e);
                    refineOff += e > 1e-6;
                } else {
                    const double e = std::abs(double(got) - rule.upsample(x, y, ch)) / peak;
                    worstUpsample = std::max(worstUpsample, e);
                    upsampleOff += e > 1e-6;
                }
            }
        }
    std::printf(
        "[%s] refined %zu of %d px (%.2f%%), rule mismatches %zu, depth-edge px %zu (missed %zu), "
        "upsample vs CPU max %.2e of peak, refined vs scale 1 max %.2e of peak\n",
        c.name, refined, w * h, 100.0 * double(refined) / double(w * h), ruleMismatch, edges, edgesMissed,
        worstUpsample, worstRefine);
    EXPECT_GT(edges, 0u) << "the scene must have depth edges";
    EXPECT_EQ(edgesMissed, 0u) << "every depth-edge pixel is refined";
    // The GPU sums the mean in float in another order: a pixel at the tolerance may fall either way.
    EXPECT_LE(ruleMismatch, size_t(w * h) / 500) << "the refine mask is the rule";
    // Float rounding of the bilinear weights (the CPU evaluates the same float expressions).
    EXPECT_EQ(upsampleOff, 0u) << "unrefined pixels are the upsample of the scale-1 samples (worst " << worstUpsample
                               << " of peak)";
    EXPECT_EQ(refineOff, 0u) << "refined pixels are their full-resolution march blended by the rule's weight (worst "
                             << worstRefine << " of peak)";
}

INSTANTIATE_TEST_SUITE_P(Cases, LowresVsScaleOne,
                         ::testing::Values(Case{"DefaultHybrid2", true, frame::ScatterMethod::Hybrid, 2, 97, 83},
                                           Case{"DefaultHybrid4", true, frame::ScatterMethod::Hybrid, 4, 97, 83},
                                           Case{"DefaultFull2", true, frame::ScatterMethod::Full, 2, 64, 64},
                                           Case{"ThinHybrid2", false, frame::ScatterMethod::Hybrid, 2, 96, 96},
                                           Case{"ThinHybrid4", false, frame::ScatterMethod::Hybrid, 4, 96, 96},
                                           Case{"ThinFull4", false, frame::ScatterMethod::Full, 4, 61, 59}),
                         [](const ::testing::TestParamInfo<Case>& p) { return std::string(p.param.name); });

// The targets against scale 1 (relative RMSE 0.5% at scale 2, 1.5% at scale 4) on the default scene,
// and on the thin occluder: no depth-edge pixel worse than the worst interior pixel (edge pixels are refined,
// so their error is the march's rounding; a pixel taking a value across the edge would be off by the
// shaft's brightness).
class LowresAccuracy : public GpuTest, public ::testing::WithParamInterface<uint32_t> {};

TEST_P(LowresAccuracy, DefaultSceneWithinTarget) {
    const uint32_t scale = GetParam();
    const scene::Scene sc = bundledScene("assets/default_scene.glb");
    const render::RendererSettings base = settingsFor(256, frame::ScatterMethod::Hybrid, 64);
    const Images one = renderImages(sc, base), low = renderImages(sc, scaled(base, scale));
    const double e = relRmse(low.scatter, one.scatter);
    std::printf("[default scene 256^2 hybrid, scale %u] relRMSE %.3e vs scale 1\n", scale, e);
    EXPECT_LE(e, scale == 2 ? 5e-3 : 1.5e-2);
}

TEST_P(LowresAccuracy, ThinOccluderEdgesNoWorseThanInterior) {
    const uint32_t scale = GetParam();
    const TestScene s = thinOccluderScene();
    const render::RendererSettings base = settingsFor(96, frame::ScatterMethod::Hybrid, 64);
    const Images one = renderImages(s.engine, base), low = renderImages(s.engine, scaled(base, scale));
    const LowresRule rule(one, scale, base.refine);
    const float peak = peakOf(one.scatter);
    double edgeMax = 0.0, interiorMax = 0.0;
    size_t edges = 0;
    for (int y = 0; y < 96; ++y)
        for (int x = 0; x < 96; ++x) {
            const size_t i = size_t(y * 96 + x);
            double e = 0.0;
            for (int c = 0; c < 3; ++c)
                e = std::max(e,
                             std::abs(double(low.scatter[4 * i + size_t(c)]) - one.scatter[4 * i + size_t(c)]) / peak);
            if (rule.depthEdge(x, y)) {
                ++edges;
                edgeMax = std::max(edgeMax, e);
            } else {
                interiorMax = std::max(interiorMax, e);
            }
        }
    const double e = relRmse(low.scatter, one.scatter);
    std::printf(
        "[thin occluder 96^2 hybrid, scale %u] relRMSE %.3e; max error of peak: %zu edge px %.2e, "
        "interior %.2e\n",
        scale, e, edges, edgeMax, interiorMax);
    EXPECT_GT(edges, 50u) << "the pole must cut the image";
    EXPECT_LE(edgeMax, std::max(interiorMax, 1e-6)) << "a depth-edge pixel took a value across the edge";
    EXPECT_LE(e, scale == 2 ? 5e-3 : 1.5e-2);
}

INSTANTIATE_TEST_SUITE_P(Scales, LowresAccuracy, ::testing::Values(2u, 4u),
                         [](const ::testing::TestParamInfo<uint32_t>& p) { return "scale" + std::to_string(p.param); });

class Lowres : public GpuTest {};

// Scale 1 is the unscaled path: the same passes and the same bits.
TEST_F(Lowres, ScaleOneIsTheFullResolutionPath) {
    const scene::Scene sc = bundledScene("assets/default_scene.glb");
    for (const auto method : {frame::ScatterMethod::Full, frame::ScatterMethod::Hybrid}) {
        render::RendererSettings plain = settingsFor(48, method, 32);
        const Images a = renderImages(sc, plain), b = renderImages(sc, scaled(plain, 1));
        EXPECT_EQ(a.plan, b.plan);
        EXPECT_EQ(a.scatter, b.scatter) << methodName(method) << ": scale 1 must be bit-identical";
        EXPECT_TRUE(std::all_of(b.mask.begin(), b.mask.end(), [&](float v) { return v == b.mask[0]; }))
            << "scale 1 has no refine mask";
    }
}

// Every step of the chain is its own timed pass in the march stage, per light in a scene of several.
TEST_F(Lowres, PassesAreTimedPerLight) {
    TestScene s = thinOccluderScene();
    setPoint(s, {1.0f, 3.0f, -1.0f}, 8.0f, 1);
    const Images f = renderImages(s.engine, scaled(settingsFor(40, frame::ScatterMethod::Hybrid, 16), 2), 2);
    for (const char* pass : {"march_lowres", "upsample", "lowres_mean", "lowres_curvature", "refine_cells",
                             "refine_classify", "march_refine"})
        for (const char* light : {"[light 0]", "[light 1]"})
            EXPECT_TRUE(contains(f.timed, std::string(pass) + light)) << pass << light << " is not timed";
    EXPECT_TRUE(contains(f.timed, "distance_minmax"));
    // Several lights: the scatter AOV is their sum, each light refined under its own mask bit.
    const Images one = renderImages(s.engine, settingsFor(40, frame::ScatterMethod::Hybrid, 16), 2);
    EXPECT_LE(relRmse(f.scatter, one.scatter), 1.5e-2);
}

// Stress: the medium's range, full and hybrid, at every scale: finite and >= 0 everywhere.
TEST_F(Lowres, StressFiniteAndNonNegative) {
    for (float sigmaT : {1e-7f, 1e-2f, 1.0f, 50.0f}) {
        TestScene s = thinOccluderScene();
        setMedium(s, glm::vec3(0.5f * sigmaT), glm::vec3(0.5f * sigmaT), 0.2f);
        for (const auto method : {frame::ScatterMethod::Full, frame::ScatterMethod::Hybrid})
            for (uint32_t scale : {1u, 2u, 4u}) {
                render::RendererSettings st = scaled(settingsFor(37, method, 16), scale);
                st.height = 29;
                const Images f = renderImages(s.engine, st);
                size_t bad = 0;
                for (size_t i = 0; i < f.scatter.size(); ++i)
                    if (i % 4 != 3 && !(std::isfinite(f.scatter[i]) && f.scatter[i] >= 0.0f)) ++bad;
                EXPECT_EQ(bad, 0u) << "sigma_t " << sigmaT << " " << methodName(method) << " scale " << scale;
            }
    }
}

}  // namespace
}  // namespace tavs::test::scatter
