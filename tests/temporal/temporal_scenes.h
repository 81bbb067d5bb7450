// Animated scenes for the temporal method's tests and benchmarks: a closed room lit by a spot light
// from above, static furniture, and one or more moving objects whose motion is a glTF-style animation.
#pragma once
#include <string>
#include <vector>

#include <glm/gtc/quaternion.hpp>

#include "scene/animation.h"
#include "support/scene_builder.h"

namespace tavs::test {

// A closed room [lo, hi] seen from inside (faces and normals point inward).
inline scene::Mesh roomMesh(glm::vec3 lo, glm::vec3 hi) {
    scene::Mesh m = boxMesh("room", lo, hi, {0.75f, 0.75f, 0.72f});
    for (size_t t = 0; t + 2 < m.indices.size(); t += 3) std::swap(m.indices[t + 1], m.indices[t + 2]);
    for (auto& n : m.normals) n = -n;
    m.adjacency.clear();
    scene::buildAdjacency(m);
    return m;
}

// A UV sphere (closed, welded by buildAdjacency), centred at the origin.
inline scene::Mesh sphereMesh(const std::string& name, float radius, int rings, int segments) {
    scene::Mesh m = emptyMesh(name, {0.6f, 0.5f, 0.4f});
    for (int r = 0; r <= rings; ++r) {
        float th = 3.14159265f * float(r) / float(rings);
        for (int s = 0; s <= segments; ++s) {
            // The seam (s = segments) and the poles repeat the very same positions, so the mesh welds closed.
            float ph = 2.0f * 3.14159265f * float(s % segments) / float(segments);
            float st = (r == 0 || r == rings) ? 0.0f : std::sin(th), ct = r == 0       ? 1.0f
                                                                          : r == rings ? -1.0f
                                                                                       : std::cos(th);
            glm::vec3 n(st * std::cos(ph), ct, st * std::sin(ph));
            m.positions.push_back(radius * n);
            m.normals.push_back(n);
        }
    }
    for (int r = 0; r < rings; ++r)
        for (int s = 0; s < segments; ++s) {
            uint32_t a = uint32_t(r * (segments + 1) + s), b = a + uint32_t(segments + 1);
            m.indices.insert(m.indices.end(), {a, a + 1, b, a + 1, b + 1, b});
        }
    scene::buildAdjacency(m);
    return m;
}

enum class Motion {
    Translation,
    Rotation,
    Scaling,
    Fast,
    Several,
    Open,
    EnterLeaveLight,
    HighPoly,
    HullProxy,
    MaskedGrille,
    BigOccluder,
    HighPolySheet
};
inline const char* motionName(Motion m) {
    switch (m) {
        case Motion::Translation: return "Translation";
        case Motion::Rotation: return "Rotation";
        case Motion::Scaling: return "Scaling";
        case Motion::Fast: return "Fast";
        case Motion::Several: return "Several";
        case Motion::Open: return "OpenMesh";
        case Motion::EnterLeaveLight: return "EnterLeaveLight";
        case Motion::HighPoly: return "HighPoly";
        case Motion::HullProxy: return "HullProxy";
        case Motion::MaskedGrille: return "MaskedGrille";
        case Motion::BigOccluder: return "BigOccluder";
        case Motion::HighPolySheet: return "HighPolySheet";
    }
    return "?";
}

// A box whose faces are n x n grids of quads (12 n^2 triangles), outward winding, on an exact lattice so
// the faces' shared edges weld (a closed mesh).
inline void appendGridBox(scene::Mesh& m, glm::vec3 lo, glm::vec3 hi, int n) {
    auto coord = [&](int axis, int k) { return lo[axis] + (hi[axis] - lo[axis]) * float(k) / float(n); };
    for (int a = 0; a < 3; ++a)
        for (int side = 0; side < 2; ++side) {
            int b = (a + 1) % 3, c = (a + 2) % 3;  // e_b x e_c = e_a: counter-clockwise seen from +a
            if (side == 0) std::swap(b, c);        // the -a face
            glm::vec3 normal(0.0f);
            normal[a] = side ? 1.0f : -1.0f;
            auto P = [&](int u, int v) {
                glm::vec3 p;
                p[a] = coord(a, side ? n : 0);
                p[b] = coord(b, u);
                p[c] = coord(c, v);
                return p;
            };
            for (int i = 0; i < n; ++i)
                for (int j = 0; j < n; ++j) appendQuad(m, P(i, j), P(i + 1, j), P(i + 1, j + 1), P(i, j + 1), normal);
        }
}

// Three finely gridded bars crossing at the origin (3 x 1200 triangles): concave, with a convex hull of
// a few dozen triangles, so the motion mask draws the hull (GpuScene::kMaskHullTriangles).
inline scene::Mesh crossMesh(float half, float thick, int n) {
    scene::Mesh m = emptyMesh("cross", {0.6f, 0.5f, 0.3f});
    appendGridBox(m, {-half, -thick, -thick}, {half, thick, thick}, n);
    appendGridBox(m, {-thick, -half, -thick}, {thick, half, thick}, n);
    appendGridBox(m, {-thick, -thick, -half}, {thick, thick, half}, n);
    scene::buildAdjacency(m);
    return m;
}

// Adds `mesh` under a node with TRS `rest` and returns the node index.
inline uint32_t addMovingMesh(scene::Scene& s, scene::Mesh mesh, glm::vec3 at) {
    addMesh(s, std::move(mesh));
    uint32_t node = uint32_t(s.nodes.size() - 1);
    s.nodes[node].trs.translation = at;
    return node;
}

inline scene::Channel channel(uint32_t node, scene::Path path, std::vector<float> times,
                              std::vector<glm::vec4> values) {
    scene::Channel c;
    c.node = node;
    c.path = path;
    c.interpolation = scene::Interpolation::Linear;
    c.times = std::move(times);
    c.values = std::move(values);
    return c;
}

inline glm::vec4 quatXYZW(float angle, glm::vec3 axis) {
    glm::quat q = glm::angleAxis(angle, glm::normalize(axis));
    return {q.x, q.y, q.z, q.w};
}

// The room (6 x 4 x 6, floor at y = 0), a spot light under the ceiling aimed down, a static box, and
// the moving object(s) for `motion`, animated over 2 s.
inline scene::Scene temporalScene(Motion motion) {
    scene::Scene s;
    addMesh(s, roomMesh({-3, 0, -3}, {3, 4, 3}));
    addMesh(s, boxMesh("pedestal", {0.6f, 0.0f, -0.9f}, {1.4f, 0.9f, -0.1f}, {0.5f, 0.6f, 0.7f}));
    scene::Animation anim;
    anim.name = motionName(motion);
    const std::vector<float> t3 = {0.0f, 1.0f, 2.0f};
    auto addBox = [&](glm::vec3 at, float half) {
        return addMovingMesh(s, boxMesh("mover", glm::vec3(-half), glm::vec3(half), {0.7f, 0.4f, 0.3f}), at);
    };
    switch (motion) {
        case Motion::BigOccluder: {
            // A big box near the light, drifting: its shadow fills most of the cone (the paper's hard case).
            // On the far side of the light from the camera, so the camera's ray to the light stays clear of it.
            uint32_t n = addBox({-0.6f, 2.9f, -0.5f}, 0.35f);
            anim.channels.push_back(
                channel(n, scene::Path::Translation, t3,
                        {{-0.6f, 2.9f, -0.5f, 0}, {-0.3f, 2.9f, -0.7f, 0}, {-0.6f, 2.9f, -0.5f, 0}}));
            break;
        }
        case Motion::Translation: {
            uint32_t n = addBox({-0.8f, 2.2f, 0.0f}, 0.3f);
            anim.channels.push_back(channel(n, scene::Path::Translation, t3,
                                            {{-0.8f, 2.2f, 0, 0}, {0.6f, 2.0f, 0.4f, 0}, {-0.8f, 2.2f, 0, 0}}));
            break;
        }
        case Motion::Rotation: {
            uint32_t n =
                addMovingMesh(s, boxMesh("slab", {-0.7f, -0.05f, -0.2f}, {0.7f, 0.05f, 0.2f}, {0.7f, 0.4f, 0.3f}),
                              {0.0f, 2.3f, 0.0f});
            anim.channels.push_back(channel(
                n, scene::Path::Rotation, {0.0f, 0.5f, 1.0f, 1.5f, 2.0f},
                {quatXYZW(0.0f, {0.3f, 1, 0.2f}), quatXYZW(1.5f, {0.3f, 1, 0.2f}), quatXYZW(3.0f, {0.3f, 1, 0.2f}),
                 quatXYZW(4.5f, {0.3f, 1, 0.2f}), quatXYZW(6.0f, {0.3f, 1, 0.2f})}));
            break;
        }
        case Motion::Scaling: {
            uint32_t n = addMovingMesh(s, sphereMesh("ball", 0.35f, 12, 18), {-0.3f, 2.0f, 0.2f});
            anim.channels.push_back(channel(n, scene::Path::Scale, t3,
                                            {{0.4f, 0.4f, 0.4f, 0}, {1.6f, 1.0f, 1.3f, 0}, {0.4f, 0.4f, 0.4f, 0}}));
            break;
        }
        case Motion::Fast: {
            // Crosses most of the light's cone every few frames (at 30 fps, ~0.3 units a frame).
            uint32_t n = addBox({-1.5f, 2.4f, 0.0f}, 0.25f);
            anim.channels.push_back(channel(
                n, scene::Path::Translation, {0.0f, 0.3f, 0.6f, 2.0f},
                {{-1.5f, 2.4f, -0.5f, 0}, {1.5f, 2.0f, 0.5f, 0}, {-1.2f, 2.6f, 0.6f, 0}, {-1.5f, 2.4f, -0.5f, 0}}));
            break;
        }
        case Motion::Several: {
            uint32_t a = addBox({-0.8f, 2.2f, 0.3f}, 0.15f);
            uint32_t b = addMovingMesh(s, sphereMesh("ball", 0.18f, 10, 16), {0.8f, 1.6f, -0.4f});
            uint32_t c =
                addMovingMesh(s, boxMesh("bar", {-0.4f, -0.03f, -0.03f}, {0.4f, 0.03f, 0.03f}, {0.3f, 0.3f, 0.3f}),
                              {0.0f, 2.8f, 0.0f});
            anim.channels.push_back(channel(a, scene::Path::Translation, t3,
                                            {{-0.8f, 2.2f, 0.3f, 0}, {0.2f, 2.4f, -0.3f, 0}, {-0.8f, 2.2f, 0.3f, 0}}));
            anim.channels.push_back(channel(b, scene::Path::Translation, t3,
                                            {{0.8f, 1.6f, -0.4f, 0}, {-0.2f, 1.2f, 0.5f, 0}, {0.8f, 1.6f, -0.4f, 0}}));
            anim.channels.push_back(
                channel(c, scene::Path::Rotation, t3,
                        {quatXYZW(0.0f, {0, 1, 0}), quatXYZW(3.0f, {0, 1, 0}), quatXYZW(6.0f, {0, 1, 0})}));
            break;
        }
        case Motion::Open: {
            // A single plane (open mesh) tilting under the light.
            scene::Mesh plane = floorMesh("plane", -0.5f, 0.5f, -0.4f, 0.4f, 0.0f, {0.6f, 0.6f, 0.3f});
            uint32_t n = addMovingMesh(s, std::move(plane), {0.0f, 2.2f, 0.0f});
            anim.channels.push_back(
                channel(n, scene::Path::Rotation, t3,
                        {quatXYZW(0.0f, {1, 0, 0}), quatXYZW(2.0f, {1, 0.2f, 0}), quatXYZW(0.0f, {1, 0, 0})}));
            break;
        }
        case Motion::HighPolySheet: {
            // A flat grid of 20,480 triangles tilting and drifting under the light: above
            // GpuScene::kMaskProxyTriangles with no convex hull (it is flat), so the mask and the bounds
            // proxies take its bounding box.
            scene::Mesh sheet = emptyMesh("sheet", {0.5f, 0.6f, 0.4f});
            const int nx = 128, nz = 80;
            for (int i = 0; i < nx; ++i)
                for (int j = 0; j < nz; ++j) {
                    const float x0 = -0.45f + 0.9f * float(i) / nx, x1 = -0.45f + 0.9f * float(i + 1) / nx;
                    const float z0 = -0.3f + 0.6f * float(j) / nz, z1 = -0.3f + 0.6f * float(j + 1) / nz;
                    appendQuad(sheet, {x0, 0.0f, z1}, {x1, 0.0f, z1}, {x1, 0.0f, z0}, {x0, 0.0f, z0}, {0, 1, 0});
                }
            scene::buildAdjacency(sheet);
            uint32_t n = addMovingMesh(s, std::move(sheet), {-0.3f, 2.2f, 0.1f});
            anim.channels.push_back(channel(n, scene::Path::Translation, t3,
                                            {{-0.3f, 2.2f, 0.1f, 0}, {0.4f, 2.0f, -0.2f, 0}, {-0.3f, 2.2f, 0.1f, 0}}));
            anim.channels.push_back(
                channel(n, scene::Path::Rotation, t3,
                        {quatXYZW(0.0f, {1, 0, 0}), quatXYZW(0.8f, {1, 0, 0.3f}), quatXYZW(0.0f, {1, 0, 0})}));
            break;
        }
        case Motion::HighPoly: {
            // 32k triangles whose hull has as many: the mask and the bounds proxies take the lattice hull
            // over it (scene::latticeHull).
            uint32_t n = addMovingMesh(s, sphereMesh("dense", 0.3f, 100, 160), {-0.6f, 2.2f, 0.1f});
            anim.channels.push_back(channel(n, scene::Path::Translation, t3,
                                            {{-0.6f, 2.2f, 0.1f, 0}, {0.5f, 1.9f, -0.3f, 0}, {-0.6f, 2.2f, 0.1f, 0}}));
            anim.channels.push_back(
                channel(n, scene::Path::Rotation, t3,
                        {quatXYZW(0.0f, {1, 1, 0}), quatXYZW(2.5f, {1, 1, 0}), quatXYZW(5.0f, {1, 1, 0})}));
            break;
        }
        case Motion::HullProxy: {
            // Tumbling and drifting under the light: its shadow's notches are inside the hull's shadow.
            uint32_t n = addMovingMesh(s, crossMesh(0.35f, 0.06f, 10), {-0.5f, 2.2f, 0.1f});
            anim.channels.push_back(channel(n, scene::Path::Translation, t3,
                                            {{-0.5f, 2.2f, 0.1f, 0}, {0.5f, 2.0f, -0.2f, 0}, {-0.5f, 2.2f, 0.1f, 0}}));
            anim.channels.push_back(
                channel(n, scene::Path::Rotation, t3,
                        {quatXYZW(0.0f, {1, 2, 0}), quatXYZW(2.0f, {1, 2, 0}), quatXYZW(4.0f, {1, 2, 0})}));
            break;
        }
        case Motion::MaskedGrille: {
            // An alpha-masked grille (7 stripes) drifting and tilting under the light: the mask and the
            // shadow volumes take its whole quad, the shadow map's alpha test its bars.
            uint32_t n =
                addMovingMesh(s, grilleMesh(s, "grille", -0.6f, 0.6f, -0.5f, 0.5f, 0.0f, 7), {-0.3f, 2.3f, 0.0f});
            anim.channels.push_back(channel(n, scene::Path::Translation, t3,
                                            {{-0.3f, 2.3f, 0.0f, 0}, {0.4f, 2.1f, 0.2f, 0}, {-0.3f, 2.3f, 0.0f, 0}}));
            anim.channels.push_back(
                channel(n, scene::Path::Rotation, t3,
                        {quatXYZW(0.0f, {0, 0, 1}), quatXYZW(0.6f, {0.2f, 0, 1}), quatXYZW(0.0f, {0, 0, 1})}));
            break;
        }
        case Motion::EnterLeaveLight: {
            // Moves from outside the spot cone into it and out again.
            uint32_t n = addBox({-2.6f, 2.5f, 0.0f}, 0.25f);
            anim.channels.push_back(channel(n, scene::Path::Translation, t3,
                                            {{-2.6f, 2.5f, 2.2f, 0}, {0.0f, 2.3f, 0.0f, 0}, {-2.6f, 2.5f, 2.2f, 0}}));
            break;
        }
    }
    for (const auto& c : anim.channels) anim.duration = std::max(anim.duration, c.times.back());
    s.animations.push_back(anim);
    scene::updateMotionFlags(s);
    s.camera.cameraToWorld = lookAtCameraToWorld({2.4f, 1.6f, 2.7f}, {-0.2f, 1.4f, -0.4f});
    s.camera.yfov = 1.1f;
    s.camera.znear = 0.05f;
    s.camera.zfar = 30.0f;
    s.lights[0].type = scene::LightType::Spot;
    s.lights[0].position = {-0.3f, 3.9f, -0.2f};
    s.lights[0].direction = glm::normalize(glm::vec3(0.1f, -1.0f, 0.05f));
    s.lights[0].color = {1.0f, 0.95f, 0.85f};
    s.lights[0].intensity = 20.0f;
    s.lights[0].innerConeAngle = 0.4f;
    s.lights[0].outerConeAngle = 0.6f;
    s.medium.sigmaA = glm::vec3(0.02f);
    s.medium.sigmaS = glm::vec3(0.08f);
    s.medium.g = 0.2f;
    finishScene(s);
    return s;
}

// The Translation scene under three lights: its spot, a point light and a second spot from the side.
inline scene::Scene threeLightScene() {
    scene::Scene s = temporalScene(Motion::Translation);
    scene::Light point;
    point.type = scene::LightType::Point;
    point.position = {1.2f, 3.0f, 0.9f};
    point.color = {0.7f, 0.85f, 1.0f};
    point.intensity = 8.0f;
    scene::Light spot = s.lights[0];
    spot.position = {1.5f, 3.8f, -1.2f};
    spot.direction = glm::normalize(glm::vec3(-0.4f, -1.0f, 0.3f));
    spot.color = {1.0f, 0.7f, 0.5f};
    s.lights.push_back(point);
    s.lights.push_back(spot);
    return s;
}

}  // namespace tavs::test
