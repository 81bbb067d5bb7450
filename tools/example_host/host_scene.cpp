#include "host_scene.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <tiny_gltf.h>

namespace host {
namespace {

[[noreturn]] void fail(const std::string& what) { throw std::runtime_error("example host: " + what); }

bool skipImage(tinygltf::Image*, const int, std::string*, std::string*, int, int, const unsigned char*, int, void*) {
    return true;  // materials' textures are not used
}

// Bytes of accessor `index` as `components` floats (or integers) per element, every range checked
// (tinygltf does not check accessor and buffer-view bounds).
struct View {
    const unsigned char* data = nullptr;
    size_t count = 0, stride = 0;
    int componentType = 0;
};

size_t componentSize(int type) {
    switch (type) {
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return 1;
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return 2;
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
        case TINYGLTF_COMPONENT_TYPE_FLOAT: return 4;
        default: fail("unsupported accessor component type " + std::to_string(type));
    }
}

View accessorView(const tinygltf::Model& m, int index, int wantType) {
    if (index < 0 || size_t(index) >= m.accessors.size()) fail("accessor index out of range");
    const tinygltf::Accessor& a = m.accessors[size_t(index)];
    if (a.type != wantType) fail("accessor " + std::to_string(index) + " has an unexpected type");
    if (a.sparse.isSparse) fail("sparse accessors are not supported");
    if (a.bufferView < 0 || size_t(a.bufferView) >= m.bufferViews.size()) fail("accessor without a buffer view");
    const tinygltf::BufferView& bv = m.bufferViews[size_t(a.bufferView)];
    if (bv.buffer < 0 || size_t(bv.buffer) >= m.buffers.size()) fail("buffer view without a buffer");
    const std::vector<unsigned char>& buf = m.buffers[size_t(bv.buffer)].data;
    const size_t elem = componentSize(a.componentType) * size_t(tinygltf::GetNumComponentsInType(uint32_t(a.type)));
    const size_t stride = bv.byteStride ? bv.byteStride : elem;
    if (bv.byteOffset > buf.size() || bv.byteLength > buf.size() - bv.byteOffset)
        fail("buffer view outside its buffer");
    if (a.count == 0) return {nullptr, 0, stride, a.componentType};
    // Last element's end = byteOffset + (count - 1) * stride + elem, checked without overflow.
    if (stride < elem || a.byteOffset > bv.byteLength ||
        (a.count - 1) > (bv.byteLength - a.byteOffset - elem) / stride || bv.byteLength - a.byteOffset < elem)
        fail("accessor " + std::to_string(index) + " outside its buffer view");
    return {buf.data() + bv.byteOffset + a.byteOffset, a.count, stride, a.componentType};
}

std::vector<float> readFloats(const tinygltf::Model& m, int index, int type, int n) {
    const View v = accessorView(m, index, type);
    if (v.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT) fail("expected float accessor");
    std::vector<float> out(v.count * size_t(n));
    for (size_t i = 0; i < v.count; ++i)
        std::memcpy(&out[i * size_t(n)], v.data + i * v.stride, sizeof(float) * size_t(n));
    for (float f : out)
        if (!std::isfinite(f)) fail("non-finite value in accessor " + std::to_string(index));
    return out;
}

std::vector<uint32_t> readIndices(const tinygltf::Model& m, int index, size_t vertexCount) {
    const View v = accessorView(m, index, TINYGLTF_TYPE_SCALAR);
    std::vector<uint32_t> out(v.count);
    for (size_t i = 0; i < v.count; ++i) {
        const unsigned char* p = v.data + i * v.stride;
        switch (v.componentType) {
            case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: out[i] = *p; break;
            case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
                uint16_t s;
                std::memcpy(&s, p, 2);
                out[i] = s;
                break;
            }
            case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: std::memcpy(&out[i], p, 4); break;
            default: fail("index accessor must be unsigned");
        }
        if (out[i] >= vertexCount) fail("index out of range");
    }
    return out;
}

Primitive loadPrimitive(const tinygltf::Model& m, const tinygltf::Primitive& p) {
    if (p.mode != TINYGLTF_MODE_TRIANGLES) fail("only triangle-list primitives are supported");
    auto pos = p.attributes.find("POSITION"), nor = p.attributes.find("NORMAL");
    if (pos == p.attributes.end() || nor == p.attributes.end()) fail("primitives need POSITION and NORMAL");
    Primitive out;
    out.positions = readFloats(m, pos->second, TINYGLTF_TYPE_VEC3, 3);
    out.normals = readFloats(m, nor->second, TINYGLTF_TYPE_VEC3, 3);
    if (out.normals.size() != out.positions.size()) fail("NORMAL and POSITION counts differ");
    const size_t vertices = out.positions.size() / 3;
    if (p.indices >= 0) {
        out.indices = readIndices(m, p.indices, vertices);
    } else {
        for (uint32_t i = 0; i < vertices; ++i) out.indices.push_back(i);
    }
    if (out.indices.empty() || out.indices.size() % 3) fail("a primitive needs whole triangles");
    if (p.material >= 0 && size_t(p.material) < m.materials.size()) {
        const auto& c = m.materials[size_t(p.material)].pbrMetallicRoughness.baseColorFactor;
        if (c.size() == 4) out.color = glm::vec4(float(c[0]), float(c[1]), float(c[2]), float(c[3]));
    }
    return out;
}

glm::vec3 coefficient(const tinygltf::Value& v) {
    if (v.IsNumber()) return glm::vec3(float(v.GetNumberAsDouble()));
    if (v.IsArray() && v.ArrayLen() == 3)
        return glm::vec3(float(v.Get(0).GetNumberAsDouble()), float(v.Get(1).GetNumberAsDouble()),
                         float(v.Get(2).GetNumberAsDouble()));
    fail("medium coefficients must be a number or 3 numbers");
}

void loadMedium(const tinygltf::Value& extras, tavs::Medium& medium) {
    if (!extras.IsObject() || !extras.Has("tavs")) return;
    const tinygltf::Value& t = extras.Get("tavs");
    if (!t.IsObject() || !t.Has("medium")) return;
    const tinygltf::Value& med = t.Get("medium");
    if (med.Has("sigma_a")) {
        const glm::vec3 a = coefficient(med.Get("sigma_a"));
        std::memcpy(medium.sigmaA, &a, sizeof a);
    }
    if (med.Has("sigma_s")) {
        const glm::vec3 s = coefficient(med.Get("sigma_s"));
        std::memcpy(medium.sigmaS, &s, sizeof s);
    }
    if (med.Has("g")) medium.g = float(med.Get("g").GetNumberAsDouble());
}

tavs::Light loadLight(const tinygltf::Light& gl) {
    if (gl.type != "spot" && gl.type != "directional" && gl.type != "point")
        fail("unknown light type '" + gl.type + "'");
    tavs::Light l;
    l.type = gl.type == "spot"    ? tavs::LightType::Spot
             : gl.type == "point" ? tavs::LightType::Point
                                  : tavs::LightType::Directional;
    if (gl.color.size() == 3)
        for (int c = 0; c < 3; ++c) l.color[c] = float(gl.color[size_t(c)]);
    l.intensity = float(gl.intensity);
    if (gl.type == "spot") {
        l.innerConeAngle = float(gl.spot.innerConeAngle);
        l.outerConeAngle = float(gl.spot.outerConeAngle);
    }
    if (gl.type != "directional") l.range = float(gl.range);  // 0 when absent: infinite
    return l;
}

glm::quat toQuat(const glm::vec4& v) { return glm::normalize(glm::quat(v.w, v.x, v.y, v.z)); }

// The same interpolation rules as the glTF spec (appendix C): slerp on the shortest path for rotations.
glm::vec4 sample(const Channel& ch, float t) {
    const auto& times = ch.times;
    if (!(t > times.front())) return ch.values.front();
    if (t >= times.back()) return ch.values.back();
    const size_t k = size_t(std::upper_bound(times.begin(), times.end(), t) - times.begin()) - 1;
    if (ch.step) return ch.values[k];
    const float s = (t - times[k]) / (times[k + 1] - times[k]);
    if (ch.path == Channel::Path::Rotation) {
        glm::quat q0 = toQuat(ch.values[k]), q1 = toQuat(ch.values[k + 1]);
        if (glm::dot(q0, q1) < 0.0f) q1 = -q1;
        const glm::quat q = glm::normalize(glm::slerp(q0, q1, s));
        return glm::vec4(q.x, q.y, q.z, q.w);
    }
    return glm::mix(ch.values[k], ch.values[k + 1], s);
}

}  // namespace

Scene loadScene(const std::string& path) {
    tinygltf::TinyGLTF loader;
    loader.SetImageLoader(skipImage, nullptr);
    tinygltf::Model m;
    std::string err, warn;
    const bool binary = path.size() >= 4 && path.compare(path.size() - 4, 4, ".glb") == 0;
    const bool ok =
        binary ? loader.LoadBinaryFromFile(&m, &err, &warn, path) : loader.LoadASCIIFromFile(&m, &err, &warn, path);
    if (!ok) fail(path + ": " + err);

    Scene s;
    s.nodes.resize(m.nodes.size());
    std::vector<int> primitiveBase(m.meshes.size());
    for (size_t mi = 0; mi < m.meshes.size(); ++mi) {
        primitiveBase[mi] = int(s.primitives.size());
        for (const auto& p : m.meshes[mi].primitives) s.primitives.push_back(loadPrimitive(m, p));
    }
    bool haveCamera = false;
    for (size_t i = 0; i < m.nodes.size(); ++i) {
        const tinygltf::Node& gn = m.nodes[i];
        Node& n = s.nodes[i];
        if (gn.matrix.size() == 16) {
            n.hasMatrix = true;
            for (int k = 0; k < 16; ++k) glm::value_ptr(n.matrix)[k] = float(gn.matrix[size_t(k)]);
        }
        if (gn.translation.size() == 3)
            n.translation = glm::vec3(float(gn.translation[0]), float(gn.translation[1]), float(gn.translation[2]));
        if (gn.scale.size() == 3) n.scale = glm::vec3(float(gn.scale[0]), float(gn.scale[1]), float(gn.scale[2]));
        if (gn.rotation.size() == 4)
            n.rotation =
                glm::quat(float(gn.rotation[3]), float(gn.rotation[0]), float(gn.rotation[1]), float(gn.rotation[2]));
        for (int c : gn.children) {
            if (c < 0 || size_t(c) >= m.nodes.size() || s.nodes[size_t(c)].parent >= 0) fail("bad node hierarchy");
            s.nodes[size_t(c)].parent = int(i);
        }
        if (gn.mesh >= 0) {
            if (size_t(gn.mesh) >= m.meshes.size()) fail("node mesh out of range");
            for (size_t p = 0; p < m.meshes[size_t(gn.mesh)].primitives.size(); ++p)
                s.draws.push_back({uint32_t(primitiveBase[size_t(gn.mesh)] + int(p)), uint32_t(i)});
        }
        if (gn.camera >= 0 && !haveCamera && size_t(gn.camera) < m.cameras.size() &&
            m.cameras[size_t(gn.camera)].type == "perspective") {
            const auto& pc = m.cameras[size_t(gn.camera)].perspective;
            s.cameraNode = uint32_t(i);
            s.yfov = float(pc.yfov);
            s.znear = float(pc.znear);
            s.zfar = pc.zfar > 0.0 ? float(pc.zfar) : 1000.0f;
            haveCamera = true;
        }
        if (auto e = gn.extensions.find("KHR_lights_punctual"); e != gn.extensions.end()) {
            const int li = e->second.Get("light").GetNumberAsInt();
            if (li < 0 || size_t(li) >= m.lights.size()) fail("light index out of range");
            if (s.lights.size() < kMaxLights)
                s.lights.push_back({uint32_t(i), loadLight(m.lights[size_t(li)])});
            else
                s.warnings.push_back(path + ": nodes[" + std::to_string(i) +
                                     "].extensions.KHR_lights_punctual: light " + std::to_string(li) +
                                     " dropped: at most " + std::to_string(kMaxLights) + " lights are rendered");
        }
    }
    if (!haveCamera || s.lights.empty()) fail(path + ": the example host needs a perspective camera and a light");
    const int sceneIndex = m.defaultScene >= 0 ? m.defaultScene : 0;
    if (size_t(sceneIndex) < m.scenes.size()) loadMedium(m.scenes[size_t(sceneIndex)].extras, s.medium);

    for (const auto& anim : m.animations) {
        for (const auto& gc : anim.channels) {
            if (gc.sampler < 0 || size_t(gc.sampler) >= anim.samplers.size() || gc.target_node < 0 ||
                size_t(gc.target_node) >= m.nodes.size())
                fail("bad animation channel");
            const auto& smp = anim.samplers[size_t(gc.sampler)];
            Channel ch;
            ch.node = uint32_t(gc.target_node);
            if (gc.target_path == "translation")
                ch.path = Channel::Path::Translation;
            else if (gc.target_path == "rotation")
                ch.path = Channel::Path::Rotation;
            else if (gc.target_path == "scale")
                ch.path = Channel::Path::Scale;
            else
                continue;  // weights: no morph targets here
            if (smp.interpolation == "STEP")
                ch.step = true;
            else if (smp.interpolation != "LINEAR" && !smp.interpolation.empty())
                fail("only LINEAR and STEP animation is supported");
            ch.times = readFloats(m, smp.input, TINYGLTF_TYPE_SCALAR, 1);
            const bool rot = ch.path == Channel::Path::Rotation;
            const std::vector<float> v =
                readFloats(m, smp.output, rot ? TINYGLTF_TYPE_VEC4 : TINYGLTF_TYPE_VEC3, rot ? 4 : 3);
            if (ch.times.empty() || v.size() != ch.times.size() * (rot ? 4u : 3u))
                fail("animation keys and values differ");
            for (size_t k = 0; k < ch.times.size(); ++k)
                ch.values.push_back(rot ? glm::make_vec4(&v[4 * k]) : glm::vec4(glm::make_vec3(&v[3 * k]), 0.0f));
            s.duration = std::max(s.duration, ch.times.back());
            s.nodes[ch.node].moving = true;
            s.channels.push_back(std::move(ch));
        }
    }
    // Motion flags flow down the hierarchy (a parent visits before... not guaranteed: iterate to a fixed point).
    for (bool changed = true; changed;) {
        changed = false;
        for (Node& n : s.nodes)
            if (!n.moving && n.parent >= 0 && s.nodes[size_t(n.parent)].moving) n.moving = changed = true;
    }
    return s;
}

std::vector<glm::mat4> Scene::worldTransforms(double t) const {
    std::vector<Node> pose = nodes;
    const float local = duration > 0.0f ? float(std::fmod(std::max(t, 0.0), double(duration))) : 0.0f;
    for (const Channel& ch : channels) {
        const glm::vec4 v = sample(ch, local);
        Node& n = pose[ch.node];
        switch (ch.path) {
            case Channel::Path::Translation: n.translation = glm::vec3(v); break;
            case Channel::Path::Rotation: n.rotation = toQuat(v); break;
            case Channel::Path::Scale: n.scale = glm::vec3(v); break;
        }
    }
    std::vector<glm::mat4> local4(nodes.size()), world(nodes.size());
    for (size_t i = 0; i < nodes.size(); ++i) {
        const Node& n = pose[i];
        glm::mat4 m = glm::mat4_cast(glm::normalize(n.rotation));
        m[0] *= n.scale.x;
        m[1] *= n.scale.y;
        m[2] *= n.scale.z;
        m[3] = glm::vec4(n.translation, 1.0f);
        local4[i] = n.hasMatrix ? n.matrix : m;
    }
    for (size_t i = 0; i < nodes.size(); ++i) {
        glm::mat4 w = local4[i];
        size_t depth = 0;
        for (int p = nodes[i].parent; p >= 0; p = nodes[size_t(p)].parent) {
            if (++depth > nodes.size()) fail("node hierarchy has a cycle");
            w = local4[size_t(p)] * w;
        }
        world[i] = w;
    }
    return world;
}

glm::mat4 cameraView(const Scene& scene, const std::vector<glm::mat4>& world) {
    glm::mat4 c = world[scene.cameraNode];
    for (int k = 0; k < 3; ++k) c[k] = glm::vec4(glm::normalize(glm::vec3(c[k])), 0.0f);  // rigid: strip scale
    return glm::inverse(c);
}

tavs::Light worldLight(const Scene& scene, const std::vector<glm::mat4>& world, size_t index) {
    tavs::Light l = scene.lights[index].light;
    const glm::mat4& w = world[scene.lights[index].node];
    const glm::vec3 d = glm::normalize(glm::mat3(w) * glm::vec3(0.0f, 0.0f, -1.0f));  // lights shine along local -Z
    for (int k = 0; k < 3; ++k) {
        l.position[k] = w[3][k];
        l.direction[k] = d[k];
    }
    return l;
}

std::vector<tavs::Light> worldLights(const Scene& scene, const std::vector<glm::mat4>& world) {
    std::vector<tavs::Light> lights;
    for (size_t i = 0; i < scene.lights.size(); ++i) lights.push_back(worldLight(scene, world, i));
    return lights;
}

glm::mat4 vulkanPerspective(float yfov, float aspect, float znear, float zfar) {
    glm::mat4 p = glm::perspectiveRH_ZO(yfov, aspect, znear, zfar);
    p[1][1] *= -1.0f;  // Vulkan's clip y points down
    return p;
}

}  // namespace host
