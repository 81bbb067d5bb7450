#include "scene/ignored_features.h"

#include <set>
#include <string>
#include <vector>

#include <fmt/format.h>

namespace tavs::scene {
namespace {

using nlohmann::json;

constexpr const char* kSupportedExtensions[] = {"KHR_lights_punctual", "KHR_texture_transform"};

std::string idx(const std::string& base, size_t i) { return fmt::format("{}[{}]", base, i); }
std::string dot(const std::string& base, const std::string& key) { return base.empty() ? key : base + "." + key; }

const json* find(const json& obj, const char* key) {
    if (!obj.is_object()) return nullptr;
    auto it = obj.find(key);
    return it == obj.end() ? nullptr : &*it;
}

size_t count(const json& root, const char* key) {
    const json* v = find(root, key);
    return v && v->is_array() ? v->size() : 0;
}

class IgnoredFeatures {
public:
    IgnoredFeatures(const json& root, int sceneIndex, WarningList& out)
        : root_(root), sceneIndex_(sceneIndex), out_(out) {}

    void run() {
        extensionsIn(root_, "");
        unusedDeclaredExtensions();
        materials();
        meshes();
        nodes();
        animations();
        scenes();
        names();
    }

private:
    // Every `extensions` object of the file (extras hold application data, not glTF properties).
    void extensionsIn(const json& v, const std::string& path) {
        if (v.is_array()) {
            for (size_t i = 0; i < v.size(); ++i) extensionsIn(v[i], idx(path, i));
            return;
        }
        if (!v.is_object()) return;
        for (auto it = v.begin(); it != v.end(); ++it) {
            if (it.key() == "extras") continue;
            if (it.key() == "extensions" && it->is_object()) {
                for (auto e = it->begin(); e != it->end(); ++e) {
                    const std::string where = dot(path, "extensions." + e.key());
                    if (!extensionSupported(e.key())) {
                        seen_.insert(e.key());
                        out_.add(where, extensionMessage(e.key()));
                    }
                    extensionsIn(e.value(), where);
                }
                continue;
            }
            extensionsIn(it.value(), dot(path, it.key()));
        }
    }

    static std::string extensionMessage(const std::string& name) {
        if (name.rfind("KHR_materials_", 0) == 0)
            return fmt::format("{} ignored: materials render with baseColorFactor only", name);
        return fmt::format("extension {} is not supported; ignored", name);
    }

    // Declared in extensionsUsed but used by no property of the file.
    void unusedDeclaredExtensions() {
        const json* used = find(root_, "extensionsUsed");
        if (!used) return;
        for (size_t i = 0; i < used->size(); ++i) {
            const std::string& name = (*used)[i].get_ref<const std::string&>();
            if (!extensionSupported(name) && !seen_.count(name))
                out_.add(idx("extensionsUsed", i), fmt::format("extension {} is not supported; ignored", name));
        }
    }

    // A texture reference: one warning, for a reference that names no texture (it is ignored), or for a
    // texture in a slot tavs does not render (every slot but baseColorTexture).
    void texture(const json& owner, const char* key, const std::string& path, bool rendered = false) {
        const json* info = find(owner, key);
        if (!info) return;
        const std::string where = dot(path, key);
        const json& index = info->at("index");  // presence and integer type: validateJson
        const size_t textures = count(root_, "textures");
        if (index.is_number_integer() && (!index.is_number_unsigned() || index.get<uint64_t>() >= textures)) {
            out_.add(where + ".index", fmt::format("{} is not a texture index ({} textures); the reference is ignored",
                                                   index.dump(), textures));
            return;
        }
        if (!rendered) out_.add(where, fmt::format("{} ignored: only the base colour texture is rendered", key));
    }

    void materials() {
        const json* materials = find(root_, "materials");
        if (!materials) return;
        for (size_t i = 0; i < materials->size(); ++i) {
            const json& m = (*materials)[i];
            const std::string path = idx("materials", i);
            if (const json* pbr = find(m, "pbrMetallicRoughness")) {
                const std::string ppath = dot(path, "pbrMetallicRoughness");
                texture(*pbr, "baseColorTexture", ppath, /*rendered*/ true);
                texture(*pbr, "metallicRoughnessTexture", ppath);
            }
            for (const char* key : {"normalTexture", "occlusionTexture", "emissiveTexture"}) texture(m, key, path);
            if (const json* mode = find(m, "alphaMode"); mode && mode->is_string() && *mode == "BLEND")
                out_.add(dot(path, "alphaMode"),
                         fmt::format("{} ignored: renders opaque", mode->get_ref<const std::string&>()));
            if (const json* e = find(m, "emissiveFactor"); e && e->is_array()) {
                bool lit = false;
                for (const json& c : *e) lit = lit || (c.is_number() && c.get<double>() != 0.0);
                if (lit) out_.add(dot(path, "emissiveFactor"), "emission ignored: surfaces do not emit light");
            }
        }
    }

    void meshes() {
        const json* meshes = find(root_, "meshes");
        if (!meshes) return;
        for (size_t m = 0; m < meshes->size(); ++m) {
            const json& prims = (*meshes)[m].at("primitives");
            for (size_t p = 0; p < prims.size(); ++p) {
                const std::string path = idx(dot(idx("meshes", m), "primitives"), p);
                if (const json* targets = find(prims[p], "targets"); targets && !targets->empty())
                    out_.add(dot(path, "targets"), "morph targets ignored: renders the base shape");
                const json& attrs = prims[p].at("attributes");
                for (auto it = attrs.begin(); it != attrs.end(); ++it)
                    if (it.key().rfind("COLOR_", 0) == 0)
                        out_.add(dot(path, "attributes." + it.key()),
                                 fmt::format("{} ignored: vertex colours are not rendered", it.key()));
            }
        }
    }

    void nodes() {
        const json* nodes = find(root_, "nodes");
        if (!nodes) return;
        for (size_t n = 0; n < nodes->size(); ++n)
            if (find((*nodes)[n], "skin") && find((*nodes)[n], "mesh"))
                out_.add(dot(idx("nodes", n), "skin"), "skin ignored: the mesh renders in the bind pose");
    }

    void animations() {
        const json* animations = find(root_, "animations");
        if (!animations) return;
        for (size_t a = 0; a < animations->size(); ++a) {
            const json& channels = (*animations)[a].at("channels");
            for (size_t c = 0; c < channels.size(); ++c)
                if (channels[c].at("target").at("path") == "weights")
                    out_.add(idx(dot(idx("animations", a), "channels"), c),
                             "morph target weights animation ignored: morph targets are not rendered");
        }
    }

    void scenes() {
        const size_t scenes = count(root_, "scenes");
        for (size_t s = 0; s < scenes; ++s)
            if (static_cast<int>(s) != sceneIndex_)
                out_.add(idx("scenes", s),
                         fmt::format("not rendered: tavs renders the file's scene, scenes[{}]", sceneIndex_));
    }

    // Every glTF property's `name` is a string (schema glTFChildOfRootProperty); rendering needs none.
    void names() {
        auto check = [&](const json* items, const std::string& base) {
            if (!items || !items->is_array()) return;
            for (size_t i = 0; i < items->size(); ++i)
                if (const json* name = find((*items)[i], "name"); name && !name->is_string())
                    out_.add(dot(idx(base, i), "name"),
                             fmt::format("expected a string, got {}; the name is ignored", name->type_name()));
        };
        for (const char* key : {"accessors", "animations", "buffers", "bufferViews", "cameras", "images", "materials",
                                "meshes", "nodes", "samplers", "scenes", "skins", "textures"})
            check(find(root_, key), key);
        if (const json* ext = find(root_, "extensions"))
            if (const json* lp = find(*ext, "KHR_lights_punctual"))
                check(find(*lp, "lights"), "KHR_lights_punctual.lights");
    }

    const json& root_;
    int sceneIndex_;
    WarningList& out_;
    std::set<std::string> seen_;
};

}  // namespace

bool extensionSupported(const std::string& name) {
    for (const char* e : kSupportedExtensions)
        if (name == e) return true;
    return false;
}

void listIgnoredFeatures(const json& root, int sceneIndex, WarningList& warnings) {
    IgnoredFeatures(root, sceneIndex, warnings).run();
}

}  // namespace tavs::scene
