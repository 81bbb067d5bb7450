// Stage 2 of validation: the parsed tinygltf::Model (see validate.h). Everything the loader reads later
// is proven in range and finite here, so the loader itself can stay simple.
#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdint>
#include <set>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <tiny_gltf.h>

#include "scene/accessor.h"
#include "scene/diagnostics.h"
#include "scene/gltf_container.h"
#include "scene/validate.h"

namespace tavs::scene {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kMaxTransformEntry = 1e15;  // largest |entry| of a node matrix or TRS

// Finite and representable as float: the scene model is float, and converting an out-of-range
// double to float is undefined behaviour.
bool finiteFloat(double v) { return std::isfinite(v) && std::fabs(v) <= double(FLT_MAX); }

bool allFinite(const std::vector<double>& values) {
    for (double v : values)
        if (!finiteFloat(v)) return false;
    return true;
}

class ModelChecker {
public:
    ModelChecker(const tinygltf::Model& model, const GltfSource& src, int sceneIndex)
        : m_(model), file_(src.path), sceneIndex_(sceneIndex) {}

    void run() {
        checkBufferViews();
        for (size_t i = 0; i < m_.accessors.size(); ++i) accessorLayout(m_, static_cast<int>(i), file_);
        checkMaterials();
        checkMeshes();
        checkNodes();
        checkScenes();
        checkAnimations();
        checkCameras();
        checkLights();
    }

private:
    [[noreturn]] void fail(const std::string& where, const std::string& what) const { failInput(file_, where, what); }

    void checkBufferViews() const {
        for (size_t i = 0; i < m_.bufferViews.size(); ++i) {
            const tinygltf::BufferView& v = m_.bufferViews[i];
            const std::string name = fmt::format("bufferViews[{}]", i);
            if (v.buffer < 0 || static_cast<size_t>(v.buffer) >= m_.buffers.size())
                fail(name, fmt::format("buffer {} out of range", v.buffer));
            const size_t size = m_.buffers[static_cast<size_t>(v.buffer)].data.size();
            size_t end = 0;
            if (__builtin_add_overflow(v.byteOffset, v.byteLength, &end) || end > size)
                fail(name, fmt::format("byteOffset {} + byteLength {} exceeds buffers[{}] ({} bytes)", v.byteOffset,
                                       v.byteLength, v.buffer, size));
        }
    }

    void checkMaterials() const {
        for (size_t i = 0; i < m_.materials.size(); ++i) {
            const std::vector<double>& c = m_.materials[i].pbrMetallicRoughness.baseColorFactor;
            bool ok = c.size() == 4;
            for (double v : c) ok = ok && v >= 0.0 && v <= 1.0;  // schema: each in [0, 1]
            if (!ok)
                fail(fmt::format("materials[{}].pbrMetallicRoughness.baseColorFactor", i),
                     "must be 4 numbers in [0, 1]");
        }
    }

    void checkMeshes() const {
        for (size_t mi = 0; mi < m_.meshes.size(); ++mi) {
            const tinygltf::Mesh& mesh = m_.meshes[mi];
            if (mesh.primitives.empty()) fail(fmt::format("meshes[{}]", mi), "mesh has no primitives");
            for (size_t pi = 0; pi < mesh.primitives.size(); ++pi) checkPrimitive(mesh.primitives[pi], mi, pi);
        }
    }

    void checkPrimitive(const tinygltf::Primitive& p, size_t mi, size_t pi) const {
        const std::string name = fmt::format("meshes[{}].primitives[{}]", mi, pi);
        // Spec 3.7.2.1 topology: we render triangles; strips and fans are converted to lists by the loader.
        if (p.mode != TINYGLTF_MODE_TRIANGLES && p.mode != TINYGLTF_MODE_TRIANGLE_STRIP &&
            p.mode != TINYGLTF_MODE_TRIANGLE_FAN) {
            const char* kind = (p.mode == TINYGLTF_MODE_POINTS)                                       ? "points"
                               : (p.mode >= TINYGLTF_MODE_LINE && p.mode <= TINYGLTF_MODE_LINE_STRIP) ? "lines"
                                                                                                      : "unknown";
            fail(name, fmt::format("mode {} ({}) is not supported; only triangle primitives (4, 5, 6)", p.mode, kind));
        }
        auto pos = p.attributes.find("POSITION");
        if (pos == p.attributes.end()) fail(name, "POSITION attribute is missing");
        const std::string posUse = name + ".attributes.POSITION";
        requireFloat(m_, pos->second, TINYGLTF_TYPE_VEC3, file_, posUse);
        readFloats(m_, pos->second, file_, posUse);  // proves every position finite
        const size_t vertexCount = m_.accessors[static_cast<size_t>(pos->second)].count;
        if (vertexCount > UINT32_MAX) fail(posUse, "more than 2^32 vertices");

        if (auto nrm = p.attributes.find("NORMAL"); nrm != p.attributes.end()) {
            const std::string use = name + ".attributes.NORMAL";
            requireFloat(m_, nrm->second, TINYGLTF_TYPE_VEC3, file_, use);
            if (m_.accessors[static_cast<size_t>(nrm->second)].count != vertexCount)
                fail(use, fmt::format("{} normals for {} positions",
                                      m_.accessors[static_cast<size_t>(nrm->second)].count, vertexCount));
            readFloats(m_, nrm->second, file_, use);
        }
        // TEXCOORD_0/1 are read and checked by MaterialLoader; other attributes are unused.
        // Their byte ranges were checked with all accessors.

        size_t elementCount = vertexCount;
        if (p.indices >= 0) {
            elementCount = readIndices(m_, p.indices, vertexCount, file_, name + ".indices").size();
        }
        if (p.mode == TINYGLTF_MODE_TRIANGLES && elementCount % 3 != 0)
            fail(name, fmt::format("{} {} is not a multiple of 3 for a triangle list", elementCount,
                                   p.indices >= 0 ? "indices" : "vertices"));
        if (p.mode != TINYGLTF_MODE_TRIANGLES && elementCount < 3)
            fail(name, fmt::format("a triangle strip/fan needs at least 3 vertices, got {}", elementCount));
    }

    void checkNodes() {
        const size_t n = m_.nodes.size();
        parent_.assign(n, -1);
        for (size_t i = 0; i < n; ++i) {
            const tinygltf::Node& node = m_.nodes[i];
            const std::string name = fmt::format("nodes[{}]", i);
            if (node.mesh >= 0 && static_cast<size_t>(node.mesh) >= m_.meshes.size())
                fail(name, fmt::format("mesh {} out of range", node.mesh));
            if (node.camera >= 0 && static_cast<size_t>(node.camera) >= m_.cameras.size())
                fail(name, fmt::format("camera {} out of range", node.camera));
            for (size_t c = 0; c < node.children.size(); ++c) {
                const int child = node.children[c];
                const std::string cname = fmt::format("{}.children[{}]", name, c);
                if (child < 0 || static_cast<size_t>(child) >= n)
                    fail(cname, fmt::format("node {} out of range", child));
                if (static_cast<size_t>(child) == i) fail(cname, "node is its own child");
                // Spec 3.5.3: the node hierarchy is a set of disjoint strict trees.
                if (parent_[static_cast<size_t>(child)] >= 0)
                    fail(cname, fmt::format("nodes[{}] has two parents (nodes[{}] and nodes[{}])", child,
                                            parent_[static_cast<size_t>(child)], i));
                parent_[static_cast<size_t>(child)] = static_cast<int>(i);
            }
            if (node.translation.size() != 0 && node.translation.size() != 3) fail(name, "translation needs 3 numbers");
            if (node.scale.size() != 0 && node.scale.size() != 3) fail(name, "scale needs 3 numbers");
            if (node.rotation.size() != 0 && node.rotation.size() != 4) fail(name, "rotation needs 4 numbers");
            if (node.matrix.size() != 0 && node.matrix.size() != 16) fail(name, "matrix needs 16 numbers");
            if (!allFinite(node.translation)) fail(name + ".translation", "not finite in float range");
            if (!allFinite(node.rotation)) fail(name + ".rotation", "not finite in float range");
            if (!allFinite(node.scale)) fail(name + ".scale", "not finite in float range");
            if (!allFinite(node.matrix)) fail(name + ".matrix", "not finite in float range");
            checkMagnitude(node.translation, name + ".translation");
            checkMagnitude(node.rotation, name + ".rotation");
            checkMagnitude(node.scale, name + ".scale");
            checkMagnitude(node.matrix, name + ".matrix");
            if (node.rotation.size() == 4) {
                const double len2 = node.rotation[0] * node.rotation[0] + node.rotation[1] * node.rotation[1] +
                                    node.rotation[2] * node.rotation[2] + node.rotation[3] * node.rotation[3];
                if (!(len2 > 1e-12) || !std::isfinite(len2)) fail(name + ".rotation", "not a unit quaternion");
            }
            checkNodeLight(node, name);
        }
        // With at most one parent each, a cycle is a loop in the parent chain. Walk each chain once.
        std::vector<uint8_t> state(n, 0);  // 0 unvisited, 1 on the current chain, 2 done
        std::vector<size_t> chain;
        for (size_t start = 0; start < n; ++start) {
            chain.clear();
            for (size_t cur = start; state[cur] != 2;) {
                // Nodes in state 1 are only those of the current chain, so meeting one closes a loop.
                if (state[cur] == 1) fail(fmt::format("nodes[{}]", cur), "node hierarchy contains a cycle");
                state[cur] = 1;
                chain.push_back(cur);
                if (parent_[cur] < 0) break;
                cur = static_cast<size_t>(parent_[cur]);
            }
            for (size_t c : chain) state[c] = 2;
        }
    }

    // Finite is not enough: a product of a few 1e15 entries overflows float, and far below that the
    // float scene loses all precision. No real scene is 1e15 metres across.
    void checkMagnitude(const std::vector<double>& values, const std::string& name) const {
        for (size_t i = 0; i < values.size(); ++i)
            if (std::fabs(values[i]) > kMaxTransformEntry)
                fail(name,
                     fmt::format("entry {} is {:g}, beyond the {:g} tavs accepts", i, values[i], kMaxTransformEntry));
    }

    void checkNodeLight(const tinygltf::Node& node, const std::string& name) const {
        auto it = node.extensions.find("KHR_lights_punctual");
        if (it == node.extensions.end()) return;
        const tinygltf::Value& ext = it->second;
        // tinygltf::Value::Get(key) asserts on non-objects, so test the type first.
        if (!ext.IsObject() || !ext.Has("light") || !ext.Get("light").IsInt())
            fail(name + ".extensions.KHR_lights_punctual", "expected {\"light\": index}");
        const int light = ext.Get("light").GetNumberAsInt();
        if (light < 0 || static_cast<size_t>(light) >= m_.lights.size())
            fail(name + ".extensions.KHR_lights_punctual.light", fmt::format("light {} out of range", light));
    }

    void checkScenes() const {
        for (size_t s = 0; s < m_.scenes.size(); ++s) {
            std::set<int> seen;
            for (size_t i = 0; i < m_.scenes[s].nodes.size(); ++i) {
                const int node = m_.scenes[s].nodes[i];
                const std::string name = fmt::format("scenes[{}].nodes[{}]", s, i);
                if (node < 0 || static_cast<size_t>(node) >= m_.nodes.size())
                    fail(name, fmt::format("node {} out of range", node));
                // Spec 3.5.2: scene nodes MUST be root nodes.
                if (parent_[static_cast<size_t>(node)] >= 0)
                    fail(name, fmt::format("nodes[{}] is not a root (its parent is nodes[{}])", node,
                                           parent_[static_cast<size_t>(node)]));
                if (!seen.insert(node).second) fail(name, fmt::format("nodes[{}] listed twice", node));
            }
        }
        if (sceneIndex_ >= 0 && !m_.scenes.empty() && static_cast<size_t>(sceneIndex_) >= m_.scenes.size())
            fail("scene", fmt::format("scene {} out of range", sceneIndex_));
    }

    void checkAnimations() const {
        for (size_t a = 0; a < m_.animations.size(); ++a) {
            const tinygltf::Animation& anim = m_.animations[a];
            for (size_t c = 0; c < anim.channels.size(); ++c) {
                const tinygltf::AnimationChannel& ch = anim.channels[c];
                const std::string name = fmt::format("animations[{}].channels[{}]", a, c);
                if (ch.sampler < 0 || static_cast<size_t>(ch.sampler) >= anim.samplers.size())
                    fail(name, fmt::format("sampler {} out of range", ch.sampler));
                if (ch.target_node < 0 || static_cast<size_t>(ch.target_node) >= m_.nodes.size())
                    fail(name, fmt::format("target node {} out of range", ch.target_node));
                if (ch.target_path == "weights") continue;  // morph targets are unsupported: channel ignored
                int type = TINYGLTF_TYPE_VEC3;
                if (ch.target_path == "rotation")
                    type = TINYGLTF_TYPE_VEC4;
                else if (ch.target_path != "translation" && ch.target_path != "scale")
                    fail(name, fmt::format("unknown target path '{}'", ch.target_path));
                // Spec 3.11: an animated node MUST NOT have a matrix.
                if (!m_.nodes[static_cast<size_t>(ch.target_node)].matrix.empty())
                    fail(name, fmt::format("targets nodes[{}], which has a matrix", ch.target_node));
                checkSampler(anim.samplers[static_cast<size_t>(ch.sampler)],
                             fmt::format("animations[{}].samplers[{}]", a, ch.sampler), type);
            }
        }
    }

    void checkSampler(const tinygltf::AnimationSampler& s, const std::string& name, int outputType) const {
        requireFloat(m_, s.input, TINYGLTF_TYPE_SCALAR, file_, name + ".input");
        requireFloat(m_, s.output, outputType, file_, name + ".output");
        const std::vector<glm::vec4> times = readFloats(m_, s.input, file_, name + ".input");
        for (size_t i = 0; i < times.size(); ++i) {
            if (times[i].x < 0.0f) fail(name + ".input", fmt::format("time {} is negative", i));
            if (i > 0 && !(times[i].x > times[i - 1].x))
                fail(name + ".input", fmt::format("times are not strictly increasing at key {}", i));
        }
        readFloats(m_, s.output, file_, name + ".output");  // finiteness
        const size_t inputs = times.size();
        const size_t outputs = m_.accessors[static_cast<size_t>(s.output)].count;
        // Spec 3.11 / appendix C: CUBICSPLINE stores (in-tangent, value, out-tangent) per key.
        const size_t expected = s.interpolation == "CUBICSPLINE" ? 3 * inputs : inputs;
        if (s.interpolation != "LINEAR" && s.interpolation != "STEP" && s.interpolation != "CUBICSPLINE")
            fail(name + ".interpolation", fmt::format("unknown interpolation '{}'", s.interpolation));
        if (outputs != expected)
            fail(name, fmt::format("{} output values for {} keys ({} expects {})", outputs, inputs, s.interpolation,
                                   expected));
    }

    void checkCameras() const {
        for (size_t i = 0; i < m_.cameras.size(); ++i) {
            const tinygltf::Camera& c = m_.cameras[i];
            if (c.type != "perspective") continue;  // orthographic is refused where a node uses it
            const std::string name = fmt::format("cameras[{}].perspective", i);
            const tinygltf::PerspectiveCamera& p = c.perspective;
            if (!(std::isfinite(p.yfov) && p.yfov > 0.0 && p.yfov < kPi)) fail(name + ".yfov", "must be in (0, pi)");
            if (!(finiteFloat(p.znear) && p.znear > 0.0)) fail(name + ".znear", "must be positive");
            // tinygltf reports a missing zfar (infinite projection) as 0.
            if (!finiteFloat(p.zfar) || p.zfar < 0.0 || (p.zfar > 0.0 && p.zfar <= p.znear))
                fail(name + ".zfar", "must be greater than znear");
            if (!finiteFloat(p.aspectRatio) || p.aspectRatio < 0.0) fail(name + ".aspectRatio", "must be positive");
        }
    }

    void checkLights() const {
        for (size_t i = 0; i < m_.lights.size(); ++i) {
            const tinygltf::Light& l = m_.lights[i];
            const std::string name = fmt::format("KHR_lights_punctual.lights[{}]", i);
            if (!l.color.empty() &&
                (l.color.size() != 3 || !allFinite(l.color) || l.color[0] < 0 || l.color[1] < 0 || l.color[2] < 0))
                fail(name + ".color", "must be 3 finite non-negative numbers");
            if (!finiteFloat(l.intensity) || l.intensity < 0) fail(name + ".intensity", "must be finite and >= 0");
            if (!finiteFloat(l.range) || l.range < 0) fail(name + ".range", "must be finite and > 0");
            if (l.type == "spot") {
                const double inner = l.spot.innerConeAngle, outer = l.spot.outerConeAngle;
                if (!(std::isfinite(inner) && std::isfinite(outer) && inner >= 0.0 && inner < outer &&
                      outer <= kPi / 2 + 1e-7))
                    fail(name + ".spot",
                         fmt::format("cone angles must satisfy 0 <= inner ({}) < outer ({}) <= pi/2", inner, outer));
            }
        }
    }

    const tinygltf::Model& m_;
    const std::string& file_;
    int sceneIndex_;
    std::vector<int> parent_;
};

}  // namespace

void validateModel(const tinygltf::Model& model, const GltfSource& src, int sceneIndex) {
    ModelChecker(model, src, sceneIndex).run();
}

}  // namespace tavs::scene
