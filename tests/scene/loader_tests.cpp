// Valid glTF input: meshes, indices, normals, hierarchy, camera, lights, medium, containers.
#include <cmath>
#include <cstdlib>
#include <filesystem>

#include <glm/gtc/quaternion.hpp>

#include "gltf_builder.h"
#include "scene/gltf_loader.h"

namespace tavs::scene::test {
namespace {

constexpr float kEps = 1e-5f;

void expectVec3(const glm::vec3& a, const glm::vec3& b, float eps = kEps) {
    EXPECT_NEAR(a.x, b.x, eps);
    EXPECT_NEAR(a.y, b.y, eps);
    EXPECT_NEAR(a.z, b.z, eps);
}

TEST(SceneLoader, IndexedQuadU16) {
    const Scene s = loadScene(quadScene().write(testDir(), "quad.gltf"));
    ASSERT_EQ(s.meshes.size(), 1u);
    const Mesh& m = s.meshes[0];
    EXPECT_EQ(m.positions.size(), 4u);
    EXPECT_EQ(m.indices, (std::vector<uint32_t>{0, 1, 2, 0, 2, 3}));
    EXPECT_EQ(m.adjacency.size(), 12u);
    expectVec3(m.boundsMin, {0, 0, 0});
    expectVec3(m.boundsMax, {1, 1, 0});
    ASSERT_EQ(s.nodes.size(), 1u);
    EXPECT_EQ(s.nodes[0].meshes, (std::vector<uint32_t>{0}));
    EXPECT_EQ(s.roots, (std::vector<uint32_t>{0}));
    expectVec3(s.boundsMin, {0, 0, 0});
    expectVec3(s.boundsMax, {1, 1, 0});
}

template <typename T>
void checkIndexType() {
    GltfBuilder b = quadScene<T>({3, 0, 2, 2, 0, 1});
    const Scene s = loadScene(b.write(testDir(), "idx.gltf"));
    EXPECT_EQ(s.meshes.at(0).indices, (std::vector<uint32_t>{3, 0, 2, 2, 0, 1}));
    EXPECT_EQ(b.j["accessors"][1]["componentType"], sizeof(T) == 1 ? 5121 : sizeof(T) == 2 ? 5123 : 5125);
}
TEST(SceneLoader, IndicesU8) { checkIndexType<uint8_t>(); }
TEST(SceneLoader, IndicesU16) { checkIndexType<uint16_t>(); }
TEST(SceneLoader, IndicesU32) { checkIndexType<uint32_t>(); }

TEST(SceneLoader, NonIndexedGetsSequentialIndicesAndFlatNormal) {
    GltfBuilder b;
    b.addMesh(b.addVec3({{0, 0, 0}, {2, 0, 0}, {0, 3, 0}}));
    b.addNode({{"mesh", 0}});
    b.setScene({0});
    const Scene s = loadScene(b.write(testDir(), "tri.gltf"));
    const Mesh& m = s.meshes.at(0);
    EXPECT_EQ(m.indices, (std::vector<uint32_t>{0, 1, 2}));
    ASSERT_EQ(m.normals.size(), 3u);
    for (const glm::vec3& n : m.normals) expectVec3(n, {0, 0, 1});
}

TEST(SceneLoader, GeneratedNormalsAreAreaWeighted) {
    // Vertex 0 is shared by a triangle in the XY plane (normal +Z, doubled area 4) and one in the XZ
    // plane (normal +Y, doubled area 1): the area-weighted normal is (0, 1, 4) / sqrt(17).
    GltfBuilder b;
    const int pos = b.addVec3({{0, 0, 0}, {2, 0, 0}, {0, 2, 0}, {0, 0, 1}, {1, 0, 0}});
    const int idx = b.addIndices<uint16_t>({0, 1, 2, 0, 3, 4});
    b.addMesh(pos, idx);
    b.addNode({{"mesh", 0}});
    b.setScene({0});
    const Scene s = loadScene(b.write(testDir(), "normals.gltf"));
    const Mesh& m = s.meshes.at(0);
    expectVec3(m.normals[0], glm::vec3(0, 1, 4) / std::sqrt(17.0f));
    expectVec3(m.normals[1], {0, 0, 1});
    expectVec3(m.normals[3], {0, 1, 0});
}

TEST(SceneLoader, NormalsFromFileAreKept) {
    GltfBuilder b;
    const int pos = b.addVec3({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});
    const int nrm = b.addVec3({{1, 0, 0}, {0, 1, 0}, {0, 0, -1}});
    b.addMesh(pos, -1, nrm);
    b.addNode({{"mesh", 0}});
    b.setScene({0});
    const Scene s = loadScene(b.write(testDir(), "n.gltf"));
    expectVec3(s.meshes[0].normals[0], {1, 0, 0});
    expectVec3(s.meshes[0].normals[2], {0, 0, -1});
}

TEST(SceneLoader, StripAndFanBecomeTriangleLists) {
    GltfBuilder b;
    const int pos = b.addVec3({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}, {2, 1, 0}});
    const int idx = b.addIndices<uint16_t>({0, 1, 2, 3, 4});
    b.addMesh(pos, idx, -1, 5);  // strip
    b.addMesh(pos, idx, -1, 6);  // fan
    b.addNode({{"mesh", 0}});
    b.addNode({{"mesh", 1}});
    b.setScene({0, 1});
    const Scene s = loadScene(b.write(testDir(), "strip.gltf"));
    // Strip triangle i = (p_i, p_{i+1+i%2}, p_{i+2-i%2}): odd ones swap to keep the winding (spec 3.7.2.1).
    EXPECT_EQ(s.meshes[0].indices, (std::vector<uint32_t>{0, 1, 2, 1, 3, 2, 2, 3, 4}));
    EXPECT_EQ(s.meshes[1].indices, (std::vector<uint32_t>{1, 2, 0, 2, 3, 0, 3, 4, 0}));
}

TEST(SceneLoader, BaseColorFromMaterial) {
    GltfBuilder b = quadScene();
    b.j["materials"] = json::array({{{"pbrMetallicRoughness", {{"baseColorFactor", {0.25, 0.5, 0.75, 1.0}}}}}});
    b.j["meshes"][0]["primitives"][0]["material"] = 0;
    const Scene s = loadScene(b.write(testDir(), "mat.gltf"));
    EXPECT_FLOAT_EQ(s.meshes[0].baseColor.g, 0.5f);
    EXPECT_FLOAT_EQ(s.meshes[0].baseColor.b, 0.75f);
}

TEST(SceneLoader, TrsParentMatrixChild) {
    // Parent: T(1,2,3) R(90 deg about Z) S(2); child: matrix translating by (1,0,0).
    // Child origin in world = T + R * (S * (1,0,0)) = (1,2,3) + (0,2,0) = (1,4,3).
    GltfBuilder b = quadScene();
    const float h = std::sqrt(0.5f);
    b.j["nodes"] = json::array();
    b.addNode({{"translation", {1, 2, 3}}, {"rotation", {0, 0, h, h}}, {"scale", {2, 2, 2}}, {"children", {1}}});
    b.addNode({{"matrix", {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 1, 0, 0, 1}}, {"mesh", 0}});
    b.setScene({0});
    const Scene s = loadScene(b.write(testDir(), "trs.gltf"));
    ASSERT_EQ(s.nodes.size(), 2u);
    EXPECT_EQ(s.nodes[1].parent, 0);
    EXPECT_TRUE(s.nodes[1].hasMatrix);
    const std::vector<glm::mat4> w = s.worldTransforms(0.0);
    expectVec3(glm::vec3(w[1][3]), {1, 4, 3});
    // The child's local +X axis maps to world +Y scaled by 2.
    expectVec3(glm::vec3(w[1][0]), {0, 2, 0});
    // Quad corner (1,1,0) in world: (1,4,3) + R*S*(1,1,0) = (1,4,3) + (-2,2,0).
    expectVec3(glm::vec3(w[1] * glm::vec4(1, 1, 0, 1)), {-1, 6, 3});
    expectVec3(s.boundsMin, {-1, 4, 3});
    expectVec3(s.boundsMax, {1, 6, 3});
}

TEST(SceneLoader, MatrixParentTrsChild) {
    GltfBuilder b = quadScene();
    b.j["nodes"] = json::array();
    // Column-major: scale 3 on X, translation (0, 0, -5).
    b.addNode({{"matrix", {3, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, -5, 1}}, {"children", {1}}});
    b.addNode({{"translation", {1, 1, 1}}, {"mesh", 0}});
    b.setScene({0});
    const Scene s = loadScene(b.write(testDir(), "mat.gltf"));
    const std::vector<glm::mat4> w = s.worldTransforms(0.0);
    expectVec3(glm::vec3(w[1][3]), {3, 1, -4});
}

TEST(SceneLoader, PerspectiveCamera) {
    GltfBuilder b = quadScene();
    b.j["cameras"] =
        json::array({{{"type", "perspective"},
                      {"perspective", {{"yfov", 0.7}, {"aspectRatio", 1.5}, {"znear", 0.1}, {"zfar", 100}}}}});
    b.addNode({{"camera", 0}, {"translation", {0, 1, 5}}, {"scale", {2, 2, 2}}});
    b.setScene({0, 1});
    const Scene s = loadScene(b.write(testDir(), "cam.gltf"));
    EXPECT_TRUE(s.camera.fromFile);
    EXPECT_FLOAT_EQ(s.camera.yfov, 0.7f);
    EXPECT_FLOAT_EQ(s.camera.aspect, 1.5f);
    EXPECT_FLOAT_EQ(s.camera.znear, 0.1f);
    EXPECT_FLOAT_EQ(s.camera.zfar, 100.0f);
    expectVec3(glm::vec3(s.camera.cameraToWorld[3]), {0, 1, 5});
    expectVec3(glm::vec3(s.camera.cameraToWorld[0]), {1, 0, 0});  // scale stripped: rigid view
}

TEST(SceneLoader, InfiniteCameraGetsFarPlaneFromBounds) {
    GltfBuilder b = quadScene();
    b.j["cameras"] = json::array({{{"type", "perspective"}, {"perspective", {{"yfov", 0.7}, {"znear", 0.1}}}}});
    b.addNode({{"camera", 0}, {"translation", {0, 0, 10}}});
    b.setScene({0, 1});
    const Scene s = loadScene(b.write(testDir(), "inf.gltf"));
    EXPECT_FLOAT_EQ(s.camera.aspect, 0.0f);
    // The farthest quad corner is ~10.1 away: the far plane must lie beyond it and be finite.
    EXPECT_GT(s.camera.zfar, 10.1f);
    EXPECT_LT(s.camera.zfar, 100.0f);
}

json spotLight() {
    return {{"type", "spot"},
            {"color", {1, 0.5, 0.25}},
            {"intensity", 40},
            {"range", 30},
            {"spot", {{"innerConeAngle", 0.2}, {"outerConeAngle", 0.6}}}};
}

GltfBuilder withLight(json light, json lightNode) {
    GltfBuilder b = quadScene();
    b.j["extensionsUsed"] = {"KHR_lights_punctual"};
    b.j["extensions"]["KHR_lights_punctual"]["lights"] = json::array({light});
    lightNode["extensions"]["KHR_lights_punctual"]["light"] = 0;
    b.addNode(lightNode);
    b.setScene({0, 1});
    return b;
}

TEST(SceneLoader, SpotLightFromNode) {
    // Rotation -90 deg about X turns the light's local -Z into world -Y.
    const float h = std::sqrt(0.5f);
    GltfBuilder b = withLight(spotLight(), {{"translation", {0, 4, 0}}, {"rotation", {-h, 0, 0, h}}});
    b.j["extensionsRequired"] = {"KHR_lights_punctual"};
    const Scene s = loadScene(b.write(testDir(), "spot.gltf"));
    ASSERT_TRUE(s.lights[0].fromFile);
    EXPECT_EQ(s.lights[0].type, LightType::Spot);
    expectVec3(s.lights[0].position, {0, 4, 0});
    expectVec3(s.lights[0].direction, {0, -1, 0});
    expectVec3(s.lights[0].color, {1, 0.5f, 0.25f});
    EXPECT_FLOAT_EQ(s.lights[0].intensity, 40.0f);
    EXPECT_FLOAT_EQ(s.lights[0].range, 30.0f);
    EXPECT_FLOAT_EQ(s.lights[0].innerConeAngle, 0.2f);
    EXPECT_FLOAT_EQ(s.lights[0].outerConeAngle, 0.6f);
}

// A point light follows its node's position; `range` (optional) is kept for its window.
TEST(SceneLoader, PointLightFromNode) {
    const json point = {{"type", "point"}, {"color", {0.5, 1, 1}}, {"intensity", 25}};
    GltfBuilder b = withLight(point, {{"translation", {1, 3, -2}}});
    const Scene s = loadScene(b.write(testDir(), "point.gltf"));
    ASSERT_TRUE(s.lights[0].fromFile);
    EXPECT_EQ(s.lights[0].type, LightType::Point);
    expectVec3(s.lights[0].position, {1, 3, -2});
    expectVec3(s.lights[0].color, {0.5f, 1, 1});
    EXPECT_FLOAT_EQ(s.lights[0].intensity, 25.0f);
    EXPECT_FLOAT_EQ(s.lights[0].range, 0.0f);
    EXPECT_TRUE(s.warnings.empty()) << s.warnings.front().element << ": " << s.warnings.front().message;
}

TEST(SceneLoader, PointLightWithRange) {
    const json point = {{"type", "point"}, {"intensity", 25}, {"range", 8}};
    GltfBuilder b = withLight(point, {{"translation", {0, 2, 0}}});
    const Scene s = loadScene(b.write(testDir(), "point_range.gltf"));
    EXPECT_EQ(s.lights[0].type, LightType::Point);
    EXPECT_FLOAT_EQ(s.lights[0].range, 8.0f);
    EXPECT_TRUE(s.warnings.empty()) << s.warnings.front().element << ": " << s.warnings.front().message;
}

TEST(SceneLoader, DirectionalLightFromNode) {
    GltfBuilder b = withLight({{"type", "directional"}, {"intensity", 3}}, json::object());
    const Scene s = loadScene(b.write(testDir(), "dir.gltf"));
    EXPECT_EQ(s.lights[0].type, LightType::Directional);
    expectVec3(s.lights[0].direction, {0, 0, -1});
    EXPECT_FLOAT_EQ(s.lights[0].intensity, 3.0f);
    expectVec3(s.lights[0].color, {1, 1, 1});
}

TEST(SceneLoader, MediumFromSceneExtrasScalarAndArray) {
    GltfBuilder b = quadScene();
    b.j["scenes"][0]["extras"] = {
        {"tavs", {{"medium", {{"sigma_a", 0.02}, {"sigma_s", {0.1, 0.2, 0.3}}, {"g", -0.4}}}}}};
    const Scene s = loadScene(b.write(testDir(), "medium.gltf"));
    EXPECT_TRUE(s.medium.fromFile);
    expectVec3(s.medium.sigmaA, {0.02f, 0.02f, 0.02f});
    expectVec3(s.medium.sigmaS, {0.1f, 0.2f, 0.3f});
    EXPECT_FLOAT_EQ(s.medium.g, -0.4f);
}

TEST(SceneLoader, UnrelatedExtrasAreIgnored) {
    GltfBuilder b = quadScene();
    b.j["scenes"][0]["extras"] = {{"author", "x"}, {"other", {1, 2}}};
    const Scene s = loadScene(b.write(testDir(), "extras.gltf"));
    EXPECT_FALSE(s.medium.fromFile);  // the default fog
}

TEST(SceneLoader, ExternalBinAndGlbLoadTheSameScene) {
    const std::string dir = testDir();
    const Scene a = loadScene(quadScene().write(dir, "ext.gltf", Container::ExternalBin));
    const Scene b = loadScene(quadScene().write(dir, "bin.glb", Container::Glb));
    EXPECT_EQ(a.meshes.at(0).indices, b.meshes.at(0).indices);
    EXPECT_EQ(a.meshes.at(0).positions, b.meshes.at(0).positions);
    EXPECT_EQ(b.meshes.at(0).positions.size(), 4u);
}

TEST(SceneLoader, SecondSceneSelectedBySceneProperty) {
    GltfBuilder b = quadScene();
    b.addNode({{"mesh", 0}, {"translation", {10, 0, 0}}});
    b.j["scenes"].push_back({{"nodes", {1}}});
    b.j["scene"] = 1;
    const Scene s = loadScene(b.write(testDir(), "scenes.gltf"));
    EXPECT_EQ(s.roots, (std::vector<uint32_t>{1}));
    expectVec3(s.boundsMin, {10, 0, 0});
    ASSERT_EQ(drawItems(s).size(), 1u);
    EXPECT_EQ(drawItems(s)[0].node, 1u);
}

}  // namespace
}  // namespace tavs::scene::test

namespace tavs::scene::test {
namespace {

// The repository's own default scene must load (and be closed where it is meant to be solid). The asset
// is bundled with the sources, so its absence is a broken checkout: a failure, not a skip.
TEST(SceneLoader, RepositoryDefaultSceneLoads) {
    const std::filesystem::path asset =
        std::filesystem::path(__FILE__).parent_path() / ".." / ".." / "assets" / "default_scene.glb";
    ASSERT_TRUE(std::filesystem::exists(asset)) << "the bundled asset " << asset << " is missing";
    const Scene s = loadScene(asset.string());
    EXPECT_FALSE(s.meshes.empty());
    EXPECT_FALSE(drawItems(s).empty());
    for (int c = 0; c < 3; ++c) {
        EXPECT_TRUE(std::isfinite(s.boundsMin[c]));
        EXPECT_LT(s.boundsMin[c], s.boundsMax[c] + 1e-6f);
    }
    for (const Mesh& m : s.meshes) EXPECT_EQ(m.adjacency.size(), 2 * m.indices.size());
}

}  // namespace
}  // namespace tavs::scene::test

namespace tavs::scene::test {
namespace {

// Every file of the fuzzer's seed corpus (tests/fuzz/corpus) is valid input that loads: a seed that
// is refused only covers the first check it fails, not the forms it was written to cover. The
// exceptions are the fuzzer's findings, kept as regress_* files: they only have to be refused cleanly.
TEST(SceneLoader, EveryFuzzSeedLoads) {
    const char* source = std::getenv("TAVS_SOURCE_DIR");
    ASSERT_NE(source, nullptr) << "TAVS_SOURCE_DIR is set by the test main()";
    const std::filesystem::path corpus = std::filesystem::path(source) / "tests" / "fuzz" / "corpus";
    size_t seeds = 0;
    for (const auto& entry : std::filesystem::directory_iterator(corpus)) {
        SCOPED_TRACE(entry.path().string());
        if (entry.path().filename().string().rfind("regress_", 0) == 0) {
            try {
                (void)loadScene(entry.path().string());
            } catch (const tavs::Error& e) {
                EXPECT_EQ(e.kind(), tavs::ErrorKind::BadInput) << e.what();
            }
            continue;
        }
        const Scene s = loadScene(entry.path().string());
        EXPECT_FALSE(s.meshes.empty());
        ++seeds;
    }
    EXPECT_GE(seeds, 10u);
}

}  // namespace
}  // namespace tavs::scene::test
