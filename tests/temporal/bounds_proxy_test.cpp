// Bounds proxies (passes/bounds_proxy.h): a moving caster with a mask proxy gets its shadow-volume bounds
// from the proxy flattened to the least depth of the mesh. The bounds only widen, so hybrid still equals
// full to float rounding; where the flattened prism would hold the camera's rays' starts, the mesh's own
// triangles are used.
#include <cstdio>

#include <glm/gtc/matrix_transform.hpp>

#include "passes/bounds_proxy.h"
#include "temporal/temporal_scenes.h"
#include "temporal/temporal_sequence.h"

namespace tavs::test {
namespace {

// A spot light at the origin looking down -Y (so light clip z grows with the distance below it).
frame::LightState spotDown() {
    scene::Light l;
    l.type = scene::LightType::Spot;
    l.position = {0.0f, 0.0f, 0.0f};
    l.direction = {0.0f, -1.0f, 0.0f};
    l.outerConeAngle = 0.6f;
    l.innerConeAngle = 0.5f;
    return frame::lightState(l, {-3.0f, -4.0f, -3.0f}, {3.0f, 0.0f, 3.0f});
}

// A mesh whose outline is a box [-h, h]^3 and whose proxy is that box padded a little.
frame::GpuMesh boxOutlined(float h) {
    frame::GpuMesh m;
    for (int c = 0; c < 8; ++c) m.outline.emplace_back((c & 1) ? h : -h, (c & 2) ? h : -h, (c & 4) ? h : -h);
    m.maskProxy = std::make_unique<frame::GpuMesh>();
    m.maskProxy->boundsMin = glm::vec3(-1.01f * h);
    m.maskProxy->boundsMax = glm::vec3(1.01f * h);
    return m;
}

frame::CameraState cameraAt(glm::vec3 p) {
    frame::CameraState c;
    c.position = p;
    c.znear = 0.05f;
    return c;
}

// passes::proxyCapDepth with the camera at `eye`.
std::optional<float> capDepth(const frame::LightState& light, const frame::GpuMesh& mesh, const glm::mat4& model,
                              glm::vec3 eye, float nearReach) {
    const frame::CameraState camera = cameraAt(eye);
    return passes::proxyCapDepth(light, mesh, model, &camera, nearReach);
}

float depthOf(const frame::LightState& l, glm::vec3 p) {
    const glm::vec4 c = l.viewProj * glm::vec4(p, 1.0f);
    return c.z / c.w;
}

TEST(BoundsProxyDepth, IsNearerThanEveryPointOfTheMesh) {
    const frame::LightState light = spotDown();
    const frame::GpuMesh mesh = boxOutlined(0.2f);
    const glm::mat4 model = glm::translate(glm::mat4(1.0f), glm::vec3(0.1f, -2.0f, 0.0f));
    const auto depth = capDepth(light, mesh, model, {2.0f, -1.0f, 2.0f}, 0.06f);
    ASSERT_TRUE(depth);
    // The box's top face is its nearest part to the light.
    const float top = depthOf(light, {0.1f, -1.8f, 0.0f});
    EXPECT_LT(*depth, top);
    EXPECT_GT(*depth, top - 1e-3f) << "flattened just in front of the mesh, not far from it";
    for (const glm::vec3& p : mesh.outline) EXPECT_LT(*depth, depthOf(light, glm::vec3(model * glm::vec4(p, 1.0f))));
}

TEST(BoundsProxyDepth, FallsBackWhereTheCameraCouldStartInThePrism) {
    const frame::LightState light = spotDown();
    const frame::GpuMesh mesh = boxOutlined(0.2f);
    const glm::mat4 model = glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, -2.0f, 0.0f));
    // Under the mover, in its shadow: the prism holds the eye.
    EXPECT_FALSE(capDepth(light, mesh, model, {0.0f, -3.0f, 0.0f}, 0.06f));
    // Above the mover: outside the prism, but a near plane reaching 0.2 ends in it.
    EXPECT_TRUE(capDepth(light, mesh, model, {0.0f, -1.7f, 0.0f}, 0.06f));
    EXPECT_FALSE(capDepth(light, mesh, model, {0.0f, -1.7f, 0.0f}, 0.2f));
    // Turned 45 degrees about z, its nearest point is an edge at y = -1.717: above its slanted face (lit,
    // outside the mesh's shadow) but below that edge lies inside the prism.
    const glm::mat4 turned = glm::rotate(model, 0.785398f, glm::vec3(0.0f, 0.0f, 1.0f));
    EXPECT_FALSE(capDepth(light, mesh, turned, {0.2f, -1.85f, 0.0f}, 0.01f));
    // Well above the mover and to the side: nothing starts in it.
    EXPECT_TRUE(capDepth(light, mesh, turned, {1.5f, -1.0f, 1.5f}, 0.06f));
}

TEST(BoundsProxyDepth, OnlyForProxiedMeshesUnderSpotAndDirectionalLights) {
    const frame::GpuMesh mesh = boxOutlined(0.2f);
    const glm::mat4 model = glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, -2.0f, 0.0f));
    const frame::CameraState camera = cameraAt({1.5f, -1.0f, 1.5f});
    frame::LightState point = spotDown();
    point.type = scene::LightType::Point;
    EXPECT_FALSE(passes::proxyCapDepth(point, mesh, model, &camera, 0.06f)) << "a point light has no one depth";
    frame::LightState reversed = spotDown();
    reversed.shadowReversedZ = true;
    EXPECT_FALSE(passes::proxyCapDepth(reversed, mesh, model, &camera, 0.06f));
    frame::GpuMesh bare;
    bare.outline = mesh.outline;
    EXPECT_FALSE(passes::proxyCapDepth(spotDown(), bare, model, &camera, 0.06f)) << "no proxy";
    // Reaching above the light's near plane.
    const glm::mat4 high = glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, -0.1f, 0.0f));
    EXPECT_FALSE(passes::proxyCapDepth(spotDown(), mesh, high, &camera, 0.06f));
}

// Hybrid's frames of an animated scene, with or without bounds proxies, or full's.
std::vector<std::vector<float>> scatterFrames(const scene::Scene& scene, frame::ScatterMethod method, bool proxies,
                                              int frames, uint32_t size) {
    render::RendererSettings settings;
    settings.width = settings.height = size;
    settings.method = method;
    settings.steps = 24;
    settings.shadow.size = 512;
    settings.boundsProxies = proxies;
    TestRenderer run(scene, settings);
    std::vector<std::vector<float>> out;
    for (int k = 0; k < frames; ++k) {
        run.frame(uint64_t(k), animationFrame(k, 30.0, {render::Aov::Scatter}));
        out.push_back(run.renderer().readAov(render::Aov::Scatter, uint64_t(k)));
    }
    return out;
}

class BoundsProxy : public GpuTest, public ::testing::WithParamInterface<Motion> {};

// The HullProxy cross is bounded by its hull, the HighPoly sphere by its lattice hull, the sheet by its box.
TEST_P(BoundsProxy, HybridEqualsFullEveryFrame) {
    const scene::Scene scene = temporalScene(GetParam());
    const int frames = 12;
    const uint32_t size = 80;
    const auto full = scatterFrames(scene, frame::ScatterMethod::Full, true, frames, size);
    const auto proxied = scatterFrames(scene, frame::ScatterMethod::Hybrid, true, frames, size);
    const auto own = scatterFrames(scene, frame::ScatterMethod::Hybrid, false, frames, size);
    size_t differing = 0;
    for (int k = 0; k < frames; ++k) {
        const ImageDiff d = diffAgainst(proxied[size_t(k)], full[size_t(k)]);
        ASSERT_GT(d.peak, 0.0f) << "frame " << k << ": the scene must scatter light";
        EXPECT_LE(d.worst, 1e-4f * d.peak) << "frame " << k << ": pixel (" << d.worstPixel % size << ", "
                                           << d.worstPixel / size << ") differs from full by " << d.worst;
        const ImageDiff o = diffAgainst(own[size_t(k)], full[size_t(k)]);
        EXPECT_LE(o.worst, 1e-4f * o.peak) << "frame " << k << ": the mesh's own bounds";
        for (size_t i = 0; i < proxied[size_t(k)].size(); ++i) differing += proxied[size_t(k)][i] != own[size_t(k)][i];
    }
    // Wider bounds march cells the mesh's own bounds add in closed form: the rounding differs somewhere.
    EXPECT_GT(differing, 0u) << "the proxy's bounds were not used";
    std::printf("[ %s ] %zu values differ in rounding between the proxy's and the mesh's bounds\n",
                motionName(GetParam()), differing);
}

INSTANTIATE_TEST_SUITE_P(Motions, BoundsProxy,
                         ::testing::Values(Motion::HullProxy, Motion::HighPoly, Motion::HighPolySheet),
                         [](const ::testing::TestParamInfo<Motion>& p) { return std::string(motionName(p.param)); });

}  // namespace
}  // namespace tavs::test
