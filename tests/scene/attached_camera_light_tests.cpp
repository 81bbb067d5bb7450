// Cameras and lights attached to nodes: they follow the node's animation (and its ancestors'), evaluated
// by Scene::cameraAt / lightAt from the same world transforms the meshes use.
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include "gltf_builder.h"
#include "scene/gltf_loader.h"

namespace tavs::scene::test {
namespace {

void expectVec3(const glm::vec3& a, const glm::vec3& b, float eps = 1e-5f) {
    EXPECT_NEAR(a.x, b.x, eps);
    EXPECT_NEAR(a.y, b.y, eps);
    EXPECT_NEAR(a.z, b.z, eps);
}

// Animation 0 with one LINEAR channel on `node`.
void animate(GltfBuilder& b, int node, const char* path, const std::vector<float>& times,
             const std::vector<glm::vec4>& values) {
    const int input = b.addScalars(times);
    int output = -1;
    if (std::string(path) == "rotation") {
        output = b.addVec4(values);
    } else {
        std::vector<glm::vec3> v3;
        for (const auto& v : values) v3.push_back(glm::vec3(v));
        output = b.addVec3(v3);
    }
    json& anim = b.j["animations"].empty() ? b.j["animations"].emplace_back(json::object()) : b.j["animations"][0];
    const size_t sampler = anim["samplers"].size();
    anim["samplers"].push_back({{"input", input}, {"output", output}});
    anim["channels"].push_back({{"sampler", sampler}, {"target", {{"node", node}, {"path", path}}}});
}

GltfBuilder withCamera(json cameraNode) {
    GltfBuilder b = quadScene();
    b.j["cameras"] = json::array({{{"type", "perspective"}, {"perspective", {{"yfov", 0.7}, {"znear", 0.1}}}}});
    cameraNode["camera"] = 0;
    b.addNode(cameraNode);
    b.setScene({0, 1});
    return b;
}

TEST(AttachedCameraLight, CameraFollowsItsNodesTranslation) {
    GltfBuilder b = withCamera({{"translation", {0, 1, 5}}});
    animate(b, 1, "translation", {0.0f, 1.0f}, {{0, 1, 5, 0}, {2, 1, 5, 0}});
    const Scene s = loadScene(b.write(testDir(), "cam.gltf"));
    EXPECT_EQ(s.camera.node, 1);
    expectVec3(glm::vec3(s.camera.cameraToWorld[3]), {0, 1, 5});  // the placement at t = 0
    expectVec3(glm::vec3(s.cameraAt(s.worldTransforms(0.25)).cameraToWorld[3]), {0.5f, 1, 5});
    expectVec3(glm::vec3(s.cameraAt(s.worldTransforms(0.5)).cameraToWorld[3]), {1, 1, 5});
    EXPECT_TRUE(s.warnings.empty());
}

TEST(AttachedCameraLight, CameraFollowsAnAnimatedAncestorWithoutItsScale) {
    GltfBuilder b = quadScene();
    b.j["cameras"] = json::array({{{"type", "perspective"}, {"perspective", {{"yfov", 0.7}, {"znear", 0.1}}}}});
    const int rig = b.addNode({{"children", {2}}, {"scale", {2, 2, 2}}});
    b.addNode({{"camera", 0}, {"translation", {0, 0, 1}}});
    b.setScene({0, rig});
    // The rig turns 90 degrees about +Y over one second, then holds (the animation loops after 2 s): the
    // camera (at local +Z) swings to +X.
    const float h = std::sqrt(0.5f);
    animate(b, rig, "rotation", {0.0f, 1.0f, 2.0f}, {{0, 0, 0, 1}, {0, h, 0, h}, {0, h, 0, h}});
    const Scene s = loadScene(b.write(testDir(), "rig.gltf"));
    const Camera c = s.cameraAt(s.worldTransforms(1.0));
    expectVec3(glm::vec3(c.cameraToWorld[3]), {2, 0, 0});
    expectVec3(glm::vec3(c.cameraToWorld[2]), {1, 0, 0});                  // looks down its -Z: towards -X, the origin
    EXPECT_NEAR(glm::length(glm::vec3(c.cameraToWorld[0])), 1.0f, 1e-6f);  // rigid: the rig's scale stripped
}

TEST(AttachedCameraLight, InfiniteCameraFarPlaneCoversTheAnimatedPath) {
    GltfBuilder b = withCamera({{"translation", {0, 0, 2}}});
    animate(b, 1, "translation", {0.0f, 1.0f}, {{0, 0, 2, 0}, {0, 0, 40, 0}});
    const Scene s = loadScene(b.write(testDir(), "far.gltf"));
    EXPECT_GT(s.camera.zfar, 40.0f);  // the quad is ~40 away from the camera's last position
}

GltfBuilder withSpot(json lightNode) {
    GltfBuilder b = quadScene();
    b.j["extensionsUsed"] = {"KHR_lights_punctual"};
    b.j["extensions"]["KHR_lights_punctual"]["lights"] =
        json::array({{{"type", "spot"}, {"intensity", 5}, {"spot", {{"outerConeAngle", 0.6}}}}});
    lightNode["extensions"]["KHR_lights_punctual"]["light"] = 0;
    b.addNode(lightNode);
    b.setScene({0, 1});
    return b;
}

TEST(AttachedCameraLight, LightFollowsItsNodesTranslationAndRotation) {
    const float h = std::sqrt(0.5f);
    GltfBuilder b = withSpot({{"translation", {0, 4, 0}}, {"rotation", {-h, 0, 0, h}}});
    animate(b, 1, "translation", {0.0f, 2.0f}, {{0, 4, 0, 0}, {2, 4, 0, 0}});
    // From pointing down (-90 deg about X) to pointing along -Z (no rotation).
    animate(b, 1, "rotation", {0.0f, 2.0f}, {{-h, 0, 0, h}, {0, 0, 0, 1}});
    const Scene s = loadScene(b.write(testDir(), "spot.gltf"));
    EXPECT_EQ(s.lights[0].node, 1);
    expectVec3(s.lights[0].position, {0, 4, 0});
    expectVec3(s.lights[0].direction, {0, -1, 0});
    const Light at1 = s.lightAt(s.worldTransforms(1.0));
    expectVec3(at1.position, {1, 4, 0});
    expectVec3(at1.direction, glm::normalize(glm::vec3(0, -1, -1)));
    const Light at2 = s.lightAt(s.worldTransforms(1.999));
    expectVec3(at2.direction, {0, 0, -1}, 2e-3f);
}

TEST(AttachedCameraLight, LightOnANonInvertibleNodeAtSomeTimeIsBadInput) {
    GltfBuilder b = withSpot({{"translation", {0, 4, 0}}});
    animate(b, 1, "scale", {0.0f, 1.0f, 2.0f}, {{1, 1, 1, 0}, {0, 0, 0, 0}, {0, 0, 0, 0}});
    const Scene s = loadScene(b.write(testDir(), "collapse.gltf"));  // invertible at t = 0
    try {
        (void)s.lightAt(s.worldTransforms(1.0));
        ADD_FAILURE() << "a collapsed light node did not throw";
    } catch (const tavs::Error& e) {
        EXPECT_EQ(e.kind(), tavs::ErrorKind::BadInput);
        EXPECT_NE(std::string(e.what()).find("nodes[1]: light world matrix is not invertible"), std::string::npos)
            << e.what();
    }
}

TEST(AttachedCameraLight, UnattachedCameraAndLightStayWhereTheyAre) {
    Scene s;
    s.nodes.push_back(Node{});
    s.camera.cameraToWorld[3] = glm::vec4(1, 2, 3, 1);
    s.lights[0].position = {4, 5, 6};
    const std::vector<glm::mat4> world{glm::translate(glm::mat4(1.0f), glm::vec3(9.0f))};
    expectVec3(glm::vec3(s.cameraAt(world).cameraToWorld[3]), {1, 2, 3});
    expectVec3(s.lightAt(world).position, {4, 5, 6});
}

}  // namespace
}  // namespace tavs::scene::test
