#include "tools/bench/scenes.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include <optional>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include "core/error.h"
#include "scene/adjacency.h"
#include "scene/animation.h"
#include "scene/defaults.h"
#include "scene/gltf_loader.h"

namespace tavs::bench {
namespace {

constexpr float kPi = 3.14159265358979f;

void appendQuad(scene::Mesh& m, glm::vec3 a, glm::vec3 b, glm::vec3 c, glm::vec3 d, glm::vec3 n) {
    const auto base = uint32_t(m.positions.size());
    for (glm::vec3 p : {a, b, c, d}) {
        m.positions.push_back(p);
        m.normals.push_back(n);
    }
    for (uint32_t i : {0u, 1u, 2u, 0u, 2u, 3u}) m.indices.push_back(base + i);
}

// Closed box [lo, hi] (flat faces, outward normals), transformed by `xf` and appended to `m`.
void appendBox(scene::Mesh& m, glm::vec3 lo, glm::vec3 hi, const glm::mat4& xf = glm::mat4(1.0f)) {
    scene::Mesh b;
    const float x0 = lo.x, y0 = lo.y, z0 = lo.z, x1 = hi.x, y1 = hi.y, z1 = hi.z;
    appendQuad(b, {x1, y0, z1}, {x1, y0, z0}, {x1, y1, z0}, {x1, y1, z1}, {1, 0, 0});
    appendQuad(b, {x0, y0, z0}, {x0, y0, z1}, {x0, y1, z1}, {x0, y1, z0}, {-1, 0, 0});
    appendQuad(b, {x0, y1, z1}, {x1, y1, z1}, {x1, y1, z0}, {x0, y1, z0}, {0, 1, 0});
    appendQuad(b, {x0, y0, z0}, {x1, y0, z0}, {x1, y0, z1}, {x0, y0, z1}, {0, -1, 0});
    appendQuad(b, {x0, y0, z1}, {x1, y0, z1}, {x1, y1, z1}, {x0, y1, z1}, {0, 0, 1});
    appendQuad(b, {x1, y0, z0}, {x0, y0, z0}, {x0, y1, z0}, {x1, y1, z0}, {0, 0, -1});
    const auto base = uint32_t(m.positions.size());
    const glm::mat3 nxf = glm::transpose(glm::inverse(glm::mat3(xf)));
    for (size_t i = 0; i < b.positions.size(); ++i) {
        m.positions.push_back(glm::vec3(xf * glm::vec4(b.positions[i], 1.0f)));
        m.normals.push_back(glm::normalize(nxf * b.normals[i]));
    }
    for (uint32_t i : b.indices) m.indices.push_back(base + i);
}

// A closed UV sphere of `radius` (rings x segments quads, the poles shared), outward normals.
scene::Mesh uvSphere(float radius, int rings, int segments) {
    scene::Mesh m;
    m.positions.push_back({0, radius, 0});
    m.normals.push_back({0, 1, 0});
    for (int r = 1; r < rings; ++r) {
        const float th = kPi * float(r) / float(rings);
        for (int k = 0; k < segments; ++k) {
            const float ph = 2.0f * kPi * float(k) / float(segments);
            const glm::vec3 n(std::sin(th) * std::cos(ph), std::cos(th), std::sin(th) * std::sin(ph));
            m.positions.push_back(radius * n);
            m.normals.push_back(n);
        }
    }
    m.positions.push_back({0, -radius, 0});
    m.normals.push_back({0, -1, 0});
    const auto ring = [&](int r, int k) { return uint32_t(1 + (r - 1) * segments + (k % segments)); };
    const auto bottom = uint32_t(m.positions.size() - 1);
    for (int k = 0; k < segments; ++k) {
        m.indices.insert(m.indices.end(), {0u, ring(1, k + 1), ring(1, k)});
        for (int r = 1; r + 1 < rings; ++r)
            m.indices.insert(m.indices.end(), {ring(r, k), ring(r, k + 1), ring(r + 1, k + 1), ring(r, k),
                                               ring(r + 1, k + 1), ring(r + 1, k)});
        m.indices.insert(m.indices.end(), {ring(rings - 1, k), ring(rings - 1, k + 1), bottom});
    }
    return m;
}

scene::Mesh finishMesh(scene::Mesh m, const std::string& name, glm::vec3 color) {
    m.name = name;
    m.baseColor = glm::vec4(color, 1.0f);
    scene::buildAdjacency(m);
    return m;
}

// A (p, q) torus knot: a tube of radius `tube` around the curve on a torus of radii (R, r), U segments
// along the curve and V around the tube (2 U V triangles), closed (the seam rings are shared).
scene::Mesh torusKnot(int p, int q, float R, float r, float tube, int U, int V) {
    scene::Mesh m;
    auto curve = [&](float t) {
        float cq = std::cos(float(q) * t), sq = std::sin(float(q) * t);
        return glm::vec3((R + r * cq) * std::cos(float(p) * t), r * sq, (R + r * cq) * std::sin(float(p) * t));
    };
    for (int u = 0; u < U; ++u) {
        const float t = 2.0f * kPi * float(u) / float(U);
        const glm::vec3 c = curve(t);
        const glm::vec3 T = glm::normalize(curve(t + 1e-3f) - curve(t - 1e-3f));
        // Frame: the offset from the torus's core circle (periodic, never parallel to T for these knots).
        glm::vec3 core(R * std::cos(float(p) * t), 0.0f, R * std::sin(float(p) * t));
        glm::vec3 N = c - core;
        N = glm::normalize(N - glm::dot(N, T) * T);
        const glm::vec3 B = glm::cross(T, N);
        for (int v = 0; v < V; ++v) {
            const float a = 2.0f * kPi * float(v) / float(V);
            const glm::vec3 n = std::cos(a) * N + std::sin(a) * B;
            m.positions.push_back(c + tube * n);
            m.normals.push_back(n);
        }
    }
    for (int u = 0; u < U; ++u)
        for (int v = 0; v < V; ++v) {
            const uint32_t a = uint32_t(u * V + v), b = uint32_t(((u + 1) % U) * V + v);
            const uint32_t a1 = uint32_t(u * V + (v + 1) % V), b1 = uint32_t(((u + 1) % U) * V + (v + 1) % V);
            m.indices.insert(m.indices.end(), {a, b, a1, a1, b, b1});
        }
    // Outward winding: flip if the first triangle's normal disagrees with the vertex normal.
    const glm::vec3 n0 = glm::cross(m.positions[m.indices[1]] - m.positions[m.indices[0]],
                                    m.positions[m.indices[2]] - m.positions[m.indices[0]]);
    if (glm::dot(n0, m.normals[m.indices[0]]) < 0.0f)
        for (size_t i = 0; i + 2 < m.indices.size(); i += 3) std::swap(m.indices[i + 1], m.indices[i + 2]);
    return m;
}

uint32_t addNode(scene::Scene& s, const std::string& name, int parent, const scene::Trs& trs,
                 std::vector<uint32_t> meshes = {}) {
    scene::Node n;
    n.name = name;
    n.parent = parent;
    n.trs = trs;
    n.meshes = std::move(meshes);
    const auto index = uint32_t(s.nodes.size());
    if (parent < 0)
        s.roots.push_back(index);
    else
        s.nodes[size_t(parent)].children.push_back(index);
    s.nodes.push_back(std::move(n));
    return index;
}

uint32_t addMeshTo(scene::Scene& s, scene::Mesh m) {
    s.meshes.push_back(std::move(m));
    return uint32_t(s.meshes.size() - 1);
}

scene::Trs at(glm::vec3 t) {
    scene::Trs r;
    r.translation = t;
    return r;
}

glm::vec4 quat(float angle, glm::vec3 axis) {
    const glm::quat q = glm::angleAxis(angle, glm::normalize(axis));
    return {q.x, q.y, q.z, q.w};
}

scene::Channel channel(uint32_t node, scene::Path path, std::vector<float> times, std::vector<glm::vec4> values) {
    scene::Channel c;
    c.node = node;
    c.path = path;
    c.interpolation = scene::Interpolation::Linear;
    c.times = std::move(times);
    c.values = std::move(values);
    return c;
}

// A full turn about `axis` every `period` seconds (keys every quarter turn; `turns` turns in all).
scene::Channel spin(uint32_t node, glm::vec3 axis, float period, int turns = 1) {
    std::vector<float> t;
    std::vector<glm::vec4> v;
    for (int k = 0; k <= 4 * turns; ++k) {
        t.push_back(period * float(k) / 4.0f);
        v.push_back(quat(0.5f * kPi * float(k), axis));
    }
    return channel(node, scene::Path::Rotation, t, v);
}

// Swings about `axis` between -amp and +amp, period `period`, for `duration` seconds; `phase` 0 or 1/2.
scene::Channel swing(uint32_t node, glm::vec3 axis, float amp, float period, float duration, float phase) {
    std::vector<float> t;
    std::vector<glm::vec4> v;
    const int keys = int(std::lround(duration / period * 8.0f));
    for (int k = 0; k <= keys; ++k) {
        const float time = period * float(k) / 8.0f;
        t.push_back(time);
        v.push_back(quat(amp * std::sin(2.0f * kPi * (time / period + phase)), axis));
    }
    return channel(node, scene::Path::Rotation, t, v);
}

// Room, light, camera and medium of the bundled scene; returns the Bunny mesh (or throws).
scene::Mesh loadRoom(const std::string& file, scene::Scene& out) {
    scene::Scene src = scene::loadScene(file);
    scene::applyDefaults(src);
    const auto world = src.worldTransforms(0.0);
    std::optional<scene::Mesh> bunny;
    bool room = false;
    for (size_t i = 0; i < src.nodes.size(); ++i) {
        const auto& n = src.nodes[i];
        if (n.name == "Room") {
            room = true;
            for (uint32_t mi : n.meshes) {
                uint32_t m = addMeshTo(out, src.meshes[mi]);
                uint32_t ni = addNode(out, "Room", -1, {}, {m});
                out.nodes[ni].hasMatrix = true;
                out.nodes[ni].matrix = world[i];
            }
        } else if (n.name == "Bunny" && !n.meshes.empty()) {
            bunny = src.meshes[n.meshes[0]];
            if (world[i] != glm::mat4(1.0f)) {  // bake (the bundled file already has it baked)
                for (auto& p : bunny->positions) p = glm::vec3(world[i] * glm::vec4(p, 1.0f));
                const glm::mat3 nx = glm::transpose(glm::inverse(glm::mat3(world[i])));
                for (auto& nn : bunny->normals) nn = glm::normalize(nx * nn);
                scene::buildAdjacency(*bunny);
            }
        }
    }
    if (!room || !bunny) throwBadInput(file + ": expected nodes 'Room' and 'Bunny' (the bundled default scene)");
    // Placed as at t = 0: their nodes are the source file's, not this scene's.
    out.camera = src.cameraAt(world);
    out.lights = {src.lightAt(world)};
    out.camera.node = out.lights[0].node = -1;
    out.medium = src.medium;
    out.camera.fromFile = out.lights[0].fromFile = out.medium.fromFile = true;
    return *bunny;
}

// A point on the spot light's axis, `d` metres from the light.
glm::vec3 onAxis(const scene::Scene& s, float d) {
    return s.lights[0].position + d * glm::normalize(s.lights[0].direction);
}

size_t triangles(const scene::Scene& s) {
    size_t n = 0;
    for (const auto& it : scene::drawItems(s))
        if (it.moving) n += s.meshes[it.mesh].indices.size() / 3;
    return n;
}

}  // namespace

std::vector<std::string> knownSceneNames() {
    return {"bunny",
            "knot",
            "fan",
            "walker",
            "ball",
            "bigball",
            "default",
            "knotball",
            "slab:<half-width>",
            "<scene>+lights<N>",
            "<scene>+dolly"};
}

namespace {

// The ball of `ball` and `knotball`: 0.15 m, 0.35 m above the lit floor, moving 0.6 m across the beam and back
// in 4 s.
void addLowBall(scene::Scene& s, scene::Animation& anim) {
    const scene::Light& l = s.lights.at(0);
    const glm::vec3 floor = l.position + l.direction * (l.position.y / std::max(-l.direction.y, 0.1f));
    const glm::vec3 c = floor + glm::vec3(-0.3f, 0.35f, 0.0f);
    uint32_t m = addMeshTo(s, finishMesh(uvSphere(0.15f, 12, 20), "ball", {0.6f, 0.6f, 0.6f}));
    uint32_t n = addNode(s, "Ball", -1, at(c), {m});
    anim.channels.push_back(channel(n, scene::Path::Translation, {0.0f, 2.0f, 4.0f},
                                    {glm::vec4(c, 0), glm::vec4(c + glm::vec3(0.6f, 0, 0), 0), glm::vec4(c, 0)}));
}

// `+lights<N>`: N spot lights in all, the room's own and N - 1 copies of it moved sideways in a row
// (0.5 m apart, aimed at the same point of the floor), so every light sees the mover.
void addLightCopies(scene::Scene& s, int n) {
    const scene::Light base = s.lights.at(0);
    const glm::vec3 target = base.position + base.direction * (base.position.y / std::max(-base.direction.y, 0.1f));
    for (int k = 1; k < n; ++k) {
        scene::Light l = base;
        const float side = 0.5f * float((k + 1) / 2) * (k % 2 ? 1.0f : -1.0f);
        l.position += glm::vec3(side, 0.0f, 0.25f * side);
        l.direction = glm::normalize(target - l.position);
        s.lights.push_back(l);
    }
}

// `+dolly`: the camera slides 0.6 m sideways and back every 4 s, so nothing of one frame is the next's.
void addCameraDolly(scene::Scene& s, scene::Animation& anim) {
    const glm::mat4 m = s.camera.cameraToWorld;
    const glm::vec3 p(m[3]);
    const glm::vec3 side = glm::normalize(glm::vec3(m[0]));
    scene::Trs trs = at(p);
    trs.rotation = glm::quat_cast(glm::mat3(m));
    const uint32_t n = addNode(s, "Camera", -1, trs);
    s.camera.node = int(n);
    anim.channels.push_back(channel(n, scene::Path::Translation, {0.0f, 2.0f, 4.0f},
                                    {glm::vec4(p, 0), glm::vec4(p + 0.6f * side, 0), glm::vec4(p, 0)}));
}

}  // namespace

BenchScene makeBenchScene(const std::string& fullName, const std::string& roomFile) {
    // Modifiers after the scene's name: +lights<N> (N spot lights), +dolly (a moving camera).
    std::string name = fullName;
    int lights = 1;
    bool dolly = false;
    for (size_t plus = name.rfind('+'); plus != std::string::npos; plus = name.rfind('+')) {
        const std::string mod = name.substr(plus + 1);
        name.resize(plus);
        if (mod == "dolly") {
            dolly = true;
        } else if (mod.rfind("lights", 0) == 0 && mod.size() > 6 &&
                   mod.find_first_not_of("0123456789", 6) == std::string::npos) {
            lights = std::atoi(mod.c_str() + 6);
            if (lights < 1 || lights > int(scene::kMaxLights))
                throwBadInput("--scenes: " + fullName + ": +lights<N> needs N in 1.." +
                              std::to_string(scene::kMaxLights));
        } else {
            throwBadInput("--scenes: " + fullName + ": unknown modifier '+" + mod + "' (known: +lights<N>, +dolly)");
        }
    }
    if (name == "default" && (lights != 1 || dolly))
        throwBadInput("--scenes: " + fullName + ": the default scene takes no modifiers");
    BenchScene b;
    b.name = fullName;
    scene::Scene& s = b.scene;
    if (name == "default") {
        // The bundled scene as it is: a STATIC bunny (its shadow is marched by hybrid every frame and
        // reused by temporal) and the small torus orbiting through the beam.
        b.description =
            "the bundled default_scene.glb as is: static bunny, torus (2,304 triangles) orbiting in the beam";
        s = scene::loadScene(roomFile);
        scene::applyDefaults(s);
        b.moverTriangles = triangles(s);
        return b;
    }
    scene::Mesh bunny = loadRoom(roomFile, s);
    scene::Animation anim;
    anim.name = name;
    const glm::vec3 Y(0, 1, 0);
    if (name == "bunny") {
        // The Stanford bunny turning on the spot (a turn in 4 s) and sliding across the lit floor.
        b.description = "Stanford bunny turning (90 deg/s) and sliding (0.4 m/s) through the light";
        uint32_t m = addMeshTo(s, std::move(bunny));
        uint32_t n = addNode(s, "Bunny", -1, at({-0.4f, 0.0f, 0.0f}), {m});
        anim.channels.push_back(channel(n, scene::Path::Translation, {0.0f, 2.0f, 4.0f},
                                        {{-0.4f, 0, 0, 0}, {0.4f, 0, 0.3f, 0}, {-0.4f, 0, 0, 0}}));
        anim.channels.push_back(spin(n, Y, 4.0f));
    } else if (name == "knot") {
        // High polygon count: a (2,3) torus knot, 2048 x 96 segments (393,216 triangles), tumbling in the beam.
        b.description = "(2,3) torus knot, 393k triangles, tumbling (90 deg/s) and bobbing in the beam";
        uint32_t m =
            addMeshTo(s, finishMesh(torusKnot(2, 3, 0.3f, 0.12f, 0.045f, 2048, 96), "knot", {0.55f, 0.45f, 0.35f}));
        const glm::vec3 c = onAxis(s, 2.3f);
        uint32_t n = addNode(s, "Knot", -1, at(c), {m});
        anim.channels.push_back(
            channel(n, scene::Path::Translation, {0.0f, 2.0f, 4.0f},
                    {glm::vec4(c, 0), glm::vec4(c + glm::vec3(0.25f, -0.15f, 0.1f), 0), glm::vec4(c, 0)}));
        anim.channels.push_back(spin(n, {0.4f, 1.0f, 0.25f}, 4.0f));
    } else if (name == "fan") {
        // Thin parts sweeping the whole cone: a four-blade ceiling fan (pitched blades) at half a turn a second.
        b.description = "4-blade fan (thin pitched blades, 0.75 m) at 180 deg/s across the beam";
        scene::Mesh fan;
        appendBox(fan, {-0.08f, -0.04f, -0.08f}, {0.08f, 0.04f, 0.08f});
        for (int k = 0; k < 4; ++k) {
            glm::mat4 xf = glm::rotate(glm::mat4(1.0f), 0.5f * kPi * float(k), Y);
            xf = glm::rotate(xf, 0.3f, glm::vec3(1, 0, 0));  // pitch about the blade's long axis
            appendBox(fan, {0.08f, -0.01f, -0.07f}, {0.75f, 0.01f, 0.07f}, xf);
        }
        uint32_t m = addMeshTo(s, finishMesh(std::move(fan), "fan", {0.4f, 0.35f, 0.3f}));
        uint32_t n = addNode(s, "Fan", -1, at(onAxis(s, 1.8f)), {m});
        anim.channels.push_back(spin(n, Y, 2.0f, 2));
    } else if (name == "walker") {
        // Several parts: a figure of boxes walking across the lit floor (1.2 m/s), arms and legs swinging.
        b.description = "figure of 6 boxes walking (1.2 m/s) across the beam, limbs swinging +-0.5 rad at 1 Hz";
        const glm::vec3 col(0.6f, 0.45f, 0.35f);
        auto box = [&](glm::vec3 lo, glm::vec3 hi) {
            scene::Mesh mm;
            appendBox(mm, lo, hi);
            return addMeshTo(s, finishMesh(std::move(mm), "part", col));
        };
        const float z = 0.4f, x0 = -1.2f;
        uint32_t root = addNode(s, "Walker", -1, at({x0, 0.0f, z}));
        addNode(s, "Torso", int(root), at({0, 0.75f, 0}), {box({-0.1f, 0.0f, -0.18f}, {0.1f, 0.6f, 0.18f})});
        addNode(s, "Head", int(root), at({0, 1.45f, 0}), {box({-0.1f, -0.1f, -0.1f}, {0.1f, 0.1f, 0.1f})});
        uint32_t legL = addNode(s, "LegL", int(root), at({0, 0.75f, -0.09f}),
                                {box({-0.06f, -0.72f, -0.06f}, {0.06f, 0.0f, 0.06f})});
        uint32_t legR =
            addNode(s, "LegR", int(root), at({0, 0.75f, 0.09f}), {box({-0.06f, -0.72f, -0.06f}, {0.06f, 0.0f, 0.06f})});
        uint32_t armL = addNode(s, "ArmL", int(root), at({0, 1.32f, -0.24f}),
                                {box({-0.045f, -0.6f, -0.045f}, {0.045f, 0.0f, 0.045f})});
        uint32_t armR = addNode(s, "ArmR", int(root), at({0, 1.32f, 0.24f}),
                                {box({-0.045f, -0.6f, -0.045f}, {0.045f, 0.0f, 0.045f})});
        const float dur = 4.0f;
        anim.channels.push_back(channel(root, scene::Path::Translation, {0.0f, 2.0f, 4.0f},
                                        {{x0, 0, z, 0}, {x0 + 2.4f, 0, z, 0}, {x0, 0, z, 0}}));
        const glm::vec3 Z(0, 0, 1);
        anim.channels.push_back(swing(legL, Z, 0.5f, 1.0f, dur, 0.0f));
        anim.channels.push_back(swing(legR, Z, 0.5f, 1.0f, dur, 0.5f));
        anim.channels.push_back(swing(armL, Z, 0.5f, 1.0f, dur, 0.5f));
        anim.channels.push_back(swing(armR, Z, 0.5f, 1.0f, dur, 0.0f));
    } else if (name == "ball") {
        // A small ball moving low in the beam (0.3 m/s, 0.35 m above the lit floor): a small mask.
        b.description = "ball (0.15 m, 440 triangles) moving 0.3 m/s low in the beam, 0.35 m above the floor";
        addLowBall(s, anim);
    } else if (name == "knotball") {
        // A high-polygon STATIC caster with a small mover: the knot of `knot` held still high in the beam,
        // the ball of `ball` moving low beside its shadow. Per frame, hybrid extracts the knot's silhouettes;
        // the temporal method keeps them (and the knot's shadow-map depth) and works on the ball.
        b.description = "static (2,3) torus knot (393k triangles) high in the beam, the 0.15 m ball moving low";
        uint32_t k =
            addMeshTo(s, finishMesh(torusKnot(2, 3, 0.3f, 0.12f, 0.045f, 2048, 96), "knot", {0.55f, 0.45f, 0.35f}));
        addNode(s, "Knot", -1, at(onAxis(s, 2.3f)), {k});
        addLowBall(s, anim);
    } else if (name == "bigball") {
        // A big ball near the light: its shadow covers much of the screen (the paper's hard case).
        b.description =
            "ball (0.35 m, 440 triangles) moving 0.2 m/s 0.9 m from the light: a shadow over 40% of the view";
        const glm::vec3 c = onAxis(s, 1.2f) + glm::vec3(0.0f, 0.0f, -0.2f);
        uint32_t m = addMeshTo(s, finishMesh(uvSphere(0.5f, 12, 20), "bigball", {0.6f, 0.6f, 0.6f}));
        uint32_t n = addNode(s, "BigBall", -1, at(c), {m});
        anim.channels.push_back(channel(n, scene::Path::Translation, {0.0f, 2.0f, 4.0f},
                                        {glm::vec4(c, 0), glm::vec4(c + glm::vec3(0.4f, 0, 0), 0), glm::vec4(c, 0)}));
    } else if (name.rfind("slab:", 0) == 0) {
        char* end = nullptr;
        const float w = std::strtof(name.c_str() + 5, &end);
        if (end == name.c_str() + 5 || *end != '\0' || !(w > 0.0f) || w > 3.0f)
            throwBadInput("--scenes: slab:<half-width> needs a half-width in (0, 3] metres, got '" + name + "'");
        b.description = "horizontal slab, half-width " + std::string(name.c_str() + 5) + " m, drifting 0.15 m/s";
        scene::Mesh slab;
        appendBox(slab, {-w, -0.02f, -w}, {w, 0.02f, w});
        uint32_t m = addMeshTo(s, finishMesh(std::move(slab), "slab", {0.5f, 0.5f, 0.5f}));
        const glm::vec3 c = onAxis(s, 1.6f);
        uint32_t n = addNode(s, "Slab", -1, at(c), {m});
        anim.channels.push_back(channel(n, scene::Path::Translation, {0.0f, 2.0f, 4.0f},
                                        {glm::vec4(c, 0), glm::vec4(c + glm::vec3(0.3f, 0, 0), 0), glm::vec4(c, 0)}));
    } else {
        throwBadInput("--scenes: unknown scene '" + name +
                      "' (known: bunny, knot, fan, walker, ball, bigball, default, knotball, slab:<half-width>)");
    }
    if (lights > 1) {
        addLightCopies(s, lights);
        b.description += ", " + std::to_string(lights) + " spot lights";
    }
    if (dolly) {
        addCameraDolly(s, anim);
        b.description += ", the camera sliding 0.6 m sideways and back every 4 s";
    }
    for (const auto& c : anim.channels) anim.duration = std::max(anim.duration, c.times.back());
    s.animations.push_back(anim);
    scene::updateMotionFlags(s);
    scene::computeBounds(s);
    b.moverTriangles = triangles(s);
    return b;
}

}  // namespace tavs::bench
