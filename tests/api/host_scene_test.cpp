// The example host's scene loader reads the lights as the engine's loader does: every KHR_lights_punctual
// light up to eight, in node order, with its type, placement and range, and one warning line for each
// light past the eighth.
#include <cmath>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <gtest/gtest.h>

#include "host_scene.h"
#include "scene/gltf_builder.h"

namespace tavs::test {
namespace {

using scene::test::GltfBuilder;
using scene::test::json;

TEST(HostScene, ReadsEveryLightAsTheEngineDoes) {
    GltfBuilder b;
    const int pos = b.addVec3({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}});
    const int nor = b.addVec3({{0, 0, 1}, {0, 0, 1}, {0, 0, 1}, {0, 0, 1}});
    b.addMesh(pos, b.addIndices<uint16_t>({0, 1, 2, 0, 2, 3}), nor);
    std::vector<int> roots = {b.addNode({{"mesh", 0}})};
    b.j["cameras"] = json::array({{{"type", "perspective"}, {"perspective", {{"yfov", 0.8}, {"znear", 0.1}}}}});
    roots.push_back(b.addNode({{"camera", 0}, {"translation", {0, 0, 5}}}));
    const char* types[] = {"spot", "point", "directional"};
    const int count = 10;
    for (int i = 0; i < count; ++i) {
        json light = {{"type", types[i % 3]}, {"intensity", 1.0 + i}};
        if (i % 3 != 2) light["range"] = 2.0 + i;
        if (i % 3 == 0) light["spot"] = {{"innerConeAngle", 0.1}, {"outerConeAngle", 0.5}};
        b.j["extensions"]["KHR_lights_punctual"]["lights"].push_back(light);
        const float h = 0.5f * float(i) / float(count);  // rotations about X, each light its own
        roots.push_back(b.addNode({{"translation", {i, 2, -i}},
                                   {"rotation", {-std::sin(h), 0, 0, std::cos(h)}},
                                   {"extensions", {{"KHR_lights_punctual", {{"light", i}}}}}}));
    }
    b.j["extensionsUsed"] = {"KHR_lights_punctual"};
    b.setScene(roots);
    const std::string path = b.write(scene::test::testDir(), "lights.glb", scene::test::Container::Glb);

    const host::Scene hs = host::loadScene(path);
    const scene::Scene es = scene::loadScene(path);
    ASSERT_EQ(hs.lights.size(), host::kMaxLights);
    ASSERT_EQ(es.lights.size(), scene::kMaxLights);
    ASSERT_EQ(hs.warnings.size(), size_t(count) - host::kMaxLights);
    for (size_t w = 0; w < hs.warnings.size(); ++w) {
        EXPECT_NE(hs.warnings[w].find("light " + std::to_string(host::kMaxLights + w) + " dropped"), std::string::npos)
            << hs.warnings[w];
        EXPECT_NE(hs.warnings[w].find("lights.glb"), std::string::npos) << hs.warnings[w];
    }
    const std::vector<tavs::Light> lights = host::worldLights(hs, hs.worldTransforms(0.0));
    for (size_t i = 0; i < lights.size(); ++i) {
        SCOPED_TRACE("light " + std::to_string(i));
        const tavs::Light& h = lights[i];
        const scene::Light& e = es.lights[i];
        const scene::LightType type = h.type == tavs::LightType::Spot    ? scene::LightType::Spot
                                      : h.type == tavs::LightType::Point ? scene::LightType::Point
                                                                         : scene::LightType::Directional;
        EXPECT_EQ(type, e.type);
        EXPECT_FLOAT_EQ(h.intensity, e.intensity);
        EXPECT_FLOAT_EQ(h.range, e.range);
        EXPECT_FLOAT_EQ(h.outerConeAngle, e.outerConeAngle);
        EXPECT_LT(glm::length(glm::vec3(h.position[0], h.position[1], h.position[2]) - e.position), 1e-5f);
        if (e.type != scene::LightType::Point) {
            EXPECT_LT(glm::length(glm::vec3(h.direction[0], h.direction[1], h.direction[2]) - e.direction), 1e-5f);
        }
    }
}

}  // namespace
}  // namespace tavs::test
