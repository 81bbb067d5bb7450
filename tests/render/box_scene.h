// The analytic test scene of the render tests: a floor, a back wall and a box floating above the
// floor (all axis-aligned, so analytic_surface.h can trace them), a spot, point or directional light, an
// absorbing and scattering medium with different coefficients per channel, and a camera whose upper
// rows see nothing (misses). Returned with its boxes for the CPU reference.
#pragma once
#include <vector>

#include "render/analytic_surface.h"
#include "support/scene_builder.h"

namespace tavs::test {

struct Built {
    scene::Scene scene;
    std::vector<analytic::Box> boxes;
};

inline Built buildScene(scene::LightType lightType, float lightIntensity = -1.0f) {
    Built b;
    auto add = [&](scene::Mesh m, glm::vec3 lo, glm::vec3 hi) {
        b.boxes.push_back({glm::dvec3(lo), glm::dvec3(hi), glm::dvec3(glm::vec3(m.baseColor))});
        addMesh(b.scene, std::move(m));
    };
    const glm::vec3 floorColor(0.7f, 0.6f, 0.5f), wallColor(0.5f, 0.55f, 0.8f), boxColor(0.4f, 0.7f, 0.3f);
    add(floorMesh("floor", -6, 6, -4, 4, 0, floorColor), {-6, 0, -4}, {6, 0, 4});
    add(wallMesh("wall", -6, 6, 0, 3, -4, wallColor), {-6, 0, -4}, {6, 3, -4});
    add(boxMesh("box", {-0.7f, 1.0f, -0.7f}, {0.7f, 1.6f, 0.7f}, boxColor), {-0.7f, 1.0f, -0.7f}, {0.7f, 1.6f, 0.7f});

    auto& s = b.scene;
    s.camera.cameraToWorld = lookAtCameraToWorld({0.5f, 3.5f, 8.0f}, {0.0f, 0.5f, -1.0f});
    s.camera.yfov = 0.9f;
    s.camera.znear = 0.1f;
    s.camera.zfar = 40.0f;
    s.lights[0].type = lightType;
    if (lightType == scene::LightType::Point) {
        s.lights[0].position = {1.0f, 5.0f, 1.5f};  // where the spot light is, shining everywhere
        s.lights[0].intensity = 40.0f;
        s.lights[0].range = 9.0f;  // the window falls across the floor and the wall
    } else if (lightType == scene::LightType::Spot) {
        s.lights[0].position = {1.0f, 5.0f, 1.5f};
        s.lights[0].direction = glm::normalize(glm::vec3(-1.0f, -5.0f, -1.5f));
        s.lights[0].innerConeAngle = 0.35f;
        s.lights[0].outerConeAngle = 0.6f;
        s.lights[0].intensity = 40.0f;
    } else {
        s.lights[0].direction = glm::normalize(glm::vec3(0.4f, -1.0f, -0.3f));
        s.lights[0].intensity = 2.5f;
    }
    s.lights[0].color = {1.0f, 0.9f, 0.8f};
    s.medium.sigmaA = {0.01f, 0.02f, 0.03f};
    s.medium.sigmaS = {0.04f, 0.05f, 0.06f};
    if (lightIntensity >= 0.0f) s.lights[0].intensity = lightIntensity;
    finishScene(s);
    return b;
}

}  // namespace tavs::test
