// Shared by the API tests: the example host (tools/example_host) on its own validated device, the
// default scene as the host reads it, and the engine's reference render of the same scene.
#pragma once
#include <memory>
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

// The engine's own render of the default scene (owned device, its surface pass for distances): the scatter
// AOV and the depth (distance) AOV of frame `frames - 1`, frames at t = k / 30.
struct Reference {
    std::vector<float> scatter, distance;
};
// `pointLight`: the scene's light turned into a point light at the same place.
Reference engineReference(uint32_t width, uint32_t height, frame::ScatterMethod method, int frames,
                          bool pointLight = false);

}  // namespace tavs::test
