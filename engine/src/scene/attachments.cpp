// The camera and the light placed by their nodes (Scene::cameraAt / lightAt, declared in scene.h).
#include <cmath>

#include <fmt/format.h>

#include "core/error.h"
#include "scene/scene.h"

namespace tavs::scene {
namespace {

// A camera or light needs an invertible world matrix: a view matrix and a shadow projection are
// built from its inverse. Tested in double on the 3x3 part, relative to the column lengths so that
// uniform scale does not matter, only collapse (a zero scale, or columns that are nearly parallel).
bool invertible(const glm::mat4& m) {
    const glm::dvec3 c0(m[0]), c1(m[1]), c2(m[2]), t(m[3]);
    const double l0 = glm::length(c0), l1 = glm::length(c1), l2 = glm::length(c2);
    const double det = glm::dot(c0, glm::cross(c1, c2));
    // 1e-18: the float column length the camera code normalises by must not underflow.
    const bool finite = std::isfinite(l0 * l1 * l2) && std::isfinite(det) && std::isfinite(glm::length(t));
    return finite && l0 > 1e-18 && l1 > 1e-18 && l2 > 1e-18 && std::fabs(det) > 1e-6 * l0 * l1 * l2;
}

const glm::mat4& nodeWorld(const Scene& scene, int node, const std::vector<glm::mat4>& world, const char* what) {
    if (node < 0 || static_cast<size_t>(node) >= world.size())
        throwRuntime(fmt::format("scene: the {} is attached to nodes[{}], which does not exist", what, node));
    const glm::mat4& m = world[static_cast<size_t>(node)];
    if (!invertible(m))
        throwBadInput(fmt::format("{}: nodes[{}]: {} world matrix is not invertible",
                                  scene.sourcePath.empty() ? std::string("scene") : scene.sourcePath, node, what));
    return m;
}

}  // namespace

Camera Scene::cameraAt(const std::vector<glm::mat4>& world) const {
    if (camera.node < 0) return camera;
    const glm::mat4& m = nodeWorld(*this, camera.node, world, "camera");
    Camera out = camera;
    // The view must be rigid: strip any scale the node hierarchy put on the camera.
    for (int c = 0; c < 3; ++c) out.cameraToWorld[c] = glm::vec4(glm::vec3(m[c]) / glm::length(glm::vec3(m[c])), 0.0f);
    out.cameraToWorld[3] = m[3];
    return out;
}

Light Scene::lightAt(const std::vector<glm::mat4>& world, size_t index) const {
    const Light& light = lights.at(index);
    if (light.node < 0) return light;
    const glm::mat4& m = nodeWorld(*this, light.node, world, "light");
    Light out = light;
    out.position = glm::vec3(m[3]);
    // KHR_lights_punctual: lights shine along their local -Z.
    const glm::vec3 dir = glm::mat3(m) * glm::vec3(0.0f, 0.0f, -1.0f);
    out.direction = dir / glm::length(dir);
    return out;
}

std::vector<Light> Scene::lightsAt(const std::vector<glm::mat4>& world) const {
    std::vector<Light> out;
    for (size_t i = 0; i < lights.size(); ++i) out.push_back(lightAt(world, i));
    return out;
}

}  // namespace tavs::scene
