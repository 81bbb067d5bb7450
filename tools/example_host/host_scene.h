// The example host's own scene: what a host engine would already have. Read from a glTF 2.0 binary
// (.glb) with tinygltf, independently of tavs (tavs only ever sees the triangles the host registers and
// the transforms it passes per frame). Supports what the bundled default scene uses: triangle
// primitives, a node hierarchy with TRS or matrices, LINEAR / STEP animation of translation, rotation
// and scale, one perspective camera, up to 8 KHR_lights_punctual spot, directional or point lights (with
// their range) and the tavs medium in the scene's extras.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include "tavs/tavs.h"

namespace host {

struct Primitive {
    std::vector<float> positions;             // xyz per vertex, node-local
    std::vector<float> normals;               // xyz per vertex
    std::vector<uint32_t> indices;            // triangle list
    glm::vec4 color{0.8f, 0.8f, 0.8f, 1.0f};  // baseColorFactor
};

struct Draw {
    uint32_t primitive = 0;
    uint32_t node = 0;
};

struct Node {
    int parent = -1;
    bool hasMatrix = false;
    glm::mat4 matrix{1.0f};
    glm::vec3 translation{0.0f}, scale{1.0f};
    glm::quat rotation{1.0f, 0.0f, 0.0f, 0.0f};
    bool moving = false;  // animated, or below an animated node
};

struct Channel {
    uint32_t node = 0;
    enum class Path { Translation, Rotation, Scale } path = Path::Translation;
    bool step = false;  // STEP, else LINEAR
    std::vector<float> times;
    std::vector<glm::vec4> values;  // xyz or quaternion xyzw
};

// A light on its node (it sits at the node's origin and shines along its -Z).
struct SceneLight {
    uint32_t node = 0;
    tavs::Light light;  // position / direction filled in by worldLights()
};
constexpr size_t kMaxLights = 8;  // as many as tavs renders (FrameInputs::light + 7 additional lights)

struct Scene {
    std::vector<Primitive> primitives;
    std::vector<Draw> draws;
    std::vector<Node> nodes;
    std::vector<Channel> channels;
    float duration = 0.0f;  // the animation loops over it

    uint32_t cameraNode = 0;
    float yfov = 0.8f, znear = 0.05f, zfar = 100.0f;
    std::vector<SceneLight> lights;  // 1..kMaxLights, in node order
    tavs::Medium medium;
    std::vector<std::string> warnings;  // what the file holds that the host drops (one line each)

    std::vector<glm::mat4> worldTransforms(double t) const;
    bool nodeMoving(uint32_t node) const { return nodes[node].moving; }
};

// Throws std::runtime_error with the reason on anything it cannot read.
Scene loadScene(const std::string& path);

// The camera's world-to-view matrix (scale stripped) and the lights in world space at these transforms.
glm::mat4 cameraView(const Scene& scene, const std::vector<glm::mat4>& world);
tavs::Light worldLight(const Scene& scene, const std::vector<glm::mat4>& world, size_t index = 0);
std::vector<tavs::Light> worldLights(const Scene& scene, const std::vector<glm::mat4>& world);
// Vulkan clip space: y down, depth 0..1 (what tavs::Camera::projection expects).
glm::mat4 vulkanPerspective(float yfov, float aspect, float znear, float zfar);

}  // namespace host
