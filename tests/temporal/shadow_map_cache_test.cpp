// The kept shadow maps (render/shadow_map_cache.*): while the light and the static casters hold still, a
// temporal frame copies the static casters' kept depth and draws only the movers on top, and a frame in
// which no mover moved uses the last map and its min/max pyramid again with no pass at all. The map must
// equal the one hybrid draws from every caster, bit for bit, on every frame: with moving occluders, a
// light that moves and then stops, point lights' cube atlases, new geometry and a moving camera; the kept
// min/max pyramid, updated over what the movers changed, must equal hybrid's whole build. The plan shows
// when each image is built, used and bypassed.
#include <cstring>

#include <gtest/gtest.h>

#include "support/gpu_test.h"
#include "support/image_diff.h"
#include "temporal/temporal_scenes.h"

namespace tavs::test {
namespace {

render::RendererSettings cacheSettings(frame::ScatterMethod method, frame::MarchMode march) {
    render::RendererSettings s;
    s.march = march;
    s.width = s.height = 48;
    s.method = method;
    s.steps = 8;
    s.shadow.size = 128;
    return s;
}

// A temporal renderer (with the cache) and a hybrid one (every caster drawn each frame) on one scene.
class MapPair {
public:
    explicit MapPair(const scene::Scene& scene, frame::MarchMode march = frame::MarchMode::Plain)
        : temporal_(scene, cacheSettings(frame::ScatterMethod::Temporal, march)),
          hybrid_(scene, cacheSettings(frame::ScatterMethod::Hybrid, march)) {}
    // Renders frame k (at animation frame `at`, default k) on both and expects every light's shadow map to
    // be the same bits, and the scatter images to agree.
    void frame(int k, const std::string& what, int at = -1) {
        render::FrameRequest req = animationFrame(at < 0 ? k : at, 30.0, {render::Aov::Scatter});
        req.readShadowMaps = true;
        temporal_.frame(uint64_t(k), req);
        hybrid_.frame(uint64_t(k), req);
        const size_t lights = hybrid_.renderer().lights().size();
        for (uint32_t l = 0; l < lights; ++l) {
            glm::uvec2 et{}, eh{};
            const auto t = temporal_.renderer().readShadowMap(l, uint64_t(k), &et);
            const auto h = hybrid_.renderer().readShadowMap(l, uint64_t(k), &eh);
            ASSERT_FALSE(h.empty()) << what << " frame " << k << " light " << l;
            ASSERT_EQ(et, eh) << what << " frame " << k << " light " << l;
            ASSERT_EQ(t.size(), h.size());
            EXPECT_EQ(std::memcmp(t.data(), h.data(), t.size() * sizeof(float)), 0)
                << what << " frame " << k << " light " << l << ": the map differs from drawing every caster";
        }
        // The kept pyramid (updated over what the movers changed) against hybrid's, built whole from its map.
        for (uint32_t l = 0; l < lights; ++l) {
            glm::uvec2 et{}, eh{};
            const auto t = temporal_.renderer().readPyramid(l, uint64_t(k), &et);
            const auto h = hybrid_.renderer().readPyramid(l, uint64_t(k), &eh);
            if (t.empty() || h.empty()) continue;
            ASSERT_EQ(et, eh);
            ASSERT_EQ(t.size(), h.size());
            ++pyramidsCompared_;
            EXPECT_EQ(std::memcmp(t.data(), h.data(), t.size() * sizeof(float)), 0)
                << what << " frame " << k << " light " << l << ": the kept pyramid differs from a whole build";
        }
        const auto want = hybrid_.renderer().readAov(render::Aov::Scatter, uint64_t(k));
        EXPECT_LE(diffAgainst(temporal_.renderer().readAov(render::Aov::Scatter, uint64_t(k)), want).worst,
                  1e-4f * rgbPeak(want))
            << what << " frame " << k;
    }
    render::Renderer& temporal() { return temporal_.renderer(); }
    render::Renderer& hybrid() { return hybrid_.renderer(); }
    int pyramidsCompared() const { return pyramidsCompared_; }

private:
    TestRenderer temporal_, hybrid_;
    int pyramidsCompared_ = 0;
};

struct CacheCase {
    const char* name;
    scene::LightType light;
    Motion motion;
};
void PrintTo(const CacheCase& c, std::ostream* os) { *os << c.name; }

class StaticShadowCache : public GpuTest, public ::testing::WithParamInterface<CacheCase> {};

// The first frame draws every caster (the light was just seen), the second builds the cache, and every
// later one copies it and draws only the movers: the same map as drawing everything, every frame.
TEST_P(StaticShadowCache, EqualsDrawingEveryCasterWhileOccludersMove) {
    scene::Scene scene = temporalScene(GetParam().motion);
    if (GetParam().light == scene::LightType::Point) {
        scene.lights[0].type = scene::LightType::Point;
        scene.lights[0].position = {-0.3f, 3.6f, -0.2f};
        scene.lights[0].intensity = 12.0f;
    }
    MapPair pair(scene);
    for (int k = 0; k < 6; ++k) {
        pair.frame(k, GetParam().name);
        render::Renderer& r = pair.temporal();
        EXPECT_EQ(inPlan(r, "shadow_map_static"), k == 1) << "frame " << k;
        EXPECT_EQ(inPlan(r, "shadow_map_copy"), k >= 1) << "frame " << k;
        EXPECT_TRUE(inPlan(r, "shadow_map")) << "frame " << k << ": the movers are drawn over the copy";
        EXPECT_FALSE(inPlan(pair.hybrid(), "shadow_map_copy")) << "hybrid draws every caster";
        if (k > 0) {
            EXPECT_EQ(r.lastTemporal().mode, render::TemporalMode::Masked) << "frame " << k;
        }
        // From the third frame the pyramid is kept and updated over the movers' texels (a spot light's);
        // a point light's cube atlas is rebuilt whole.
        const bool spot = GetParam().light == scene::LightType::Spot;
        EXPECT_EQ(inPlan(r, "shadow_minmax_update"), spot && k >= 2) << "frame " << k;
        EXPECT_EQ(inPlan(r, "shadow_minmax"), !spot || k < 2) << "frame " << k;
    }
    EXPECT_EQ(pair.pyramidsCompared(), 6);  // every frame's (hybrid marching on full and masked frames)
}

INSTANTIATE_TEST_SUITE_P(Cases, StaticShadowCache,
                         ::testing::Values(CacheCase{"SpotSeveral", scene::LightType::Spot, Motion::Several},
                                           CacheCase{"SpotMaskedGrille", scene::LightType::Spot, Motion::MaskedGrille},
                                           CacheCase{"PointAtlasFast", scene::LightType::Point, Motion::Fast},
                                           CacheCase{"PointAtlasSeveral", scene::LightType::Point, Motion::Several}),
                         [](const auto& p) { return std::string(p.param.name); });

// While the light moves (a new position every frame) the map is drawn whole in one pass, with no cache
// to build or copy; once it stops, the cache is built once and then copied, equal to hybrid throughout.
TEST_F(GpuTest, StaticShadowCacheFollowsALightThatMovesThenStops) {
    const scene::Scene scene = temporalScene(Motion::Translation);
    MapPair pair(scene);
    scene::Light light = scene.lights[0];
    int builds = 0;
    for (int k = 0; k < 10; ++k) {
        const bool moving = k >= 2 && k <= 4;
        if (moving) light.position.x += 0.05f;
        pair.temporal().setLight(light);
        pair.hybrid().setLight(light);
        pair.frame(k, "moving light");
        render::Renderer& r = pair.temporal();
        builds += inPlan(r, "shadow_map_static");
        if (moving) {
            EXPECT_EQ(r.lastTemporal().reason, "light changed") << "frame " << k;
            EXPECT_FALSE(inPlan(r, "shadow_map_static")) << "frame " << k;
            EXPECT_FALSE(inPlan(r, "shadow_map_copy")) << "frame " << k;
        }
        EXPECT_EQ(inPlan(r, "shadow_map_static"), k == 1 || k == 5) << "frame " << k;
        EXPECT_EQ(inPlan(r, "shadow_map_copy"), k == 1 || k >= 5) << "frame " << k;
    }
    EXPECT_EQ(builds, 2);
}

// New geometry drops the cache: the frame after setScene draws everything, the next one rebuilds.
TEST_F(GpuTest, StaticShadowCacheIsRebuiltForNewGeometry) {
    const scene::Scene scene = temporalScene(Motion::Translation);
    MapPair pair(scene);
    scene::Scene moved = scene;
    moved.nodes[1].trs.translation += glm::vec3(0.3f, 0.0f, 0.2f);  // the static pedestal elsewhere
    scene::computeBounds(moved);
    for (int k = 0; k < 6; ++k) {
        if (k == 3) {
            pair.temporal().setScene(moved);
            pair.hybrid().setScene(moved);
        }
        pair.frame(k, "new geometry");
        render::Renderer& r = pair.temporal();
        EXPECT_EQ(inPlan(r, "shadow_map_static"), k == 1 || k == 4) << "frame " << k;
        EXPECT_EQ(inPlan(r, "shadow_map_copy"), k != 0 && k != 3) << "frame " << k;
    }
}

// The camera moves while nothing else does (full frames, "camera changed"): once the map is kept, no
// shadow pass and no pyramid pass runs; when the occluder moves again, both are redrawn. Minmax march,
// so the pyramid is read; the scatter equals hybrid's on every frame.
TEST_F(GpuTest, KeptShadowMapAndPyramidWhileOnlyTheCameraMoves) {
    const scene::Scene scene = temporalScene(Motion::Translation);
    MapPair pair(scene, frame::MarchMode::Minmax);
    scene::Camera cam = scene.camera;
    const glm::vec3 eye(2.4f, 1.6f, 2.7f), target(-0.2f, 1.4f, -0.4f);
    auto anyShadowPass = [](const render::Renderer& r) {
        return inPlan(r, "shadow_map") || inPlan(r, "shadow_map_copy") || inPlan(r, "shadow_map_static");
    };
    for (int k = 0; k < 8; ++k) {
        const bool cameraMoves = k < 5;
        if (cameraMoves) {
            cam.cameraToWorld = lookAtCameraToWorld(eye + glm::vec3(0.04f * float(k), 0.0f, 0.0f), target);
            pair.temporal().setCamera(cam);
            pair.hybrid().setCamera(cam);
        }
        // Frozen time while the camera moves; then the occluder moves again.
        pair.frame(k, "moving camera", cameraMoves ? 15 : 15 + (k - 4));
        render::Renderer& r = pair.temporal();
        if (k >= 1 && cameraMoves) {
            EXPECT_EQ(r.lastTemporal().reason, "camera changed") << "frame " << k;
        } else if (!cameraMoves) {
            EXPECT_EQ(r.lastTemporal().mode, render::TemporalMode::Masked) << "frame " << k;
        }
        const bool kept = k >= 2 && cameraMoves;  // frame 1 builds the static depth and the kept map
        EXPECT_EQ(anyShadowPass(r), !kept) << "frame " << k;
        // Frames 1 (the kept map's first) and 2 (the camera moved) keep the map the pyramid was built from
        // and nothing is redone; when the occluder moves again, the pyramid is updated over its texels.
        EXPECT_EQ(inPlan(r, "shadow_minmax"), k < 2) << "frame " << k;
        EXPECT_EQ(inPlan(r, "shadow_minmax_update"), !cameraMoves) << "frame " << k;
        EXPECT_EQ(inPlan(r, "shadow_map_copy"), k == 1 || !cameraMoves) << "frame " << k;
        EXPECT_TRUE(inPlan(pair.hybrid(), "shadow_minmax")) << "hybrid builds its pyramid every frame";
    }
}

}  // namespace
}  // namespace tavs::test
