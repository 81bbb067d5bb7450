// The five analytic scenes of the scatter-accuracy tests: each exists as engine meshes and as
// the reference integrator's analytic shapes (boxes, rectangles, room, spheres) that coincide with them.
#pragma once
#include "scatter/scatter_fixture.h"

namespace tavs::test::scatter {

enum class AccScene { SpotRoom, DirectionalFloor, CameraInShadow, LightInView, OpenRect };

inline const char* accSceneName(AccScene s) {
    switch (s) {
        case AccScene::SpotRoom: return "SpotRoom";
        case AccScene::DirectionalFloor: return "DirectionalFloor";
        case AccScene::CameraInShadow: return "CameraInShadow";
        case AccScene::LightInView: return "LightInView";
        case AccScene::OpenRect: return "OpenRect";
    }
    return "?";
}

// The closed room (6 x 4 x 6, floor at y = 0) with a spot light under the ceiling aimed down.
inline TestScene spotRoom(const std::string& name) {
    TestScene s;
    s.name = name;
    addRoom(s, {-3, 0, -3}, {3, 4, 3});
    setSpot(s, {-0.3f, 3.9f, -0.2f}, {0.1f, -1.0f, 0.05f}, 0.4f, 0.6f, 20.0f);
    setMedium(s, {0.02f, 0.03f, 0.04f}, {0.08f, 0.09f, 0.1f}, 0.2f);
    setCamera(s, {2.4f, 1.6f, 2.7f}, {-0.2f, 1.4f, -0.4f}, 1.1f);
    return s;
}

inline TestScene accScene(AccScene which) {
    TestScene s;
    switch (which) {
        case AccScene::SpotRoom:
            s = spotRoom(accSceneName(which));
            addBox(s, {-0.6f, 2.2f, -0.5f}, {0.2f, 2.6f, 0.3f});
            // 96 x 192 facets: the mesh silhouette is within R (1 - cos(pi/192)) / 2 = 2.3e-5 R of the
            // reference sphere, far below a shadow-map texel (~6e-3 at that distance).
            addSphere(s, {0.6f, 1.3f, 0.5f}, 0.3f, 96, 192);
            break;
        case AccScene::DirectionalFloor:
            // The camera sees only the floor, so every ray lies inside the scene's bounding sphere and
            // thus inside the directional light's shadow box (the GPU clips to it, the reference does not).
            s.name = accSceneName(which);
            addFloor(s, -8, 8, -8, 8, 0);
            addBox(s, {-0.6f, 0.8f, -0.6f}, {0.6f, 1.6f, 0.6f});
            setDirectional(s, {0.3f, -1.0f, 0.2f}, 2.0f);
            setMedium(s, {0.02f, 0.02f, 0.02f}, {0.05f, 0.06f, 0.07f}, 0.3f);
            setCamera(s, {0.0f, 4.0f, 3.0f}, {0.0f, 0.0f, 0.0f}, 0.9f);
            break;
        case AccScene::CameraInShadow:
            // The camera sits below the box, inside its shadow volume (the CPU counts 1 volume).
            s = spotRoom(accSceneName(which));
            s.engine.lights[0].position = {0.0f, 3.9f, 0.0f};
            s.engine.lights[0].direction = {0.0f, -1.0f, 0.0f};
            addBox(s, {-0.5f, 2.6f, -0.5f}, {0.5f, 3.0f, 0.5f});
            setCamera(s, {0.1f, 1.5f, 0.15f}, {2.5f, 0.9f, -1.5f}, 1.1f);
            break;
        case AccScene::LightInView:
            // Looking up the cone at the light: the 1/d^2 peak and the forward-scattering HG peak on screen.
            s = spotRoom(accSceneName(which));
            s.engine.lights[0].position = {0.0f, 3.8f, 0.0f};
            s.engine.lights[0].direction = {0.0f, -1.0f, 0.0f};
            addBox(s, {0.25f, 2.6f, 0.1f}, {0.65f, 2.9f, 0.5f});
            setCamera(s, {0.6f, 0.7f, 0.9f}, {0.0f, 3.8f, 0.0f}, 1.0f);
            break;
        case AccScene::OpenRect:
            // A single rectangle (open mesh: its boundary edges are silhouettes from both sides).
            s = spotRoom(accSceneName(which));
            addFloor(s, -0.7f, 0.3f, -0.6f, 0.4f, 2.5f);
            s.ref.rects.back().twoSided = true;
            break;
    }
    finishScene(s.engine);
    return s;
}

}  // namespace tavs::test::scatter
