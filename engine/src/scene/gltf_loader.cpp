#include "scene/gltf_loader.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include <fmt/format.h>
#include <glm/gtc/type_ptr.hpp>
#include <nlohmann/json.hpp>
#include <tiny_gltf.h>

#include "scene/accessor.h"
#include "scene/adjacency.h"
#include "scene/animation.h"
#include "scene/defaults.h"
#include "scene/diagnostics.h"
#include "scene/gltf_container.h"
#include "scene/ignored_features.h"
#include "scene/materials.h"
#include "scene/medium_extras.h"
#include "scene/validate.h"

namespace tavs::scene {
namespace {

using nlohmann::json;

std::vector<glm::vec3> readVec3(const tinygltf::Model& model, int accessor, const std::string& file,
                                const std::string& use) {
    const std::vector<glm::vec4> v4 = readFloats(model, accessor, file, use);
    std::vector<glm::vec3> out(v4.size());
    for (size_t i = 0; i < v4.size(); ++i) out[i] = glm::vec3(v4[i]);
    return out;
}

// Spec 3.7.2.1: strip triangle i = (v_i, v_{i+1+i%2}, v_{i+2-i%2}) keeps the winding; fan i = (v_{i+1}, v_{i+2}, v_0).
std::vector<uint32_t> toTriangleList(const std::vector<uint32_t>& in, int mode) {
    if (mode == TINYGLTF_MODE_TRIANGLES) return in;
    std::vector<uint32_t> out;
    const size_t tris = in.size() >= 3 ? in.size() - 2 : 0;
    out.reserve(tris * 3);
    for (size_t i = 0; i < tris; ++i) {
        if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
            out.insert(out.end(), {in[i], in[i + 1 + i % 2], in[i + 2 - i % 2]});
        } else {
            out.insert(out.end(), {in[i + 1], in[i + 2], in[0]});
        }
    }
    return out;
}

// Area-weighted vertex normals: the unnormalised face normal's length is twice the triangle's area.
std::vector<glm::vec3> generateNormals(const std::vector<glm::vec3>& pos, const std::vector<uint32_t>& idx) {
    std::vector<glm::dvec3> sum(pos.size(), glm::dvec3(0.0));
    for (size_t t = 0; t + 2 < idx.size(); t += 3) {
        const glm::dvec3 a(pos[idx[t]]), b(pos[idx[t + 1]]), c(pos[idx[t + 2]]);
        const glm::dvec3 n = glm::cross(b - a, c - a);
        for (size_t k = 0; k < 3; ++k) sum[idx[t + k]] += n;
    }
    std::vector<glm::vec3> out(pos.size());
    for (size_t i = 0; i < pos.size(); ++i) {
        const double len = glm::length(sum[i]);
        // A vertex only on degenerate (or no) triangles has no defined normal; +Y is harmless.
        out[i] = len > 0.0 && std::isfinite(len) ? glm::vec3(sum[i] / len) : glm::vec3(0.0f, 1.0f, 0.0f);
    }
    return out;
}

Mesh loadPrimitive(const tinygltf::Model& model, size_t mi, size_t pi, const std::string& file,
                   MaterialLoader& materials) {
    const tinygltf::Mesh& gm = model.meshes[mi];
    const tinygltf::Primitive& prim = gm.primitives[pi];
    const std::string name = fmt::format("meshes[{}].primitives[{}]", mi, pi);
    Mesh mesh;
    mesh.name = gm.primitives.size() > 1 ? fmt::format("{}#{}", gm.name.empty() ? name : gm.name, pi)
                                         : (gm.name.empty() ? name : gm.name);
    mesh.positions = readVec3(model, prim.attributes.at("POSITION"), file, name + ".attributes.POSITION");
    std::vector<uint32_t> elements;
    if (prim.indices >= 0) {
        elements = readIndices(model, prim.indices, mesh.positions.size(), file, name + ".indices");
    } else {
        elements.resize(mesh.positions.size());
        std::iota(elements.begin(), elements.end(), 0u);
    }
    mesh.indices = toTriangleList(elements, prim.mode);
    if (auto it = prim.attributes.find("NORMAL"); it != prim.attributes.end()) {
        mesh.normals = readVec3(model, it->second, file, name + ".attributes.NORMAL");
    } else {
        mesh.normals = generateNormals(mesh.positions, mesh.indices);
    }
    materials.apply(model, prim, mesh, name);
    buildAdjacency(mesh);
    return mesh;
}

Node loadNode(const tinygltf::Node& gn) {
    Node node;
    node.name = gn.name;
    for (int c : gn.children) node.children.push_back(static_cast<uint32_t>(c));
    if (gn.matrix.size() == 16) {
        node.hasMatrix = true;
        node.matrix = glm::mat4(glm::make_mat4(gn.matrix.data()));  // both column-major (spec 3.5.3)
    }
    if (gn.translation.size() == 3)
        node.trs.translation = glm::vec3(float(gn.translation[0]), float(gn.translation[1]), float(gn.translation[2]));
    if (gn.rotation.size() == 4)  // glTF (x, y, z, w)
        node.trs.rotation = glm::normalize(
            glm::quat(float(gn.rotation[3]), float(gn.rotation[0]), float(gn.rotation[1]), float(gn.rotation[2])));
    if (gn.scale.size() == 3) node.trs.scale = glm::vec3(float(gn.scale[0]), float(gn.scale[1]), float(gn.scale[2]));
    return node;
}

Animation loadAnimation(const tinygltf::Model& model, size_t ai, const std::string& file) {
    const tinygltf::Animation& ga = model.animations[ai];
    Animation anim;
    anim.name = ga.name;
    for (size_t ci = 0; ci < ga.channels.size(); ++ci) {
        const tinygltf::AnimationChannel& gc = ga.channels[ci];
        if (gc.target_path == "weights") continue;  // morph targets are not supported: ignore the channel
        const tinygltf::AnimationSampler& gs = ga.samplers[static_cast<size_t>(gc.sampler)];
        const std::string sname = fmt::format("animations[{}].samplers[{}]", ai, gc.sampler);
        Channel ch;
        ch.node = static_cast<uint32_t>(gc.target_node);
        ch.path = gc.target_path == "rotation" ? Path::Rotation
                  : gc.target_path == "scale"  ? Path::Scale
                                               : Path::Translation;
        ch.interpolation = gs.interpolation == "STEP"          ? Interpolation::Step
                           : gs.interpolation == "CUBICSPLINE" ? Interpolation::CubicSpline
                                                               : Interpolation::Linear;
        for (const glm::vec4& t : readFloats(model, gs.input, file, sname + ".input")) ch.times.push_back(t.x);
        ch.values = readFloats(model, gs.output, file, sname + ".output");
        anim.duration = std::max(anim.duration, ch.times.back());
        anim.channels.push_back(std::move(ch));
    }
    return anim;
}

// Nodes reachable from the scene roots, ascending index order.
std::vector<uint32_t> reachableNodes(const Scene& scene) {
    std::vector<uint8_t> seen(scene.nodes.size(), 0);
    std::vector<uint32_t> stack(scene.roots.begin(), scene.roots.end());
    while (!stack.empty()) {
        const uint32_t n = stack.back();
        stack.pop_back();
        if (seen[n]) continue;
        seen[n] = 1;
        for (uint32_t c : scene.nodes[n].children) stack.push_back(c);
    }
    std::vector<uint32_t> out;
    for (uint32_t i = 0; i < scene.nodes.size(); ++i)
        if (seen[i]) out.push_back(i);
    return out;
}

// The camera on node `nodeIndex`, attached to it: it follows the node's animation.
void loadCamera(const tinygltf::Model& model, uint32_t nodeIndex, const std::vector<glm::mat4>& world, Scene& scene,
                const std::string& file) {
    const int ci = model.nodes[nodeIndex].camera;
    const tinygltf::Camera& gc = model.cameras[static_cast<size_t>(ci)];
    if (gc.type != "perspective")
        failInput(file, fmt::format("cameras[{}]", ci), fmt::format("{} cameras are not supported", gc.type));
    Camera cam;
    cam.fromFile = true;
    cam.node = static_cast<int>(nodeIndex);
    cam.yfov = float(gc.perspective.yfov);
    cam.aspect = float(gc.perspective.aspectRatio);  // 0 when absent = use the image aspect
    cam.znear = float(gc.perspective.znear);
    cam.zfar = float(gc.perspective.zfar);  // 0 when absent = infinite; applyDefaults picks a far plane
    scene.camera = cam;
    scene.camera = scene.cameraAt(world);  // its placement at t = 0 (and the invertibility check)
}

// The light on node `nodeIndex`, attached to it like the camera.
void loadLight(const tinygltf::Model& model, uint32_t nodeIndex, int li, const std::vector<glm::mat4>& world,
               Scene& scene, const std::string& file) {
    const tinygltf::Light& gl = model.lights[static_cast<size_t>(li)];
    const std::string name = fmt::format("KHR_lights_punctual.lights[{}]", li);
    if (gl.type != "spot" && gl.type != "directional" && gl.type != "point")
        failInput(file, name, fmt::format("unknown light type '{}'", gl.type));
    Light light;
    light.fromFile = true;
    light.node = static_cast<int>(nodeIndex);
    light.type = gl.type == "spot" ? LightType::Spot : gl.type == "point" ? LightType::Point : LightType::Directional;
    if (gl.color.size() == 3) light.color = glm::vec3(float(gl.color[0]), float(gl.color[1]), float(gl.color[2]));
    light.intensity = float(gl.intensity);
    light.range = float(gl.range);
    if (light.type == LightType::Spot) {
        light.innerConeAngle = float(gl.spot.innerConeAngle);
        light.outerConeAngle = float(gl.spot.outerConeAngle);
    }
    scene.lights.push_back(light);
    scene.lights.back() = scene.lightAt(world, scene.lights.size() - 1);  // its placement at t = 0 (and the check)
}

int nodeLight(const tinygltf::Node& node) {
    auto it = node.extensions.find("KHR_lights_punctual");
    if (it == node.extensions.end()) return -1;
    return it->second.Get("light").GetNumberAsInt();  // shape validated by validateModel
}

Scene buildScene(const tinygltf::Model& model, const json& root, const std::string& file, int sceneIndex,
                 MaterialLoader& materials, WarningList& warnings) {
    Scene scene;
    scene.sourcePath = file;

    std::vector<std::vector<uint32_t>> meshMap(model.meshes.size());
    for (size_t mi = 0; mi < model.meshes.size(); ++mi)
        for (size_t pi = 0; pi < model.meshes[mi].primitives.size(); ++pi) {
            meshMap[mi].push_back(static_cast<uint32_t>(scene.meshes.size()));
            scene.meshes.push_back(loadPrimitive(model, mi, pi, file, materials));
        }
    scene.images = materials.takeImages();

    for (const tinygltf::Node& gn : model.nodes) {
        scene.nodes.push_back(loadNode(gn));
        if (gn.mesh >= 0) scene.nodes.back().meshes = meshMap[static_cast<size_t>(gn.mesh)];
    }
    for (uint32_t i = 0; i < scene.nodes.size(); ++i)
        for (uint32_t c : scene.nodes[i].children) scene.nodes[c].parent = static_cast<int>(i);

    if (sceneIndex >= 0) {
        for (int n : model.scenes[static_cast<size_t>(sceneIndex)].nodes)
            scene.roots.push_back(static_cast<uint32_t>(n));
    } else {
        // No scenes: spec 3.5.2 leaves it to the loader; show every root node.
        for (uint32_t i = 0; i < scene.nodes.size(); ++i)
            if (scene.nodes[i].parent < 0) scene.roots.push_back(i);
    }

    for (size_t ai = 0; ai < model.animations.size(); ++ai) scene.animations.push_back(loadAnimation(model, ai, file));
    updateMotionFlags(scene);

    // The first camera of the loaded scene renders (lowest node index), and the first kMaxLights lights
    // in node order; the others are reported.
    const std::vector<glm::mat4> world = scene.worldTransforms(0.0);
    int cameraNode = -1;
    scene.lights.clear();
    for (uint32_t n : reachableNodes(scene)) {
        const tinygltf::Node& gn = model.nodes[n];
        if (gn.camera >= 0) {
            if (cameraNode < 0) {
                loadCamera(model, n, world, scene, file);
                cameraNode = static_cast<int>(n);
            } else {
                warnings.add(fmt::format("nodes[{}]", n),
                             fmt::format("camera {} ignored: only the first camera (on nodes[{}]) is rendered",
                                         gn.camera, cameraNode));
            }
        }
        if (const int li = nodeLight(gn); li >= 0) {
            if (scene.lights.size() < kMaxLights)
                loadLight(model, n, li, world, scene, file);
            else
                warnings.add(fmt::format("nodes[{}].extensions.KHR_lights_punctual", n),
                             fmt::format("light {} dropped: at most {} lights are rendered", li, kMaxLights));
        }
    }

    // The medium: the loaded scene's extras, else the root's.
    std::optional<Medium> medium;
    if (sceneIndex >= 0) {
        const json& s = root.at("scenes").at(static_cast<size_t>(sceneIndex));
        if (auto it = s.find("extras"); it != s.end())
            medium = parseMediumExtras(*it, file, fmt::format("scenes[{}].extras", sceneIndex));
    }
    if (!medium)
        if (auto it = root.find("extras"); it != root.end()) medium = parseMediumExtras(*it, file, "extras");
    if (medium) scene.medium = *medium;
    return scene;
}

Scene loadSource(const GltfSource& src) {
    const std::string& path = src.path;

    json root;
    try {
        root = json::parse(src.json.begin(), src.json.end());
    } catch (const json::exception& e) {
        failInput(path, "JSON", e.what());
    }
    validateJson(root, src);

    tinygltf::Model model;
    tinygltf::TinyGLTF gltf;
    // Images are decoded by MaterialLoader (OpenImageIO), not by tinygltf's stb_image build.
    MaterialLoader materials(root, src);
    gltf.SetImageLoader(MaterialLoader::imageLoader(), &materials);
    std::string err, warn;
    const bool ok = src.binary ? gltf.LoadBinaryFromMemory(&model, &err, &warn, src.bytes.data(),
                                                           static_cast<unsigned int>(src.bytes.size()), src.baseDir)
                               : gltf.LoadASCIIFromString(&model, &err, &warn, src.json.data(),
                                                          static_cast<unsigned int>(src.json.size()), src.baseDir);
    // Warnings (e.g. a missing image file) are reported where the image is used; errors matter even
    // with ok == true.
    if (!ok || !err.empty())
        failInput(path, "tinygltf",
                  err.empty() ? "failed to parse, without detail (the failing part is one tavs leaves to tinygltf: "
                                "skins, or the images' sources)"
                              : err);

    const int sceneIndex = model.defaultScene >= 0 ? model.defaultScene : (model.scenes.empty() ? -1 : 0);
    validateModel(model, src, sceneIndex);

    WarningList warnings;
    listIgnoredFeatures(root, sceneIndex, warnings);
    Scene scene = buildScene(model, root, path, sceneIndex, materials, warnings);
    applyDefaults(scene);
    scene.warnings = warnings.take();
    return scene;
}

}  // namespace

Scene loadScene(const std::string& path) { return loadSource(readGltfSource(path)); }

Scene loadScene(std::vector<unsigned char> bytes, const std::string& name, const std::string& baseDir) {
    return loadSource(gltfSourceFromBytes(name, std::move(bytes), baseDir));
}

}  // namespace tavs::scene
