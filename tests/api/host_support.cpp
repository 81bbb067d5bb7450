#include "host_support.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>

#include "support/gpu_test.h"
#include "support/image_diff.h"
#include "support/scene_builder.h"
#include "vk/command_runner.h"

namespace tavs::test {

host::Device& hostDevice() {
    static std::unique_ptr<host::Device> device = [] {
        host::DeviceOptions o;
        o.validation = true;
        return std::make_unique<host::Device>(o);
    }();
    return *device;
}

const host::Scene& hostScene() {
    static const host::Scene scene = host::loadScene(sourcePath("assets/default_scene.glb"));
    return scene;
}

void HostTest::SetUp() {
    ASSERT_TRUE(hostDevice().validationEnabled());
    errorsAtStart_ = hostDevice().validationErrors();
}

void HostTest::TearDown() {
    EXPECT_EQ(hostDevice().validationErrors(), errorsAtStart_)
        << "the host's messenger saw validation errors (see stderr)";
}

host::HostOptions hostOptions(uint32_t width, uint32_t height, tavs::Method method) {
    host::HostOptions o;
    o.width = width;
    o.height = height;
    o.framesInFlight = 2;
    o.settings.method = method;
    return o;
}

std::vector<std::vector<float>> hostFrames(host::ExampleHost& app, int frames, std::vector<std::string>* modes) {
    std::vector<std::vector<float>> out;
    for (int k = 0; k < frames; ++k) {
        tavs::FrameOutputs fo;
        EXPECT_EQ(app.frame(double(k) / 30.0, &fo), tavs::Status::Ok) << "frame " << k;
        if (modes) modes->push_back(fo.temporalMode);
        out.push_back(app.readScatter());
    }
    return out;
}

Reference engineReference(uint32_t width, uint32_t height, frame::ScatterMethod method, int frames, bool pointLight) {
    scene::Scene s = bundledScene("assets/default_scene.glb");
    if (pointLight) s.lights[0].type = scene::LightType::Point;
    return engineReference(s, width, height, method, frames);
}

Reference engineReference(const scene::Scene& s, uint32_t width, uint32_t height, frame::ScatterMethod method,
                          int frames) {
    // The same settings tavs::Settings' defaults give the API's renderer.
    const tavs::Settings api;
    render::RendererSettings r;
    r.width = width;
    r.height = height;
    r.method = method;
    r.steps = api.steps;
    r.shadow.size = api.shadowMapSize;
    r.shadow.biasConstant = api.shadowBiasConstant;
    r.shadow.biasSlope = api.shadowBiasSlope;
    r.maskDilationTexels = api.maskDilationTexels;
    TestRenderer run(s, r);
    for (int k = 0; k < frames; ++k) {
        std::vector<render::Aov> readback;
        if (k == frames - 1) readback = {render::Aov::Scatter, render::Aov::Depth};
        run.frame(uint64_t(k), animationFrame(k, 30.0, std::move(readback)));
    }
    const uint64_t last = uint64_t(frames - 1);
    return {run.renderer().readAov(render::Aov::Scatter, last), run.renderer().readAov(render::Aov::Depth, last)};
}

namespace {

// A silhouette pixel: the engine's distance varies by more than 2% over its 3x3 neighbourhood. There the
// host's rasterised depth and tavs's own surface pass may disagree on which surface the pixel sees.
bool nearEdge(const std::vector<float>& dist, uint32_t w, uint32_t h, uint32_t x, uint32_t y) {
    const float d = dist[(size_t(y) * w + x) * 4];
    for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
            const int nx = int(x) + dx, ny = int(y) + dy;
            if (nx < 0 || ny < 0 || nx >= int(w) || ny >= int(h)) return true;
            if (std::abs(dist[(size_t(ny) * w + size_t(nx)) * 4] - d) > 0.02f * d) return true;
        }
    return false;
}

bool isCeiling(const std::vector<float>& xyz, float top) {
    bool ceiling = !xyz.empty();
    for (size_t v = 1; v < xyz.size(); v += 3) ceiling = ceiling && xyz[v] > top - 1e-4f;
    return ceiling;
}

// The 0.4 header's Light and FrameInputs, as a host built against it has them (the test's own copy).
struct Light04 {
    tavs::LightType type = tavs::LightType::Spot;
    float position[3] = {0, 0, 0};
    float direction[3] = {0, -1, 0};
    float color[3] = {1, 1, 1};
    float intensity = 1.0f;
    float innerConeAngle = 0.0f;
    float outerConeAngle = 0.7853982f;
};
struct FrameInputs04 {
    tavs::DepthInput depth;
    const tavs::ShadowMapInput* shadowMap = nullptr;
    tavs::Camera camera;
    Light04 light;
    tavs::Medium medium;
    const tavs::Instance* instances = nullptr;
    uint32_t instanceCount = 0;
    bool reset = false;
};

}  // namespace

void expectScatterMatches(const std::vector<float>& got, const Reference& ref, uint32_t w, uint32_t h) {
    ASSERT_EQ(got.size(), ref.scatter.size());
    const float peak = rgbPeak(ref.scatter);
    ASSERT_GT(peak, 0.0f);
    double worst = 0.0;
    size_t compared = 0, bad = 0;
    for (uint32_t y = 0; y < h; ++y)
        for (uint32_t x = 0; x < w; ++x) {
            if (nearEdge(ref.distance, w, h, x, y)) continue;
            ++compared;
            for (int c = 0; c < 3; ++c) {
                const size_t i = (size_t(y) * w + x) * 4 + size_t(c);
                ASSERT_TRUE(std::isfinite(got[i]));
                const double e = std::abs(double(got[i]) - double(ref.scatter[i])) / double(peak);
                worst = std::max(worst, e);
                // Bounded by the depth-buffer round trip (D32F depth -> distance, ~1e-5 relative at these
                // ranges) feeding the closed-form integral and the shadow-volume interval ends.
                if (e > 5e-4) ++bad;  // measured worst: 5.7e-5 at 96x72 (one spot light)
            }
        }
    std::printf("host vs engine scatter: %zu interior pixels, worst |diff| / peak = %.3g, %zu over 5e-4\n", compared,
                worst, bad);
    EXPECT_GT(compared, size_t(w) * h / 2) << "too many pixels excluded as edges";
    EXPECT_EQ(bad, 0u) << "worst |diff| / peak = " << worst;
}

host::Scene withoutCeiling(host::Scene s) {
    float top = -std::numeric_limits<float>::max();
    for (const auto& p : s.primitives)
        for (size_t v = 1; v < p.positions.size(); v += 3) top = std::max(top, p.positions[v]);
    std::vector<host::Draw> kept;
    for (const auto& d : s.draws)
        if (!isCeiling(s.primitives[d.primitive].positions, top)) kept.push_back(d);
    EXPECT_EQ(kept.size() + 1, s.draws.size()) << "expected exactly one ceiling primitive";
    s.draws = kept;
    return s;
}

void removeCeiling(scene::Scene& s) {
    std::vector<std::vector<float>> xyz(s.meshes.size());
    float top = -std::numeric_limits<float>::max();
    for (size_t m = 0; m < s.meshes.size(); ++m)
        for (const glm::vec3& p : s.meshes[m].positions) {
            xyz[m].insert(xyz[m].end(), {p.x, p.y, p.z});
            top = std::max(top, p.y);
        }
    size_t removed = 0;
    for (scene::Node& n : s.nodes) {
        const size_t before = n.meshes.size();
        n.meshes.erase(
            std::remove_if(n.meshes.begin(), n.meshes.end(), [&](uint32_t m) { return isCeiling(xyz[m], top); }),
            n.meshes.end());
        removed += before - n.meshes.size();
    }
    EXPECT_EQ(removed, 1u) << "expected exactly one ceiling mesh";
}

void addLight(host::Scene& host, scene::Scene& engine, const PlacedLight& l) {
    // The node's -Z is the light's direction.
    const glm::vec3 back = -glm::normalize(l.direction);
    const glm::vec3 up = std::abs(back.y) < 0.99f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0);
    const glm::vec3 right = glm::normalize(glm::cross(up, back));
    host::Node node;
    node.hasMatrix = true;
    node.matrix = glm::mat4(glm::vec4(right, 0.0f), glm::vec4(glm::cross(back, right), 0.0f), glm::vec4(back, 0.0f),
                            glm::vec4(l.position, 1.0f));
    host::SceneLight hl;
    hl.node = uint32_t(host.nodes.size());
    host.nodes.push_back(node);
    hl.light.type = l.type;
    for (int k = 0; k < 3; ++k) hl.light.color[k] = l.color[k];
    hl.light.intensity = l.intensity;
    hl.light.innerConeAngle = l.innerConeAngle;
    hl.light.outerConeAngle = l.outerConeAngle;
    hl.light.range = l.range;
    host.lights.push_back(hl);

    scene::Light el;
    el.type = l.type == tavs::LightType::Spot          ? scene::LightType::Spot
              : l.type == tavs::LightType::Directional ? scene::LightType::Directional
                                                       : scene::LightType::Point;
    el.position = l.position;
    el.direction = glm::normalize(l.direction);
    el.color = l.color;
    el.intensity = l.intensity;
    el.innerConeAngle = l.innerConeAngle;
    el.outerConeAngle = l.outerConeAngle;
    el.range = l.range;
    engine.lights.push_back(el);
}

void matchHostLightBounds(const host::Scene& host, scene::Scene& engine) {
    // The instances' bounds at t = 0 as tavs computes them (each mesh's box, transformed), padded as
    // LightBounds::growToContain pads them.
    const std::vector<glm::mat4> world = host.worldTransforms(0.0);
    glm::vec3 mn(std::numeric_limits<float>::max()), mx(-std::numeric_limits<float>::max());
    for (const host::Draw& d : host.draws) {
        const auto& pos = host.primitives[d.primitive].positions;
        glm::vec3 lo(std::numeric_limits<float>::max()), hi(-std::numeric_limits<float>::max());
        for (size_t v = 0; v + 2 < pos.size(); v += 3) {
            lo = glm::min(lo, glm::vec3(pos[v], pos[v + 1], pos[v + 2]));
            hi = glm::max(hi, glm::vec3(pos[v], pos[v + 1], pos[v + 2]));
        }
        for (int c = 0; c < 8; ++c) {
            const glm::vec3 corner((c & 1) ? hi.x : lo.x, (c & 2) ? hi.y : lo.y, (c & 4) ? hi.z : lo.z);
            const glm::vec3 p = glm::vec3(world[d.node] * glm::vec4(corner, 1.0f));
            mn = glm::min(mn, p);
            mx = glm::max(mx, p);
        }
    }
    const glm::vec3 pad = 0.125f * (mx - mn) + 1e-3f;
    const glm::vec3 lo = mn - pad, hi = mx + pad;
    const float s = 0.05f;
    addMesh(engine, quadMesh("bounds_min", glm::vec3(0.5f), {lo.x, lo.y, lo.z}, {lo.x + s, lo.y, lo.z},
                             {lo.x + s, lo.y, lo.z + s}, {lo.x, lo.y, lo.z + s}, {0, -1, 0}));
    addMesh(engine, quadMesh("bounds_max", glm::vec3(0.5f), {hi.x - s, hi.y, hi.z}, {hi.x, hi.y, hi.z},
                             {hi.x, hi.y, hi.z - s}, {hi.x - s, hi.y, hi.z - s}, {0, 1, 0}));
}

host::HostOptions olderHeaderOptions(host::HostOptions o, uint32_t headerVersion) {
    o.headerVersion = headerVersion;
    o.record = [](tavs::VolumetricPass& pass, VkCommandBuffer cmd, const tavs::FrameInputs& in,
                  tavs::FrameOutputs* out) {
        // The older struct, followed by bytes that are no valid 0.5 fields: a library reading the 0.5
        // layout here would see a light range and additional lights that do not exist.
        struct {
            FrameInputs04 in;
            unsigned char after[64];
        } old;
        std::memset(old.after, 0x7f, sizeof old.after);
        old.in.depth = in.depth;
        old.in.shadowMap = in.shadowMap;
        old.in.camera = in.camera;
        old.in.light.type = in.light.type;
        std::memcpy(old.in.light.position, in.light.position, sizeof old.in.light.position);
        std::memcpy(old.in.light.direction, in.light.direction, sizeof old.in.light.direction);
        std::memcpy(old.in.light.color, in.light.color, sizeof old.in.light.color);
        old.in.light.intensity = in.light.intensity;
        old.in.light.innerConeAngle = in.light.innerConeAngle;
        old.in.light.outerConeAngle = in.light.outerConeAngle;
        old.in.medium = in.medium;
        old.in.instances = in.instances;
        old.in.instanceCount = in.instanceCount;
        old.in.reset = in.reset;
        return pass.record(cmd, *reinterpret_cast<const tavs::FrameInputs*>(&old), out);
    };
    return o;
}

}  // namespace tavs::test
