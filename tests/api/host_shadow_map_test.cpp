// The host brings its own shadow map (FrameInputs::shadowMap): the example host renders one for the
// scene's light (tools/example_host/host_shadow_map.*), standard or reversed depth, and tavs must
// integrate against it: close to tavs's own map (a different texel grid moves shadow edges by up to a
// texel), equal between the two depth conventions, exact frame to frame with the temporal method (the
// mask's slab width comes from the host's projection), and actually read (a map cleared to "everything
// occluded" darkens the medium). Bad maps are refused with InvalidArgument, and layouts are honoured.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>

#include <gtest/gtest.h>
#include <glm/gtc/type_ptr.hpp>

#include "host_support.h"
#include "temporal/temporal_scenes.h"

namespace tavs::test {
namespace {

constexpr uint32_t kW = 96, kH = 72;

struct Diff {
    double maxOverPeak = 0.0, rmseOverMean = 0.0, peak = 0.0;
};

// |a - b| relative to b's peak (max over pixels and channels) and RMSE relative to b's mean.
Diff compare(const std::vector<float>& a, const std::vector<float>& b) {
    Diff d;
    double sum = 0.0, sq = 0.0;
    size_t n = 0;
    for (size_t i = 0; i < b.size(); ++i) {
        if (i % 4 == 3) continue;
        d.peak = std::max(d.peak, double(b[i]));
        sum += b[i];
        const double e = double(a[i]) - double(b[i]);
        sq += e * e;
        d.maxOverPeak = std::max(d.maxOverPeak, std::abs(e));
        ++n;
    }
    d.maxOverPeak /= std::max(d.peak, 1e-30);
    d.rmseOverMean = std::sqrt(sq / double(n)) / std::max(sum / double(n), 1e-30);
    return d;
}

// The default scene under a directional light along the spot's axis, with the ceiling removed (the
// closed room would shadow the whole interior). Each wall is its own primitive; the ceiling is the one
// whose vertices all lie at the greatest height.
host::Scene directionalScene() {
    host::Scene s = withoutCeiling(hostScene());
    s.lights[0].light.type = tavs::LightType::Directional;
    s.lights[0].light.intensity = 2.0f;
    return s;
}

// The host's depth buffer after its last frame (the device is idle): 1 where the view ray hit nothing.
std::vector<float> readDepth(host::ExampleHost& app) {
    const host::Image& depth = app.depth();
    host::Buffer buf =
        hostDevice().createBuffer(VkDeviceSize(depth.width) * depth.height * 4, VK_BUFFER_USAGE_TRANSFER_DST_BIT);
    hostDevice().submitAndWait([&](VkCommandBuffer cmd) {
        host::imageBarrier(cmd, depth.image, VK_IMAGE_ASPECT_DEPTH_BIT, app.depthLayout(),
                           VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT,
                           VK_ACCESS_2_MEMORY_WRITE_BIT, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_READ_BIT);
        VkBufferImageCopy region{};
        region.imageSubresource = {VK_IMAGE_ASPECT_DEPTH_BIT, 0, 0, 1};
        region.imageExtent = {depth.width, depth.height, 1};
        vkCmdCopyImageToBuffer(cmd, depth.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, buf.buffer, 1, &region);
        host::imageBarrier(cmd, depth.image, VK_IMAGE_ASPECT_DEPTH_BIT, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                           app.depthLayout(), VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_NONE,
                           VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT,
                           VK_ACCESS_2_MEMORY_READ_BIT | VK_ACCESS_2_MEMORY_WRITE_BIT);
    });
    std::vector<float> out(size_t(depth.width) * depth.height);
    std::memcpy(out.data(), buf.mapped, out.size() * 4);
    hostDevice().destroy(buf);
    return out;
}

// Renders frames t = k / 30, k = 0..frames-1, and returns every frame's scatter (and the last depth).
std::vector<std::vector<float>> render(const host::Scene& scene, host::ShadowSource source, tavs::Method method,
                                       int frames, std::vector<std::string>* modes = nullptr,
                                       std::vector<float>* depth = nullptr) {
    host::HostOptions o = hostOptions(kW, kH, method);
    o.shadow = source;
    host::ExampleHost app(hostDevice(), scene, o);
    std::vector<std::vector<float>> out = hostFrames(app, frames, modes);
    if (depth) *depth = readDepth(app);
    return out;
}

// Zeroes the pixels whose view ray left the scene (depth 1): for a directional light the medium is lit
// only inside the shadow map's box, and the host's box and tavs's are fitted to different bounds. Both
// contain the room, so rays that end on a surface inside it see the same lit medium.
size_t keepRaysInsideTheScene(std::vector<float>& a, std::vector<float>& b, const std::vector<float>& depth) {
    size_t escaped = 0;
    for (size_t i = 0; i < depth.size(); ++i)
        if (depth[i] >= 1.0f) {
            ++escaped;
            for (int c = 0; c < 4; ++c) a[4 * i + size_t(c)] = b[4 * i + size_t(c)] = 0.0f;
        }
    return escaped;
}

class HostShadowMap : public HostTest {};

void expectCloseToTavsMap(const host::Scene& scene, const char* what) {
    std::vector<float> depth;
    auto own = render(scene, host::ShadowSource::Tavs, tavs::Method::Hybrid, 2).back();
    auto hosts = render(scene, host::ShadowSource::Host, tavs::Method::Hybrid, 2, nullptr, &depth).back();
    const size_t escaped = keepRaysInsideTheScene(hosts, own, depth);
    EXPECT_LT(escaped, depth.size() / 4);
    const Diff d = compare(hosts, own);
    std::printf("%s: host map vs tavs map: max |diff| / peak %.3g, RMSE / mean %.3g (%zu escaping rays left out)\n",
                what, d.maxOverPeak, d.rmseOverMean, escaped);
    ASSERT_GT(d.peak, 0.0);
    // Both maps are 1024^2 of the same casters, on different grids (the host's frustum is fitted to the
    // scene's bounds, tavs's to its own): shadow edges move by up to a texel in both maps. Measured
    // (max / peak, RMSE / mean): spot 8.1e-5 / 2.8e-4, directional 8.4e-3 / 2.3e-3.
    EXPECT_LT(d.maxOverPeak, 3e-2);
    EXPECT_LT(d.rmseOverMean, 5e-3);
}

TEST_F(HostShadowMap, SpotMatchesTavsOwnMap) { expectCloseToTavsMap(hostScene(), "spot"); }
TEST_F(HostShadowMap, DirectionalMatchesTavsOwnMap) { expectCloseToTavsMap(directionalScene(), "directional"); }

TEST_F(HostShadowMap, ReversedZMatchesStandardDepth) {
    for (const host::Scene* scene : {&hostScene(), static_cast<const host::Scene*>(nullptr)}) {
        const host::Scene dir = directionalScene();
        const host::Scene& s = scene ? *scene : dir;
        const auto standard = render(s, host::ShadowSource::Host, tavs::Method::Full, 1).back();
        const auto reversed = render(s, host::ShadowSource::HostReversedZ, tavs::Method::Full, 1).back();
        const Diff d = compare(reversed, standard);
        std::printf("%s: reversed-Z vs standard host map: max |diff| / peak %.3g\n", scene ? "spot" : "directional",
                    d.maxOverPeak);
        // Same grid and casters; only depth precision and the bias direction differ. Measured: 0 (equal
        // images); described as standard depth, the same reversed map gives max |diff| / peak = 1.
        EXPECT_LT(d.maxOverPeak, 1e-2);
        EXPECT_LT(d.rmseOverMean, 1e-3);
    }
}

void expectTemporalExact(const host::Scene& scene, host::ShadowSource source, const char* what) {
    const int frames = 10;
    std::vector<std::string> modes;
    const auto temporal = render(scene, source, tavs::Method::Temporal, frames, &modes);
    const auto hybrid = render(scene, source, tavs::Method::Hybrid, frames);
    int masked = 0;
    double worst = 0.0;
    for (int k = 0; k < frames; ++k) {
        const Diff d = compare(temporal[size_t(k)], hybrid[size_t(k)]);
        worst = std::max(worst, d.maxOverPeak);
        EXPECT_LE(d.maxOverPeak, 1e-4) << what << " frame " << k << " (" << modes[size_t(k)] << ")";
        masked += modes[size_t(k)] == "masked";
    }
    std::printf("%s: temporal vs hybrid with the host's map: %d masked frames of %d, worst max |diff| / peak %.3g\n",
                what, masked, frames, worst);
    EXPECT_GE(masked, frames / 2) << "the temporal method should mask most frames of the default animation";
}

TEST_F(HostShadowMap, TemporalEqualsHybridSpot) { expectTemporalExact(hostScene(), host::ShadowSource::Host, "spot"); }
TEST_F(HostShadowMap, TemporalEqualsHybridSpotReversedZ) {
    expectTemporalExact(hostScene(), host::ShadowSource::HostReversedZ, "spot reversed-Z");
}
TEST_F(HostShadowMap, TemporalEqualsHybridDirectional) {
    expectTemporalExact(directionalScene(), host::ShadowSource::Host, "directional");
}

// The default scene plus a concave 3,600-triangle cross (tests/temporal) registered through the API and
// animated beside the scene's moving torus: tavs builds its convex-hull mask proxy when the instance
// first arrives as moving, and reuse must stay exact through it.
host::Scene withMovingCross() {
    host::Scene s = hostScene();
    const scene::Mesh cross = crossMesh(0.3f, 0.05f, 10);
    host::Primitive prim;
    for (size_t i = 0; i < cross.positions.size(); ++i)
        for (int c = 0; c < 3; ++c) {
            prim.positions.push_back(cross.positions[i][c]);
            prim.normals.push_back(cross.normals[i][c]);
        }
    prim.indices = cross.indices;
    s.primitives.push_back(prim);
    const auto world = s.worldTransforms(0.0);
    glm::vec3 at(0.0f);
    for (const auto& d : s.draws)
        if (s.nodes[d.node].moving) {
            at = glm::vec3(world[d.node][3]);
            break;
        }
    host::Node node;
    node.translation = at + glm::vec3(0.5f, 0.0f, 0.0f);
    node.moving = true;
    s.nodes.push_back(node);
    const auto id = uint32_t(s.nodes.size() - 1);
    s.draws.push_back({uint32_t(s.primitives.size() - 1), id});
    host::Channel ch;
    ch.node = id;
    ch.times = {0.0f, 0.5f * s.duration, s.duration};
    ch.values = {glm::vec4(node.translation, 0.0f), glm::vec4(at + glm::vec3(0.2f, -0.3f, 0.4f), 0.0f),
                 glm::vec4(node.translation, 0.0f)};
    s.channels.push_back(ch);
    return s;
}

TEST_F(HostShadowMap, TemporalEqualsHybridWithAHullProxiedMover) {
    ASSERT_GT(hostScene().duration, 0.0f);
    const host::Scene scene = withMovingCross();
    expectTemporalExact(scene, host::ShadowSource::Host, "cross (convex-hull mask proxy)");
}

// A host depth image cleared to `depth`, left in TRANSFER_DST_OPTIMAL.
host::Image clearedMap(float depth, uint32_t size) {
    host::Image img = hostDevice().createImage(host::kDepthFormat, size, size,
                                               VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT,
                                               VK_IMAGE_ASPECT_DEPTH_BIT);
    hostDevice().submitAndWait([&](VkCommandBuffer cmd) {
        host::imageBarrier(cmd, img.image, VK_IMAGE_ASPECT_DEPTH_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                           VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_PIPELINE_STAGE_2_NONE, VK_ACCESS_2_NONE,
                           VK_PIPELINE_STAGE_2_CLEAR_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT);
        VkClearDepthStencilValue v{depth, 0};
        VkImageSubresourceRange range{VK_IMAGE_ASPECT_DEPTH_BIT, 0, 1, 0, 1};
        vkCmdClearDepthStencilImage(cmd, img.image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, &v, 1, &range);
    });
    return img;
}

tavs::ShadowMapInput describe(const host::Image& img, uint32_t size, const glm::mat4& viewProj) {
    tavs::ShadowMapInput in;
    in.image = img.image;
    in.view = img.view;
    in.format = host::kDepthFormat;
    in.width = in.height = size;
    in.layout = VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL;
    in.stages = VK_PIPELINE_STAGE_2_CLEAR_BIT;
    in.access = VK_ACCESS_2_TRANSFER_WRITE_BIT;
    std::memcpy(in.lightViewProj, glm::value_ptr(viewProj), sizeof in.lightViewProj);
    return in;
}

TEST_F(HostShadowMap, TheHostsDepthsAreWhatTavsReads) {
    // Full marching against a map cleared to 0 (every texel occluded at the light): no medium point
    // inside the map's frustum is lit; with a map cleared to 1 (nothing occludes) everything in the cone
    // is. The frustum starts at the host's near plane (2e-3 of far), so only a sliver by the light remains.
    const uint32_t size = 64;
    host::HostOptions o = hostOptions(kW, kH, tavs::Method::Full);
    host::ExampleHost app(hostDevice(), hostScene(), o);
    ASSERT_NE(app.shadowMapper(), nullptr);
    double total[2] = {0.0, 0.0};
    for (int i = 0; i < 2; ++i) {
        host::Image img = clearedMap(i == 0 ? 0.0f : 1.0f, size);
        tavs::FrameInputs in = app.inputs(0.0);
        const tavs::ShadowMapInput sm = describe(img, size, app.shadowMapper()->lightViewProj(in.light));
        in.shadowMap = &sm;
        tavs::FrameOutputs out;
        ASSERT_EQ(app.frame(in, &out), tavs::Status::Ok);
        EXPECT_EQ(out.shadowMapLayout, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL) << "restoreLayout: left as it came";
        for (size_t k = 0; const float v : app.readScatter()) total[i] += (k++ % 4 == 3) ? 0.0 : double(v);
        hostDevice().destroy(img);
    }
    const auto normal = render(hostScene(), host::ShadowSource::Host, tavs::Method::Full, 1).back();
    double normalTotal = 0.0;
    for (size_t k = 0; k < normal.size(); ++k) normalTotal += (k % 4 == 3) ? 0.0 : double(normal[k]);
    std::printf("scatter sum: occluded map %.4g, empty map %.4g, the scene's map %.4g\n", total[0], total[1],
                normalTotal);
    ASSERT_GT(normalTotal, 0.0);
    EXPECT_LT(total[0], 1e-2 * normalTotal);
    EXPECT_GT(total[1], normalTotal * 1.01) << "without casters in the map more of the medium is lit";
}

TEST_F(HostShadowMap, LeftSampledWhenNotRestored) {
    host::HostOptions o = hostOptions(kW, kH, tavs::Method::Temporal);
    o.restoreShadowLayout = false;
    host::ExampleHost app(hostDevice(), hostScene(), o);
    for (int k = 0; k < 3; ++k) {
        tavs::FrameOutputs out;
        ASSERT_EQ(app.frame(double(k) / 30.0, &out), tavs::Status::Ok);
        // The host's next barrier starts from this layout: validation checks that it is the real one.
        EXPECT_EQ(out.shadowMapLayout, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
    }
    app.readScatter();
}

TEST_F(HostShadowMap, BadMapsAreRefused) {
    host::ExampleHost app(hostDevice(), hostScene(), hostOptions(kW, kH, tavs::Method::Hybrid));
    const uint32_t size = 32;
    host::Image img = clearedMap(1.0f, size);
    tavs::FrameInputs base = app.inputs(0.0);
    const glm::mat4 good = app.shadowMapper()->lightViewProj(base.light);
    auto expectRefused = [&](tavs::ShadowMapInput sm, const char* what) {
        tavs::FrameInputs in = base;
        in.shadowMap = &sm;
        EXPECT_EQ(app.frame(in), tavs::Status::InvalidArgument) << what;
    };
    tavs::ShadowMapInput sm = describe(img, size, good);
    sm.view = VK_NULL_HANDLE;
    expectRefused(sm, "no view");
    sm = describe(img, size, good);
    sm.format = VK_FORMAT_R32_SFLOAT;
    expectRefused(sm, "colour format");
    sm = describe(img, size, good);
    sm.layout = VK_IMAGE_LAYOUT_UNDEFINED;
    expectRefused(sm, "undefined layout");
    sm = describe(img, size, good);
    sm.width = 0;
    expectRefused(sm, "zero width");
    sm = describe(img, size, good);
    sm.lightViewProj[5] = std::nanf("");
    expectRefused(sm, "NaN matrix");
    // A projection from somewhere else than the light: the shadow volumes would not match the map.
    tavs::Light moved = base.light;
    moved.position[0] += 0.5f;
    expectRefused(describe(img, size, app.shadowMapper()->lightViewProj(moved)), "projection not centred on the light");
    tavs::Light backwards = base.light;
    for (float& c : backwards.direction) c = -c;
    expectRefused(describe(img, size, app.shadowMapper()->lightViewProj(backwards)),
                  "projection looking away from the light");
    // A perspective projection for a directional light.
    {
        tavs::FrameInputs in = base;
        in.light.type = tavs::LightType::Directional;
        const tavs::ShadowMapInput p = describe(img, size, good);
        in.shadowMap = &p;
        EXPECT_EQ(app.frame(in), tavs::Status::InvalidArgument) << "perspective map for a directional light";
    }
    // And the pass still works with a good one.
    const tavs::ShadowMapInput ok = describe(img, size, good);
    tavs::FrameInputs in = base;
    in.shadowMap = &ok;
    EXPECT_EQ(app.frame(in), tavs::Status::Ok);
    app.readScatter();
    hostDevice().destroy(img);
}

}  // namespace
}  // namespace tavs::test
