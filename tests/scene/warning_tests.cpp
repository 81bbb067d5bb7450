// What a file holds that tavs does not render: one warning each (Scene::warnings), never dropped
// silently, and the file still loads. Plus what is not a warning: a well-formed file of rendered
// features has none.
#include <string>

#include "gltf_builder.h"
#include "scene/diagnostics.h"
#include "scene/gltf_loader.h"

namespace tavs::scene::test {
namespace {

// Loads `b` and expects exactly one warning, on `element`, whose message contains `needle`.
void expectOneWarning(GltfBuilder b, const std::string& element, const std::string& needle) {
    const Scene s = loadScene(b.write(testDir(), "w.gltf"));
    ASSERT_EQ(s.warnings.size(), 1u) << (s.warnings.empty() ? std::string("no warning")
                                                            : s.warnings[0].element + ": " + s.warnings[0].message);
    EXPECT_EQ(s.warnings[0].element, element);
    EXPECT_NE(s.warnings[0].message.find(needle), std::string::npos) << s.warnings[0].message;
    const std::string line = formatWarning(s.sourcePath, s.warnings[0]);
    EXPECT_EQ(line, s.sourcePath + ": " + element + ": " + s.warnings[0].message);
    EXPECT_EQ(line.find('\n'), std::string::npos);
}

json material(json m = json::object()) {
    json base = {{"pbrMetallicRoughness", {{"baseColorFactor", {0.5, 0.5, 0.5, 1.0}}}}};
    base.update(m, true);
    return base;
}

// The quad with material 0 = `m`, and one texture (for texture references to name).
GltfBuilder withMaterial(json m) {
    GltfBuilder b = quadScene();
    b.j["materials"] = json::array({m});
    b.j["meshes"][0]["primitives"][0]["material"] = 0;
    b.j["images"] = json::array({{{"uri", "missing.png"}}});
    b.j["textures"] = json::array({{{"source", 0}}});
    return b;
}

json lights(const std::vector<json>& list) { return json(list); }

GltfBuilder withLights(const json& lightList, const std::vector<int>& lightOfNode) {
    GltfBuilder b = quadScene();
    b.j["extensionsUsed"] = {"KHR_lights_punctual"};
    b.j["extensions"]["KHR_lights_punctual"]["lights"] = lightList;
    std::vector<int> roots{0};
    for (int l : lightOfNode) {
        json node = {{"translation", {0, 3, 1}}};
        node["extensions"]["KHR_lights_punctual"]["light"] = l;
        roots.push_back(b.addNode(node));
    }
    b.setScene(roots);
    return b;
}

const json kSpot = {{"type", "spot"}, {"intensity", 5}, {"spot", {{"outerConeAngle", 0.6}}}};
const json kDirectional = {{"type", "directional"}, {"intensity", 2}};

TEST(SceneWarnings, RenderedFeaturesGiveNone) {
    GltfBuilder b = withLights(lights({kSpot}), {0});
    b.j["materials"] = json::array({material()});
    b.j["meshes"][0]["primitives"][0]["material"] = 0;
    b.j["cameras"] = json::array({{{"type", "perspective"}, {"perspective", {{"yfov", 0.7}, {"znear", 0.1}}}}});
    b.j["scenes"][0]["nodes"].push_back(b.addNode({{"camera", 0}, {"translation", {0, 0, 5}}}));
    const Scene s = loadScene(b.write(testDir(), "clean.gltf"));
    EXPECT_TRUE(s.warnings.empty()) << s.warnings[0].element << ": " << s.warnings[0].message;
}

TEST(SceneWarnings, SecondCamera) {
    GltfBuilder b = quadScene();
    b.j["cameras"] = json::array(
        {{{"type", "perspective"}, {"perspective", {{"yfov", 0.7}, {"znear", 0.1}}}},
         {{"type", "orthographic"}, {"orthographic", {{"xmag", 1}, {"ymag", 1}, {"znear", 0.1}, {"zfar", 10}}}}});
    b.addNode({{"camera", 0}, {"translation", {0, 0, 5}}});
    b.addNode({{"camera", 1}, {"translation", {0, 0, 6}}});
    b.setScene({0, 1, 2});
    expectOneWarning(b, "nodes[2]", "camera 1 ignored: only the first camera (on nodes[1]) is rendered");
}

TEST(SceneWarnings, ThreeMixedLightsLoadWithoutWarning) {
    const json point = {{"type", "point"}, {"intensity", 5}};
    const Scene s = loadScene(withLights(lights({kSpot, point, kDirectional}), {0, 1, 2}).write(testDir(), "l3.gltf"));
    EXPECT_TRUE(s.warnings.empty()) << s.warnings[0].element << ": " << s.warnings[0].message;
    ASSERT_EQ(s.lights.size(), 3u);
    const LightType types[] = {LightType::Spot, LightType::Point, LightType::Directional};
    for (size_t i = 0; i < 3; ++i) {
        EXPECT_TRUE(s.lights[i].fromFile);
        EXPECT_EQ(s.lights[i].type, types[i]);
        EXPECT_EQ(s.lights[i].node, int(i) + 1);  // each follows its own node
    }
}

TEST(SceneWarnings, LightsBeyondTheMaximumAreDroppedByName) {
    // kMaxLights + 2 light nodes (nodes[1..10]); the last two are dropped, each named.
    std::vector<int> lightOfNode;
    std::vector<json> list;
    for (size_t i = 0; i < kMaxLights + 2; ++i) {
        list.push_back(kSpot);
        lightOfNode.push_back(int(i));
    }
    const Scene s = loadScene(withLights(lights(list), lightOfNode).write(testDir(), "l10.gltf"));
    EXPECT_EQ(s.lights.size(), kMaxLights);
    ASSERT_EQ(s.warnings.size(), 2u);
    for (size_t k = 0; k < 2; ++k) {
        const size_t light = kMaxLights + k;
        EXPECT_EQ(s.warnings[k].element, "nodes[" + std::to_string(light + 1) + "].extensions.KHR_lights_punctual");
        EXPECT_NE(s.warnings[k].message.find("light " + std::to_string(light) + " dropped: at most 8 lights"),
                  std::string::npos)
            << s.warnings[k].message;
    }
}

TEST(SceneWarnings, NinthLightWarns) {
    std::vector<int> lightOfNode;
    std::vector<json> list;
    for (size_t i = 0; i < kMaxLights + 1; ++i) {
        list.push_back(i % 2 ? kDirectional : kSpot);
        lightOfNode.push_back(int(i));
    }
    expectOneWarning(withLights(lights(list), lightOfNode), "nodes[9].extensions.KHR_lights_punctual",
                     "light 8 dropped");
}

TEST(SceneWarnings, UnsupportedExtensionUsed) {
    GltfBuilder b = quadScene();
    b.j["extensionsUsed"] = {"EXT_lights_image_based"};
    b.j["extensions"]["EXT_lights_image_based"] = {{"lights", json::array()}};
    expectOneWarning(b, "extensions.EXT_lights_image_based", "extension EXT_lights_image_based is not supported");
}

TEST(SceneWarnings, DeclaredExtensionNobodyUses) {
    GltfBuilder b = quadScene();
    b.j["extensionsUsed"] = {"KHR_mesh_quantization"};
    expectOneWarning(b, "extensionsUsed[0]", "extension KHR_mesh_quantization is not supported");
}

TEST(SceneWarnings, RequiredUnsupportedExtensionStaysAnError) {
    GltfBuilder b = quadScene();
    b.j["extensionsUsed"] = {"KHR_draco_mesh_compression"};
    b.j["extensionsRequired"] = {"KHR_draco_mesh_compression"};
    expectBadInput(b.write(testDir(), "draco.gltf"), {"extensionsRequired[0]", "KHR_draco_mesh_compression"});
}

TEST(SceneWarnings, MaterialExtension) {
    GltfBuilder b =
        withMaterial(material({{"extensions", {{"KHR_materials_emissive_strength", {{"emissiveStrength", 4}}}}}}));
    b.j["extensionsUsed"] = {"KHR_materials_emissive_strength"};
    expectOneWarning(b, "materials[0].extensions.KHR_materials_emissive_strength",
                     "KHR_materials_emissive_strength ignored: materials render with baseColorFactor only");
}

TEST(SceneWarnings, OtherTextures) {
    const Scene s =
        loadScene(withMaterial(material({{"normalTexture", {{"index", 0}}}, {"occlusionTexture", {{"index", 0}}}}))
                      .write(testDir(), "t.gltf"));
    ASSERT_EQ(s.warnings.size(), 2u);
    EXPECT_EQ(s.warnings[0].element, "materials[0].normalTexture");
    EXPECT_EQ(s.warnings[1].element, "materials[0].occlusionTexture");
}

TEST(SceneWarnings, AlphaModeBlend) {
    expectOneWarning(withMaterial(material({{"alphaMode", "BLEND"}})), "materials[0].alphaMode",
                     "BLEND ignored: renders opaque");
}

TEST(SceneWarnings, Emission) {
    expectOneWarning(withMaterial(material({{"emissiveFactor", {1, 0.5, 0}}})), "materials[0].emissiveFactor",
                     "emission ignored");
}

TEST(SceneWarnings, VertexColours) {
    GltfBuilder b = quadScene();
    b.j["meshes"][0]["primitives"][0]["attributes"]["COLOR_0"] =
        b.addVec4({{1, 0, 0, 1}, {1, 0, 0, 1}, {1, 0, 0, 1}, {1, 0, 0, 1}});
    expectOneWarning(b, "meshes[0].primitives[0].attributes.COLOR_0", "vertex colours are not rendered");
}

TEST(SceneWarnings, MorphTargets) {
    GltfBuilder b = quadScene();
    const int offsets = b.addVec3({{0, 0, 1}, {0, 0, 1}, {0, 0, 1}, {0, 0, 1}});
    b.j["meshes"][0]["primitives"][0]["targets"] = json::array({{{"POSITION", offsets}}});
    b.j["meshes"][0]["weights"] = {0.5};
    expectOneWarning(b, "meshes[0].primitives[0].targets", "morph targets ignored: renders the base shape");
}

TEST(SceneWarnings, MorphWeightsAnimation) {
    GltfBuilder b = quadScene();
    const int offsets = b.addVec3({{0, 0, 1}, {0, 0, 1}, {0, 0, 1}, {0, 0, 1}});
    b.j["meshes"][0]["primitives"][0]["targets"] = json::array({{{"POSITION", offsets}}});
    const int times = b.addScalars({0.0f, 1.0f});
    const int weights = b.addScalars({0.0f, 1.0f});
    b.j["animations"] =
        json::array({{{"samplers", json::array({{{"input", times}, {"output", weights}}})},
                      {"channels", json::array({{{"sampler", 0}, {"target", {{"node", 0}, {"path", "weights"}}}}})}}});
    const Scene s = loadScene(b.write(testDir(), "mw.gltf"));
    ASSERT_EQ(s.warnings.size(), 2u);
    EXPECT_EQ(s.warnings[1].element, "animations[0].channels[0]");
    EXPECT_NE(s.warnings[1].message.find("weights animation ignored"), std::string::npos);
}

TEST(SceneWarnings, Skin) {
    GltfBuilder b = quadScene();
    const int joint = b.addNode(json::object());
    const glm::mat4 identity(1.0f);
    const int bind = b.addAccessor(b.addView(&identity, sizeof identity), 5126, 1, "MAT4");
    b.j["skins"] = json::array({{{"joints", {joint}}, {"inverseBindMatrices", bind}}});
    b.j["nodes"][0]["skin"] = 0;
    b.setScene({0, joint});
    expectOneWarning(b, "nodes[0].skin", "skin ignored: the mesh renders in the bind pose");
}

TEST(SceneWarnings, OtherScene) {
    GltfBuilder b = quadScene();
    b.j["scenes"].push_back({{"nodes", {0}}});
    expectOneWarning(b, "scenes[1]", "not rendered");
}

TEST(SceneWarnings, NonStringName) {
    GltfBuilder b = quadScene();
    b.j["scenes"][0]["name"] = 7;
    expectOneWarning(b, "scenes[0].name", "expected a string, got number");
}

TEST(SceneWarnings, TextureIndexMinusOne) {
    json m = material();
    m["pbrMetallicRoughness"]["baseColorTexture"] = {{"index", -1}};
    expectOneWarning(withMaterial(m), "materials[0].pbrMetallicRoughness.baseColorTexture.index",
                     "-1 is not a texture index");
}

TEST(SceneWarnings, OneMessageForManyElementsIsOneLine) {
    GltfBuilder b = quadScene();
    for (int i = 0; i < 3; ++i) b.j["materials"].push_back(material({{"alphaMode", "BLEND"}}));
    const Scene s = loadScene(b.write(testDir(), "many.gltf"));
    ASSERT_EQ(s.warnings.size(), 1u);
    EXPECT_EQ(s.warnings[0].element, "materials[0].alphaMode");
    EXPECT_NE(s.warnings[0].message.find("(and 2 more elements)"), std::string::npos) << s.warnings[0].message;
}

}  // namespace
}  // namespace tavs::scene::test
