#include "scene/animation.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace tavs::scene {
namespace {

glm::quat toQuat(const glm::vec4& v) { return glm::normalize(glm::quat(v.w, v.x, v.y, v.z)); }
glm::vec4 fromQuat(const glm::quat& q) { return glm::vec4(q.x, q.y, q.z, q.w); }

// Value of key k; CUBICSPLINE stores (in-tangent, value, out-tangent) per key.
glm::vec4 keyValue(const Channel& ch, size_t k) {
    return ch.interpolation == Interpolation::CubicSpline ? ch.values[3 * k + 1] : ch.values[k];
}

glm::vec4 finish(const Channel& ch, const glm::vec4& v) {
    return ch.path == Path::Rotation ? fromQuat(toQuat(v)) : glm::vec4(glm::vec3(v), 0.0f);
}

// Parent-first order of all nodes; throws on a cycle (only possible in scenes built in code: the
// loader validated the graph).
std::vector<uint32_t> parentFirstOrder(const std::vector<Node>& nodes) {
    const size_t n = nodes.size();
    std::vector<uint8_t> placed(n, 0);
    std::vector<uint32_t> order, chain;
    order.reserve(n);
    for (size_t start = 0; start < n; ++start) {
        chain.clear();
        for (size_t cur = start; !placed[cur];) {
            chain.push_back(static_cast<uint32_t>(cur));
            if (chain.size() > n) throwRuntime("scene: node hierarchy contains a cycle");
            const int parent = nodes[cur].parent;
            if (parent < 0 || static_cast<size_t>(parent) >= n) break;
            cur = static_cast<size_t>(parent);
        }
        for (auto it = chain.rbegin(); it != chain.rend(); ++it) {
            if (!placed[*it]) order.push_back(*it);
            placed[*it] = 1;
        }
    }
    return order;
}

}  // namespace

glm::vec4 sampleChannel(const Channel& ch, float t) {
    const std::vector<float>& times = ch.times;
    if (times.empty()) return glm::vec4(0.0f);
    if (!(t > times.front())) return finish(ch, keyValue(ch, 0));  // also catches NaN t
    if (t >= times.back()) return finish(ch, keyValue(ch, times.size() - 1));
    // times[k] <= t < times[k + 1]
    const size_t k = static_cast<size_t>(std::upper_bound(times.begin(), times.end(), t) - times.begin()) - 1;
    const float t0 = times[k], t1 = times[k + 1];
    const float td = t1 - t0;
    const float s = (t - t0) / td;

    switch (ch.interpolation) {
        case Interpolation::Step: return finish(ch, keyValue(ch, k));
        case Interpolation::Linear:
            // A hold (two equal keys) is exactly the key: a camera, light or mesh that stops must compare
            // equal from frame to frame (the temporal method reuses its history only then), and
            // x (1 - s) + x s is not always x in float.
            if (ch.values[k] == ch.values[k + 1]) return finish(ch, ch.values[k]);
            if (ch.path == Path::Rotation) {
                glm::quat q0 = toQuat(ch.values[k]), q1 = toQuat(ch.values[k + 1]);
                if (glm::dot(q0, q1) < 0.0f) q1 = -q1;  // shortest path (appendix C, "Spherical linear")
                return fromQuat(glm::normalize(glm::slerp(q0, q1, s)));
            }
            return finish(ch, glm::mix(ch.values[k], ch.values[k + 1], s));
        case Interpolation::CubicSpline: {
            // Appendix C, cubic Hermite spline: tangents scaled by the key interval td.
            const glm::vec4 v0 = ch.values[3 * k + 1], b0 = ch.values[3 * k + 2];
            const glm::vec4 a1 = ch.values[3 * (k + 1)], v1 = ch.values[3 * (k + 1) + 1];
            const float s2 = s * s, s3 = s2 * s;
            const glm::vec4 p = (2 * s3 - 3 * s2 + 1) * v0 + td * (s3 - 2 * s2 + s) * b0 + (-2 * s3 + 3 * s2) * v1 +
                                td * (s3 - s2) * a1;
            return finish(ch, p);  // rotation: normalized after (spec)
        }
    }
    return finish(ch, keyValue(ch, k));
}

glm::mat4 trsMatrix(const Trs& trs) {
    glm::mat4 m = glm::mat4_cast(glm::normalize(trs.rotation));
    m[0] *= trs.scale.x;
    m[1] *= trs.scale.y;
    m[2] *= trs.scale.z;
    m[3] = glm::vec4(trs.translation, 1.0f);
    return m;
}

void updateMotionFlags(Scene& scene) {
    for (Node& node : scene.nodes) node.animated = node.moving = false;
    for (const Animation& anim : scene.animations)
        for (const Channel& ch : anim.channels)
            if (ch.node < scene.nodes.size() && !ch.times.empty()) scene.nodes[ch.node].animated = true;
    for (uint32_t i : parentFirstOrder(scene.nodes)) {
        Node& node = scene.nodes[i];
        const bool parentMoving = node.parent >= 0 && static_cast<size_t>(node.parent) < scene.nodes.size() &&
                                  scene.nodes[static_cast<size_t>(node.parent)].moving;
        node.moving = node.animated || parentMoving;
    }
}

std::vector<glm::mat4> Scene::worldTransforms(double t) const {
    if (!(t > 0.0)) t = 0.0;  // t < 0 (and NaN) clamp to the start
    std::vector<Trs> pose(nodes.size());
    for (size_t i = 0; i < nodes.size(); ++i) pose[i] = nodes[i].trs;

    for (const Animation& anim : animations) {
        // Each animation loops over its own duration.
        const float local = anim.duration > 0.0f ? static_cast<float>(std::fmod(t, double(anim.duration))) : 0.0f;
        for (const Channel& ch : anim.channels) {
            if (ch.node >= nodes.size() || ch.times.empty() || nodes[ch.node].hasMatrix) continue;
            const glm::vec4 v = sampleChannel(ch, local);
            Trs& trs = pose[ch.node];
            switch (ch.path) {
                case Path::Translation: trs.translation = glm::vec3(v); break;
                case Path::Rotation: trs.rotation = glm::quat(v.w, v.x, v.y, v.z); break;
                case Path::Scale: trs.scale = glm::vec3(v); break;
            }
        }
    }

    std::vector<glm::mat4> world(nodes.size(), glm::mat4(1.0f));
    for (uint32_t i : parentFirstOrder(nodes)) {
        const Node& node = nodes[i];
        const glm::mat4 local = node.hasMatrix ? node.matrix : trsMatrix(pose[i]);
        const bool hasParent = node.parent >= 0 && static_cast<size_t>(node.parent) < nodes.size();
        world[i] = hasParent ? world[static_cast<size_t>(node.parent)] * local : local;
    }
    return world;
}

bool Scene::hasMotion() const {
    return std::any_of(nodes.begin(), nodes.end(), [](const Node& n) { return n.moving; });
}

std::vector<DrawItem> drawItems(const Scene& scene) {
    std::vector<DrawItem> items;
    std::vector<uint32_t> stack;
    std::vector<uint8_t> seen(scene.nodes.size(), 0);
    // Scenes built in code may leave `roots` empty: then every parentless node is a root.
    std::vector<uint32_t> roots = scene.roots;
    if (roots.empty())
        for (uint32_t i = 0; i < scene.nodes.size(); ++i)
            if (scene.nodes[i].parent < 0) roots.push_back(i);
    // Depth-first, children in file order: a stable order across frames.
    for (auto it = roots.rbegin(); it != roots.rend(); ++it) stack.push_back(*it);
    while (!stack.empty()) {
        const uint32_t n = stack.back();
        stack.pop_back();
        if (n >= scene.nodes.size() || seen[n]) continue;
        seen[n] = 1;
        const Node& node = scene.nodes[n];
        for (uint32_t m : node.meshes)
            if (m < scene.meshes.size()) items.push_back({m, n, node.moving});
        for (auto it = node.children.rbegin(); it != node.children.rend(); ++it) stack.push_back(*it);
    }
    return items;
}

}  // namespace tavs::scene
