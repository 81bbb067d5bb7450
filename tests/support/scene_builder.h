// Scenes built in code for render tests: axis-aligned rectangles and boxes with flat per-face normals,
// each mesh placed by its own identity-transform root node, so world space == mesh space and a CPU
// reference can intersect the same geometry analytically. Header-only (tests/CMakeLists.txt compiles
// only gpu_test.cpp into the support library).
#pragma once
#include <string>

#include <glm/glm.hpp>

#include "scene/adjacency.h"
#include "scene/defaults.h"
#include "scene/scene.h"

namespace tavs::test {

// Appends the quad (a, b, c, d) (counter-clockwise seen from the side `normal` points to) to `m`.
inline void appendQuad(scene::Mesh& m, glm::vec3 a, glm::vec3 b, glm::vec3 c, glm::vec3 d, glm::vec3 normal) {
    const auto base = uint32_t(m.positions.size());
    for (glm::vec3 p : {a, b, c, d}) {
        m.positions.push_back(p);
        m.normals.push_back(normal);
    }
    for (uint32_t i : {0u, 1u, 2u, 0u, 2u, 3u}) m.indices.push_back(base + i);
}

// A mesh with no geometry yet, in one base colour.
inline scene::Mesh emptyMesh(const std::string& name, glm::vec3 color) {
    scene::Mesh m;
    m.name = name;
    m.baseColor = glm::vec4(color, 1.0f);
    return m;
}

// The single quad (a, b, c, d), an open mesh (see appendQuad for the winding).
inline scene::Mesh quadMesh(const std::string& name, glm::vec3 color, glm::vec3 a, glm::vec3 b, glm::vec3 c,
                            glm::vec3 d, glm::vec3 normal) {
    scene::Mesh m = emptyMesh(name, color);
    appendQuad(m, a, b, c, d, normal);
    scene::buildAdjacency(m);
    return m;
}

// Horizontal rectangle at height y, x in [x0, x1], z in [z0, z1], normal +Y.
inline scene::Mesh floorMesh(const std::string& name, float x0, float x1, float z0, float z1, float y,
                             glm::vec3 color) {
    return quadMesh(name, color, {x0, y, z1}, {x1, y, z1}, {x1, y, z0}, {x0, y, z0}, {0, 1, 0});
}

// Vertical rectangle in the plane z = z, x in [x0, x1], y in [y0, y1], normal +Z.
inline scene::Mesh wallMesh(const std::string& name, float x0, float x1, float y0, float y1, float z, glm::vec3 color) {
    return quadMesh(name, color, {x0, y0, z}, {x1, y0, z}, {x1, y1, z}, {x0, y1, z}, {0, 0, 1});
}

// Closed axis-aligned box [lo, hi], 24 vertices (flat faces), outward normals, welded by buildAdjacency.
inline scene::Mesh boxMesh(const std::string& name, glm::vec3 lo, glm::vec3 hi, glm::vec3 color) {
    scene::Mesh m = emptyMesh(name, color);
    const float x0 = lo.x, y0 = lo.y, z0 = lo.z, x1 = hi.x, y1 = hi.y, z1 = hi.z;
    appendQuad(m, {x1, y0, z1}, {x1, y0, z0}, {x1, y1, z0}, {x1, y1, z1}, {1, 0, 0});   // +X
    appendQuad(m, {x0, y0, z0}, {x0, y0, z1}, {x0, y1, z1}, {x0, y1, z0}, {-1, 0, 0});  // -X
    appendQuad(m, {x0, y1, z1}, {x1, y1, z1}, {x1, y1, z0}, {x0, y1, z0}, {0, 1, 0});   // +Y
    appendQuad(m, {x0, y0, z0}, {x1, y0, z0}, {x1, y0, z1}, {x0, y0, z1}, {0, -1, 0});  // -Y
    appendQuad(m, {x0, y0, z1}, {x1, y0, z1}, {x1, y1, z1}, {x0, y1, z1}, {0, 0, 1});   // +Z
    appendQuad(m, {x1, y0, z0}, {x0, y0, z0}, {x0, y1, z0}, {x1, y1, z0}, {0, 0, -1});  // -Z
    scene::buildAdjacency(m);
    return m;
}

// An n x 1 texture of alternately opaque (even columns) and fully transparent (odd columns) texels:
// mapped across an alpha-masked quad with nearest filtering, a grille of (n + 1) / 2 bars whose edges
// are the texel edges.
inline scene::Image stripeImage(int n) {
    scene::Image im;
    im.name = "stripes";
    im.width = uint32_t(n);
    im.height = 1;
    for (int i = 0; i < n; ++i) im.rgba.insert(im.rgba.end(), {200, 180, 150, uint8_t(i % 2 ? 0 : 255)});
    return im;
}

// The horizontal rectangle of floorMesh (x in [x0, x1], z in [z0, z1], height y) as an alpha-masked
// grille: u = (x - x0) / (x1 - x0) across stripeImage(stripes), which is added to `s`. Its bars are
// x in [x0 + 2k w, x0 + (2k + 1) w], w = (x1 - x0) / stripes.
inline scene::Mesh grilleMesh(scene::Scene& s, const std::string& name, float x0, float x1, float z0, float z1, float y,
                              int stripes) {
    scene::Mesh m = floorMesh(name, x0, x1, z0, z1, y, {1.0f, 1.0f, 1.0f});
    for (const glm::vec3& p : m.positions) m.texcoords[0].push_back({(p.x - x0) / (x1 - x0), 0.5f});
    scene::TextureRef ref;
    ref.image = uint32_t(s.images.size());
    ref.sampler.mag = ref.sampler.min = scene::Filter::Nearest;
    ref.sampler.mip = scene::MipFilter::None;
    ref.sampler.wrapS = ref.sampler.wrapT = scene::Wrap::ClampToEdge;
    m.baseColorTexture = ref;
    m.alphaMode = scene::AlphaMode::Mask;
    s.images.push_back(stripeImage(stripes));
    return m;
}

// Adds `mesh` under a new identity root node; returns the mesh index.
inline uint32_t addMesh(scene::Scene& s, scene::Mesh mesh) {
    const auto mi = uint32_t(s.meshes.size());
    s.meshes.push_back(std::move(mesh));
    scene::Node node;
    node.name = s.meshes.back().name;
    node.meshes = {mi};
    s.roots.push_back(uint32_t(s.nodes.size()));
    s.nodes.push_back(std::move(node));
    return mi;
}

// Adds an empty node with the local rest pose `trs` (a root, or a child of `parent`); returns its index.
// A camera or light is attached to it with Camera::node / Light::node.
inline uint32_t addNode(scene::Scene& s, const scene::Trs& trs, int parent = -1) {
    scene::Node n;
    n.trs = trs;
    n.parent = parent;
    const auto index = uint32_t(s.nodes.size());
    s.nodes.push_back(n);
    if (parent < 0)
        s.roots.push_back(index);
    else
        s.nodes[size_t(parent)].children.push_back(index);
    return index;
}

// The TRS of a rigid transform (a camera's cameraToWorld).
inline scene::Trs rigidTrs(const glm::mat4& m) {
    scene::Trs t;
    t.translation = glm::vec3(m[3]);
    t.rotation = glm::quat_cast(glm::mat3(m));
    return t;
}

// cameraToWorld of a camera at `eye` looking at `target` (glTF convention: looks down local -Z, +Y up).
inline glm::mat4 lookAtCameraToWorld(glm::vec3 eye, glm::vec3 target, glm::vec3 up = {0, 1, 0}) {
    const glm::vec3 back = glm::normalize(eye - target);
    const glm::vec3 right = glm::normalize(glm::cross(up, back));
    const glm::vec3 trueUp = glm::cross(back, right);
    glm::mat4 m(1.0f);
    m[0] = glm::vec4(right, 0.0f);
    m[1] = glm::vec4(trueUp, 0.0f);
    m[2] = glm::vec4(back, 0.0f);
    m[3] = glm::vec4(eye, 1.0f);
    return m;
}

// Marks camera, light and medium as given (so nothing replaces them) and computes the bounds.
inline void finishScene(scene::Scene& s) {
    s.camera.fromFile = true;
    s.lights[0].fromFile = true;
    s.medium.fromFile = true;
    scene::computeBounds(s);
}

}  // namespace tavs::test
