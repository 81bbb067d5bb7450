#include "scene/defaults.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <fmt/format.h>
#include <glm/gtc/matrix_transform.hpp>

#include "core/error.h"

namespace tavs::scene {
namespace {

constexpr float kDefaultYfov = 0.8f;
constexpr float kFogOpticalDepth = 0.3f;

bool finite(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

// Radius of the bounding sphere around the AABB, never zero (a single point still needs a frame).
float boundsRadius(const Scene& s) {
    const float r = 0.5f * glm::length(s.boundsMax - s.boundsMin);
    return r > 1e-6f ? r : 0.5f;
}

// The camera's positions: at t = 0, and for a camera on a moving node 64 samples over the animation.
std::vector<glm::vec3> cameraPath(const Scene& scene) {
    std::vector<glm::vec3> path{glm::vec3(scene.camera.cameraToWorld[3])};
    const int node = scene.camera.node;
    if (node < 0 || static_cast<size_t>(node) >= scene.nodes.size() || !scene.nodes[size_t(node)].moving) return path;
    float duration = 0.0f;
    for (const Animation& a : scene.animations) duration = std::max(duration, a.duration);
    constexpr int kSamples = 64;
    for (int s = 1; s < kSamples; ++s)
        path.push_back(glm::vec3(scene.worldTransforms(duration * double(s) / double(kSamples - 1))[size_t(node)][3]));
    return path;
}

}  // namespace

void computeBounds(Scene& scene) {
    const std::vector<glm::mat4> world = scene.worldTransforms(0.0);
    glm::vec3 lo(INFINITY), hi(-INFINITY);
    bool any = false;
    for (const DrawItem& item : drawItems(scene)) {
        const Mesh& mesh = scene.meshes[item.mesh];
        if (mesh.positions.empty()) continue;
        const glm::mat4& m = world[item.node];
        // Transform the 8 corners of the local AABB: exact enough for framing, and O(1) per mesh.
        for (int c = 0; c < 8; ++c) {
            const glm::vec3 p((c & 1) ? mesh.boundsMax.x : mesh.boundsMin.x,
                              (c & 2) ? mesh.boundsMax.y : mesh.boundsMin.y,
                              (c & 4) ? mesh.boundsMax.z : mesh.boundsMin.z);
            const glm::vec3 w = glm::vec3(m * glm::vec4(p, 1.0f));
            // Checked per corner: glm::min/max would silently skip a NaN (inf * 0 in the product).
            if (!finite(w))
                throwBadInput(
                    (scene.sourcePath.empty() ? std::string("scene") : scene.sourcePath) +
                    fmt::format(": nodes[{}]: scene bounds: not finite at t=0 (the world transform overflows)",
                                item.node));
            lo = glm::min(lo, w);
            hi = glm::max(hi, w);
        }
        any = true;
    }
    if (!any) {
        lo = glm::vec3(-0.5f);
        hi = glm::vec3(0.5f);
    }
    scene.boundsMin = lo;
    scene.boundsMax = hi;
}

void applyDefaults(Scene& scene) {
    computeBounds(scene);
    const glm::vec3 centre = 0.5f * (scene.boundsMin + scene.boundsMax);
    const float radius = boundsRadius(scene);

    if (!scene.camera.fromFile) {
        Camera cam;
        cam.yfov = kDefaultYfov;
        // Far enough that the bounding sphere fits the vertical field of view, with 10% margin.
        const float distance = 1.1f * radius / std::sin(0.5f * kDefaultYfov);
        const glm::vec3 eye = centre + distance * glm::normalize(glm::vec3(0.0f, 0.5f, 1.0f));
        cam.cameraToWorld = glm::inverse(glm::lookAt(eye, centre, glm::vec3(0.0f, 1.0f, 0.0f)));
        cam.znear = std::max(0.5f * (distance - radius), 1e-3f * distance);
        cam.zfar = 1.5f * (distance + radius);
        scene.camera = cam;
    } else if (!(scene.camera.zfar > 0.0f)) {
        // Infinite projection in the file: far plane just beyond the farthest point of the bounds, from
        // every place an animated camera visits (one far plane for all frames).
        float reach = 0.0f;
        for (const glm::vec3& eye : cameraPath(scene)) reach = std::max(reach, glm::length(eye - centre) + radius);
        scene.camera.zfar = std::max(1.5f * reach, 2.0f * scene.camera.znear);
    }

    // A scene without a light from its file (one built in code, or a file with no light) gets the default.
    const bool fileLights =
        std::any_of(scene.lights.begin(), scene.lights.end(), [](const Light& l) { return l.fromFile; });
    if (!fileLights) {
        Light light;
        light.type = LightType::Spot;
        const float height = 2.0f * radius;
        light.position = centre + glm::vec3(0.0f, height, 0.0f);
        light.direction = glm::vec3(0.0f, -1.0f, 0.0f);
        // The bounding sphere subtends asin(r / h) = 30 degrees from there; 20% margin for the penumbra.
        light.outerConeAngle = std::min(1.2f * std::asin(radius / height), 1.5f);
        light.innerConeAngle = 0.8f * light.outerConeAngle;
        light.intensity = height * height;  // E = I / d^2 = 1 at the centre
        scene.lights = {light};
    }

    if (!scene.medium.fromFile) {
        const float diagonal = 2.0f * radius;
        // sigma_t = sigma_s + sigma_a = 1.1 sigma_s, and sigma_t * diagonal = kFogOpticalDepth.
        const float sigmaS = kFogOpticalDepth / (1.1f * diagonal);
        Medium medium;
        medium.sigmaS = glm::vec3(sigmaS);
        medium.sigmaA = glm::vec3(0.1f * sigmaS);
        medium.g = 0.0f;
        scene.medium = medium;
    }
}

}  // namespace tavs::scene
