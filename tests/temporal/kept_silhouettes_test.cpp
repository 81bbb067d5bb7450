// The kept static-caster silhouettes (passes/kept_silhouettes.h): while the light holds still, a frame
// replays the static casters' volume polygons and slab pieces and extracts only the movers. Every frame
// must give the very same in-scatter as a renderer that extracts every caster every frame, bit for bit
// (the volume pass combines the records order-independently): with the movers moving, the camera moving,
// the light moving and stopping, a point light, new geometry with the same transforms, and a kept buffer
// too small for the static casters. The plan shows when the kept records are replayed.
#include <cstring>

#include <gtest/gtest.h>

#include "support/gpu_test.h"
#include "support/image_diff.h"
#include "temporal/temporal_scenes.h"

namespace tavs::test {
namespace {

render::RendererSettings keptSettings(frame::ScatterMethod method, bool keep, uint32_t slabCapacity) {
    render::RendererSettings s;
    s.width = s.height = 48;
    s.method = method;
    s.steps = 8;
    s.shadow.size = 128;
    s.keepSilhouettes = keep;
    s.slabCapacity = slabCapacity;
    return s;
}

// The temporal scene with a static sphere (many silhouette edges) beside the movers.
scene::Scene keptScene(Motion motion) {
    scene::Scene s = temporalScene(motion);
    addMesh(s, sphereMesh("statue", 0.35f, 10, 14));
    s.nodes.back().trs.translation = {-1.0f, 0.6f, 0.8f};
    scene::computeBounds(s);
    return s;
}

// A renderer that keeps the static silhouettes and one that extracts every caster, on one scene.
class KeptPair {
public:
    KeptPair(const scene::Scene& scene, frame::ScatterMethod method, uint32_t slabCapacity = passes::kMaxSlabRecords)
        : kept_(scene, keptSettings(method, true, slabCapacity)),
          every_(scene, keptSettings(method, false, slabCapacity)) {}
    // Renders frame k (animation frame `at`, default k) on both: the scatter images must be the same bits.
    void frame(int k, const std::string& what, int at = -1) {
        const render::FrameRequest req = animationFrame(at < 0 ? k : at, 30.0, {render::Aov::Scatter});
        kept_.frame(uint64_t(k), req);
        every_.frame(uint64_t(k), req);
        const auto a = kept_.renderer().readAov(render::Aov::Scatter, uint64_t(k));
        const auto b = every_.renderer().readAov(render::Aov::Scatter, uint64_t(k));
        ASSERT_EQ(a.size(), b.size());
        EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(float)), 0)
            << what << " frame " << k << ": replaying the kept silhouettes changed the in-scatter (worst "
            << diffAgainst(a, b).worst << ")";
        EXPECT_FALSE(inPlan(every_.renderer(), "shadow_silhouettes_kept"));
        EXPECT_GT(rgbPeak(b), 0.0f) << what << " frame " << k;
    }
    bool replayed() { return inPlan(kept_.renderer(), "shadow_silhouettes_kept"); }
    // Both renderers get the same change.
    template <class F>
    void both(F&& f) {
        f(kept_.renderer());
        f(every_.renderer());
    }

private:
    TestRenderer kept_, every_;
};

struct KeptCase {
    const char* name;
    frame::ScatterMethod method;
    scene::LightType light;
};
void PrintTo(const KeptCase& c, std::ostream* os) { *os << c.name; }

class KeptSilhouettes : public GpuTest, public ::testing::WithParamInterface<KeptCase> {};

// Frames 0 and 1 extract every caster (the second also keeps the static ones); from frame 2 on the kept
// records are replayed, also while the camera moves (frames 3-4); the light moving (frame 5) drops them,
// and they are kept again (6) and replayed (7).
TEST_P(KeptSilhouettes, EqualExtractingEveryCasterEveryFrame) {
    scene::Scene scene = keptScene(Motion::Several);
    if (GetParam().light == scene::LightType::Point) {
        scene.lights[0].type = scene::LightType::Point;
        scene.lights[0].position = {-0.3f, 3.6f, -0.2f};
        scene.lights[0].intensity = 12.0f;
    }
    KeptPair pair(scene, GetParam().method);
    scene::Camera cam = scene.camera;
    scene::Light light = scene.lights[0];
    const glm::vec3 eye(2.4f, 1.6f, 2.7f), target(-0.2f, 1.4f, -0.4f);
    for (int k = 0; k < 8; ++k) {
        if (k == 3 || k == 4) {
            cam.cameraToWorld = lookAtCameraToWorld(eye + glm::vec3(0.05f * float(k), 0.02f * float(k), 0.0f), target);
            pair.both([&](render::Renderer& r) { r.setCamera(cam); });
        }
        if (k == 5) {
            light.position.x += 0.05f;
            pair.both([&](render::Renderer& r) { r.setLight(light); });
        }
        pair.frame(k, GetParam().name);
        EXPECT_EQ(pair.replayed(), k >= 2 && k != 5 && k != 6) << "frame " << k;
    }
}

INSTANTIATE_TEST_SUITE_P(
    Cases, KeptSilhouettes,
    ::testing::Values(KeptCase{"HybridSpot", frame::ScatterMethod::Hybrid, scene::LightType::Spot},
                      KeptCase{"TemporalSpot", frame::ScatterMethod::Temporal, scene::LightType::Spot},
                      KeptCase{"HybridPoint", frame::ScatterMethod::Hybrid, scene::LightType::Point}),
    [](const auto& p) { return std::string(p.param.name); });

// New geometry with the very same items and transforms (the statue grows): the kept records belong to
// the old meshes, so setScene drops them and the next frames extract and keep them anew.
TEST_F(GpuTest, KeptSilhouettesAreDroppedForNewGeometry) {
    const scene::Scene scene = keptScene(Motion::Translation);
    KeptPair pair(scene, frame::ScatterMethod::Hybrid);
    scene::Scene grown = scene;
    for (auto& p : grown.meshes.back().positions) p *= 1.6f;
    scene::computeBounds(grown);
    for (int k = 0; k < 6; ++k) {
        if (k == 3) pair.both([&](render::Renderer& r) { r.setScene(grown); });
        pair.frame(k, "new geometry");
        EXPECT_EQ(pair.replayed(), k == 2 || k == 5) << "frame " << k;
    }
}

// Slab buffers of 24 records: the static casters' pieces do not fit the kept buffer either, and a
// replaying frame marches every pixel's whole ray, as extracting into the full buffer does.
TEST_F(GpuTest, KeptSilhouettesThatOverflowMarchTheWholeRay) {
    const scene::Scene scene = keptScene(Motion::Translation);
    KeptPair pair(scene, frame::ScatterMethod::Hybrid, 24);
    for (int k = 0; k < 4; ++k) {
        pair.frame(k, "overflow");
        EXPECT_EQ(pair.replayed(), k >= 2) << "frame " << k;
    }
}

}  // namespace
}  // namespace tavs::test
