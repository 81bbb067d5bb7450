// Shared by the API tests: the example host (tools/example_host) on its own validated device, the
// default scene as the host reads it, and the engine's reference render of the same scene.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "host_renderer.h"
#include "host_scene.h"
#include "render/renderer.h"

namespace tavs::test {

// One host device per test binary (validation layer + sync validation + the host's own messenger).
host::Device& hostDevice();
const host::Scene& hostScene();  // assets/default_scene.glb through the host's own loader

// Fails the test if the host's messenger saw errors since SetUp (tavs's commands run on the host's
// device, so its errors land there, not in the engine's messenger).
class HostTest : public ::testing::Test {
protected:
    void SetUp() override;
    void TearDown() override;
    uint32_t errorsAtStart_ = 0;
};

host::HostOptions hostOptions(uint32_t width, uint32_t height, tavs::Method method);

// Frames t = k / 30, k = 0..frames-1, through `app`: every frame's scatter (and its temporalMode into
// `modes` when given).
std::vector<std::vector<float>> hostFrames(host::ExampleHost& app, int frames,
                                           std::vector<std::string>* modes = nullptr);

// The engine's own render of the default scene (owned device, its surface pass for distances): the scatter
// AOV and the depth (distance) AOV of frame `frames - 1`, frames at t = k / 30.
struct Reference {
    std::vector<float> scatter, distance;
};
// `pointLight`: the scene's light turned into a point light at the same place.
Reference engineReference(uint32_t width, uint32_t height, frame::ScatterMethod method, int frames,
                          bool pointLight = false);
// The same for `scene`, with the renderer settings tavs::Settings' defaults give the API's renderer.
Reference engineReference(const scene::Scene& scene, uint32_t width, uint32_t height, frame::ScatterMethod method,
                          int frames);

// The host's scatter against the engine's away from silhouettes (where the host's rasterised depth and
// tavs's surface pass may see different surfaces): every interior pixel within 5e-4 of the peak.
void expectScatterMatches(const std::vector<float>& got, const Reference& ref, uint32_t width, uint32_t height);

// The default scene without its ceiling, in the host's and the engine's form (the closed room would
// shadow the whole interior from a directional light).
host::Scene withoutCeiling(host::Scene scene);
void removeCeiling(scene::Scene& scene);

// A light placed at a fixed world pose, added to the host's scene (on a node of its own, shining along
// the node's -Z) and to the engine's (detached).
struct PlacedLight {
    tavs::LightType type = tavs::LightType::Point;
    glm::vec3 position{0.0f}, direction{0.0f, -1.0f, 0.0f}, color{1.0f};
    float intensity = 1.0f, innerConeAngle = 0.0f, outerConeAngle = 0.6f, range = 0.0f;
};
void addLight(host::Scene& host, scene::Scene& engine, const PlacedLight& light);

// The host path fits the lights' shadow projections to the instances' bounds padded by an eighth on each
// side (frame/light_bounds.h), the tool path to the file's own bounds: a directional light's box and entry
// plane would differ. Two small quads at the padded corners (outside the room, under its floor and beside
// its walls, where no light's shadow reaches the interior) give the engine's scene the host's bounds.
void matchHostLightBounds(const host::Scene& host, scene::Scene& engine);

// Options of a host built against the header `headerVersion` (0.2 .. 0.4): it passes the 0.4 layout of
// FrameInputs (one light, no range) to record().
host::HostOptions olderHeaderOptions(host::HostOptions options, uint32_t headerVersion);

}  // namespace tavs::test
