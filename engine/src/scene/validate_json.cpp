// Stage 1 of validation: the raw JSON (see validate.h). Property names and constraints follow the
// glTF 2.0 JSON schema (spec section 5, "Properties Reference").
#include <climits>
#include <cstdint>
#include <filesystem>
#include <initializer_list>
#include <string>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "scene/diagnostics.h"
#include "scene/gltf_container.h"
#include "scene/validate.h"

namespace tavs::scene {
namespace {

using nlohmann::json;

// tinygltf converts JSON recursively (extras -> tinygltf::Value); cap the depth so a hostile file
// cannot overflow the stack. Real glTF needs well under 20 levels.
constexpr size_t kMaxDepth = 64;

std::string idx(const std::string& base, size_t i) { return fmt::format("{}[{}]", base, i); }
std::string dot(const std::string& base, const char* key) { return base.empty() ? key : base + "." + key; }

const char* typeName(const json& v) { return v.type_name(); }

class JsonChecker {
public:
    JsonChecker(const json& root, const GltfSource& src) : root_(root), src_(src) {}

    void run();

private:
    [[noreturn]] void fail(const std::string& where, const std::string& what) const {
        failInput(src_.path, where, what);
    }

    static const json* find(const json& obj, const char* key) {
        auto it = obj.find(key);
        return it == obj.end() ? nullptr : &*it;
    }

    // Size of a top-level array (0 if absent); its type is checked by topArray().
    size_t count(const char* key) const {
        const json* v = find(root_, key);
        return (v && v->is_array()) ? v->size() : 0;
    }

    // `key` of `obj`, if present, must be an array of objects; returns it or nullptr.
    const json* objectArray(const json& obj, const char* key, const std::string& path, bool required = false) const {
        const json* v = find(obj, key);
        if (!v) {
            if (required) fail(dot(path, key), "required property is missing");
            return nullptr;
        }
        if (!v->is_array()) fail(dot(path, key), fmt::format("expected an array, got {}", typeName(*v)));
        for (size_t i = 0; i < v->size(); ++i)
            if (!(*v)[i].is_object())
                fail(idx(dot(path, key), i), fmt::format("expected an object, got {}", typeName((*v)[i])));
        return v;
    }

    const json* object(const json& obj, const char* key, const std::string& path, bool required = false) const {
        const json* v = find(obj, key);
        if (!v) {
            if (required) fail(dot(path, key), "required property is missing");
            return nullptr;
        }
        if (!v->is_object()) fail(dot(path, key), fmt::format("expected an object, got {}", typeName(*v)));
        return v;
    }

    // A glTF index (non-negative integer) into an array of `limit` elements called `target`.
    void checkIndexValue(const json& v, const std::string& path, size_t limit, const char* target) const {
        if (!v.is_number_integer())
            fail(path, fmt::format("expected an integer index, got {}", v.is_number() ? "a fraction" : typeName(v)));
        if (v.is_number_unsigned() ? false : v.get<int64_t>() < 0)
            fail(path, fmt::format("negative index {}", v.get<int64_t>()));
        const uint64_t value = v.get<uint64_t>();
        if (value >= limit) fail(path, fmt::format("index {} out of range ({} has {} elements)", value, target, limit));
    }

    void index(const json& obj, const char* key, const std::string& path, size_t limit, const char* target,
               bool required = false) const {
        const json* v = find(obj, key);
        if (!v) {
            if (required) fail(dot(path, key), "required property is missing");
            return;
        }
        checkIndexValue(*v, dot(path, key), limit, target);
    }

    void indexArray(const json& obj, const char* key, const std::string& path, size_t limit, const char* target) const {
        const json* v = find(obj, key);
        if (!v) return;
        if (!v->is_array()) fail(dot(path, key), fmt::format("expected an array of indices, got {}", typeName(*v)));
        for (size_t i = 0; i < v->size(); ++i) checkIndexValue((*v)[i], idx(dot(path, key), i), limit, target);
    }

    // Non-negative integer (byte offsets, lengths, counts); returns the value or `def` when absent.
    uint64_t unsignedInt(const json& obj, const char* key, const std::string& path, bool required, uint64_t def = 0,
                         uint64_t min = 0) const {
        const json* v = find(obj, key);
        if (!v) {
            if (required) fail(dot(path, key), "required property is missing");
            return def;
        }
        if (!v->is_number_unsigned())
            fail(dot(path, key),
                 fmt::format("expected a non-negative integer, got {}", v->is_number_integer() ? "a negative number"
                                                                        : v->is_number()       ? "a fraction"
                                                                                               : typeName(*v)));
        const uint64_t value = v->get<uint64_t>();
        if (value < min) fail(dot(path, key), fmt::format("must be at least {}, got {}", min, value));
        return value;
    }

    void integer(const json& obj, const char* key, const std::string& path, bool required) const {
        const json* v = find(obj, key);
        if (!v) {
            if (required) fail(dot(path, key), "required property is missing");
            return;
        }
        // tinygltf reads these as int; anything outside int would be silently truncated.
        if (!v->is_number_integer() || (v->is_number_unsigned() && v->get<uint64_t>() > INT_MAX) ||
            (!v->is_number_unsigned() && v->get<int64_t>() < INT_MIN))
            fail(dot(path, key), fmt::format("expected a 32-bit integer, got {}", typeName(*v)));
    }

    void number(const json& obj, const char* key, const std::string& path, bool required) const {
        const json* v = find(obj, key);
        if (!v) {
            if (required) fail(dot(path, key), "required property is missing");
            return;
        }
        if (!v->is_number()) fail(dot(path, key), fmt::format("expected a number, got {}", typeName(*v)));
    }

    // An array of exactly `n` numbers (n == 0: any length).
    void numberArray(const json& obj, const char* key, const std::string& path, size_t n) const {
        const json* v = find(obj, key);
        if (!v) return;
        if (!v->is_array()) fail(dot(path, key), fmt::format("expected an array of numbers, got {}", typeName(*v)));
        if (n != 0 && v->size() != n) fail(dot(path, key), fmt::format("expected {} numbers, got {}", n, v->size()));
        for (size_t i = 0; i < v->size(); ++i)
            if (!(*v)[i].is_number())
                fail(idx(dot(path, key), i), fmt::format("expected a number, got {}", typeName((*v)[i])));
    }

    // An optional number that must be > 0 when present.
    void positive(const json& obj, const char* key, const std::string& path) const {
        number(obj, key, path, false);
        const json* v = find(obj, key);
        if (v && !(v->get<double>() > 0.0)) fail(dot(path, key), fmt::format("must be positive, got {}", v->dump()));
    }

    const std::string* string(const json& obj, const char* key, const std::string& path, bool required) const {
        const json* v = find(obj, key);
        if (!v) {
            if (required) fail(dot(path, key), "required property is missing");
            return nullptr;
        }
        if (!v->is_string()) fail(dot(path, key), fmt::format("expected a string, got {}", typeName(*v)));
        return &v->get_ref<const std::string&>();
    }

    void boolean(const json& obj, const char* key, const std::string& path) const {
        const json* v = find(obj, key);
        if (v && !v->is_boolean()) fail(dot(path, key), fmt::format("expected a boolean, got {}", typeName(*v)));
    }

    void stringArray(const json& obj, const char* key) const {
        const json* v = find(obj, key);
        if (!v) return;
        if (!v->is_array()) fail(key, fmt::format("expected an array of strings, got {}", typeName(*v)));
        for (size_t i = 0; i < v->size(); ++i)
            if (!(*v)[i].is_string()) fail(idx(key, i), fmt::format("expected a string, got {}", typeName((*v)[i])));
    }

    void checkIndicesHaveView(const json& prim, const std::string& path) const;
    void checkDepth() const;
    void checkBuffers() const;
    void checkBufferSource(const json& buffer, const std::string& path, uint64_t byteLength) const;
    void checkAccessors() const;
    void checkMeshes() const;
    void checkNodes() const;
    void checkScenes() const;
    void checkCameras() const;
    void checkAnimations() const;
    void checkLights() const;
    void checkMaterials() const;
    void checkTextures() const;
    void checkIgnoredReferences() const;

    const json& root_;
    const GltfSource& src_;
    size_t lightCount_ = 0;
};

void JsonChecker::checkDepth() const {
    std::vector<std::pair<const json*, size_t>> stack{{&root_, 1}};
    while (!stack.empty()) {
        auto [v, depth] = stack.back();
        stack.pop_back();
        if (depth > kMaxDepth) fail("", fmt::format("JSON nested deeper than {} levels", kMaxDepth));
        if (v->is_structured())
            for (const json& child : *v) stack.emplace_back(&child, depth + 1);
    }
}

// Header prefixes tinygltf decodes as embedded base64 (tinygltf 2.7 IsDataURI); any other data URI
// it would try to open as a file.
constexpr const char* kDataUriHeaders[] = {"data:application/octet-stream;base64,",
                                           "data:application/gltf-buffer;base64,",
                                           "data:image/jpeg;base64,",
                                           "data:image/png;base64,",
                                           "data:image/bmp;base64,",
                                           "data:image/gif;base64,",
                                           "data:text/plain;base64,"};

bool isBase64Char(char c) {
    return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '+' || c == '/';
}

std::string percentDecode(const std::string& in) {
    auto hex = [](char c) -> int {
        if (c >= '0' && c <= '9') return c - '0';
        if (c >= 'a' && c <= 'f') return c - 'a' + 10;
        if (c >= 'A' && c <= 'F') return c - 'A' + 10;
        return -1;
    };
    std::string out;
    for (size_t i = 0; i < in.size(); ++i) {
        if (in[i] == '%' && i + 2 < in.size() && hex(in[i + 1]) >= 0 && hex(in[i + 2]) >= 0) {
            out += static_cast<char>(hex(in[i + 1]) * 16 + hex(in[i + 2]));
            i += 2;
        } else {
            out += in[i];
        }
    }
    return out;
}

void JsonChecker::checkBufferSource(const json& buffer, const std::string& path, uint64_t byteLength) const {
    const std::string* uri = string(buffer, "uri", path, false);
    if (!uri || uri->empty()) {
        // Spec 4.4.3.3: only a GLB's buffer may omit the uri; it then refers to the BIN chunk.
        if (!src_.binary) fail(path, "buffer has no uri (only a GLB buffer may omit it)");
        if (src_.binSize == 0) fail(path, "buffer refers to the GLB BIN chunk, but the file has none");
        if (byteLength > src_.binSize)
            fail(path, fmt::format("byteLength {} exceeds the GLB BIN chunk ({} bytes)", byteLength, src_.binSize));
        return;
    }
    if (uri->rfind("data:", 0) == 0) {
        for (const char* header : kDataUriHeaders) {
            const std::string_view h(header);
            if (uri->compare(0, h.size(), h) != 0) continue;
            size_t chars = 0;  // tinygltf's decoder stops at the first non-base64 character
            while (h.size() + chars < uri->size() && isBase64Char((*uri)[h.size() + chars])) ++chars;
            const uint64_t decoded = uint64_t(chars) * 3 / 4;
            if (decoded != byteLength)
                fail(path, fmt::format("data URI holds {} bytes but byteLength is {}", decoded, byteLength));
            return;
        }
        fail(path, "unsupported data URI (expected base64 with an octet-stream or gltf-buffer media type)");
    }
    namespace fs = std::filesystem;
    const std::string decoded = percentDecode(*uri);
    fs::path file(decoded);
    if (file.is_relative()) file = fs::path(src_.baseDir) / file;
    std::error_code ec;
    if (!fs::is_regular_file(file, ec))
        fail(path, fmt::format("external file '{}' not found (looked for '{}')", *uri, file.string()));
    const uint64_t size = fs::file_size(file, ec);
    if (ec) fail(path, fmt::format("cannot read the size of external file '{}'", *uri));
    // tinygltf requires an exact match (glTF validator: BUFFER_BYTE_LENGTH_MISMATCH).
    if (size != byteLength)
        fail(path, fmt::format("external file '{}' has {} bytes but byteLength is {}", *uri, size, byteLength));
}

void JsonChecker::checkBuffers() const {
    const json* buffers = objectArray(root_, "buffers", "");
    if (!buffers) return;
    for (size_t i = 0; i < buffers->size(); ++i) {
        const std::string path = idx("buffers", i);
        const uint64_t length = unsignedInt((*buffers)[i], "byteLength", path, true, 0, 1);
        checkBufferSource((*buffers)[i], path, length);
    }
    const json* views = objectArray(root_, "bufferViews", "");
    if (!views) return;
    for (size_t i = 0; i < views->size(); ++i) {
        const json& v = (*views)[i];
        const std::string path = idx("bufferViews", i);
        index(v, "buffer", path, buffers->size(), "buffers", true);
        unsignedInt(v, "byteOffset", path, false);
        unsignedInt(v, "byteLength", path, true, 0, 1);
        const uint64_t stride = unsignedInt(v, "byteStride", path, false);
        // Schema: byteStride in [4, 252] and (spec 3.6.2.4) a multiple of 4.
        if (v.contains("byteStride") && (stride < 4 || stride > 252 || stride % 4 != 0))
            fail(dot(path, "byteStride"), fmt::format("{} is not a multiple of 4 in [4, 252]", stride));
        // Schema enum: ARRAY_BUFFER or ELEMENT_ARRAY_BUFFER; anything else is not a glTF file.
        if (v.contains("target")) {
            const uint64_t target = unsignedInt(v, "target", path, false);
            if (target != 34962 && target != 34963)
                fail(dot(path, "target"), fmt::format("{} is neither 34962 (ARRAY_BUFFER) nor 34963 "
                                                      "(ELEMENT_ARRAY_BUFFER)",
                                                      target));
        }
    }
}

void JsonChecker::checkAccessors() const {
    const json* accessors = objectArray(root_, "accessors", "");
    if (!accessors) return;
    for (size_t i = 0; i < accessors->size(); ++i) {
        const json& a = (*accessors)[i];
        const std::string path = idx("accessors", i);
        if (a.contains("sparse")) fail(dot(path, "sparse"), "sparse accessors are not supported");
        index(a, "bufferView", path, count("bufferViews"), "bufferViews");
        unsignedInt(a, "byteOffset", path, false);
        const uint64_t ct = unsignedInt(a, "componentType", path, true);
        if (ct != 5120 && ct != 5121 && ct != 5122 && ct != 5123 && ct != 5125 && ct != 5126)
            fail(dot(path, "componentType"), fmt::format("invalid component type {}", ct));
        unsignedInt(a, "count", path, true, 0, 1);
        const std::string* type = string(a, "type", path, true);
        static const char* kTypes[] = {"SCALAR", "VEC2", "VEC3", "VEC4", "MAT2", "MAT3", "MAT4"};
        bool known = false;
        for (const char* t : kTypes) known = known || *type == t;
        if (!known) fail(dot(path, "type"), fmt::format("invalid accessor type '{}'", *type));
        boolean(a, "normalized", path);
        numberArray(a, "min", path, 0);
        numberArray(a, "max", path, 0);
    }
}

// What tavs renders of a material: base colour factor and texture (with KHR_texture_transform), alpha mode
// and cutoff. tavs reads TEXCOORD_0 and TEXCOORD_1, so a base-colour texture on another set is refused.
void JsonChecker::checkMaterials() const {
    const json* materials = objectArray(root_, "materials", "");
    if (!materials) return;
    for (size_t i = 0; i < materials->size(); ++i) {
        const json& m = (*materials)[i];
        const std::string path = idx("materials", i);
        if (const std::string* mode = string(m, "alphaMode", path, false))
            if (*mode != "OPAQUE" && *mode != "MASK" && *mode != "BLEND")
                fail(dot(path, "alphaMode"), fmt::format("'{}' is not OPAQUE, MASK or BLEND", *mode));
        number(m, "alphaCutoff", path, false);
        if (const json* c = find(m, "alphaCutoff"); c && !(c->get<double>() >= 0.0))
            fail(dot(path, "alphaCutoff"), fmt::format("must be at least 0, got {}", c->dump()));
        const json* pbr = object(m, "pbrMetallicRoughness", path);
        if (!pbr) continue;
        const std::string ppath = dot(path, "pbrMetallicRoughness");
        numberArray(*pbr, "baseColorFactor", ppath, 4);
        const json* info = object(*pbr, "baseColorTexture", ppath);
        if (!info) continue;
        const std::string ipath = dot(ppath, "baseColorTexture");
        auto texCoordSet = [&](const json& owner, const std::string& ownerPath) {
            if (find(owner, "texCoord") && unsignedInt(owner, "texCoord", ownerPath, false) > 1)
                fail(dot(ownerPath, "texCoord"), fmt::format("TEXCOORD_{}: tavs reads TEXCOORD_0 and TEXCOORD_1 only",
                                                             owner.at("texCoord").dump()));
        };
        texCoordSet(*info, ipath);
        const json* ext = object(*info, "extensions", ipath);
        const json* tt = ext ? object(*ext, "KHR_texture_transform", dot(ipath, "extensions")) : nullptr;
        if (!tt) continue;
        const std::string tpath = dot(dot(ipath, "extensions"), "KHR_texture_transform");
        numberArray(*tt, "offset", tpath, 2);
        number(*tt, "rotation", tpath, false);
        numberArray(*tt, "scale", tpath, 2);
        texCoordSet(*tt, tpath);
    }
}

// Samplers' filter and wrap enums (spec 5.26), and images' source: exactly one of uri and bufferView, a
// bufferView image with its mimeType, and only the image types glTF 2.0 defines.
void JsonChecker::checkTextures() const {
    if (const json* samplers = objectArray(root_, "samplers", ""))
        for (size_t i = 0; i < samplers->size(); ++i) {
            const json& s = (*samplers)[i];
            const std::string path = idx("samplers", i);
            auto oneOf = [&](const char* key, std::initializer_list<uint64_t> allowed) {
                if (!find(s, key)) return;
                const uint64_t v = unsignedInt(s, key, path, false);
                for (uint64_t a : allowed)
                    if (v == a) return;
                fail(dot(path, key), fmt::format("{} is not a glTF {} value", v, key));
            };
            oneOf("magFilter", {9728, 9729});
            oneOf("minFilter", {9728, 9729, 9984, 9985, 9986, 9987});
            oneOf("wrapS", {33071, 33648, 10497});
            oneOf("wrapT", {33071, 33648, 10497});
        }
    if (const json* images = objectArray(root_, "images", ""))
        for (size_t i = 0; i < images->size(); ++i) {
            const json& im = (*images)[i];
            const std::string path = idx("images", i);
            const bool hasUri = find(im, "uri") != nullptr, hasView = find(im, "bufferView") != nullptr;
            if (hasUri == hasView) fail(path, "an image has exactly one of uri and bufferView");
            const std::string* mime = string(im, "mimeType", path, false);
            if (hasView && !mime) fail(dot(path, "mimeType"), "required with bufferView");
            if (mime && *mime != "image/png" && *mime != "image/jpeg")
                fail(dot(path, "mimeType"), fmt::format("'{}' is not image/png or image/jpeg", *mime));
        }
}

// Properties tavs does not render (skins, texture references of other slots) are still range-checked: an
// out-of-range index makes the file invalid glTF. Names of any type are left to listIgnoredFeatures.
void JsonChecker::checkIgnoredReferences() const {
    if (const json* textures = find(root_, "textures"))
        for (size_t i = 0; i < textures->size(); ++i) {
            index((*textures)[i], "sampler", idx("textures", i), count("samplers"), "samplers");
            index((*textures)[i], "source", idx("textures", i), count("images"), "images");
        }
    if (const json* images = find(root_, "images"))
        for (size_t i = 0; i < images->size(); ++i) {
            index((*images)[i], "bufferView", idx("images", i), count("bufferViews"), "bufferViews");
            string((*images)[i], "uri", idx("images", i), false);
            string((*images)[i], "mimeType", idx("images", i), false);
        }
    if (const json* skins = find(root_, "skins"))
        for (size_t i = 0; i < skins->size(); ++i) {
            index((*skins)[i], "inverseBindMatrices", idx("skins", i), count("accessors"), "accessors");
            index((*skins)[i], "skeleton", idx("skins", i), count("nodes"), "nodes");
        }
    const json* materials = find(root_, "materials");
    if (!materials) return;
    // A texture reference is not rendered: an integer that names no texture is reported by
    // listIgnoredFeatures (ignored_features.h); only a shape tinygltf cannot parse is an error.
    auto textureInfo = [&](const json& owner, const char* key, const std::string& path) {
        if (const json* info = object(owner, key, path)) integer(*info, "index", dot(path, key), true);
    };
    for (size_t i = 0; i < materials->size(); ++i) {
        const json& m = (*materials)[i];
        const std::string path = idx("materials", i);
        for (const char* key : {"normalTexture", "occlusionTexture", "emissiveTexture"}) textureInfo(m, key, path);
        if (const json* pbr = find(m, "pbrMetallicRoughness"))
            for (const char* key : {"baseColorTexture", "metallicRoughnessTexture"})
                textureInfo(*pbr, key, dot(path, "pbrMetallicRoughness"));
    }
}

void JsonChecker::checkMeshes() const {
    const json* meshes = objectArray(root_, "meshes", "");
    if (!meshes) return;
    const size_t accessors = count("accessors");
    for (size_t m = 0; m < meshes->size(); ++m) {
        const std::string mpath = idx("meshes", m);
        const json* prims = objectArray((*meshes)[m], "primitives", mpath, true);
        if (prims->empty()) fail(dot(mpath, "primitives"), "mesh has no primitives");
        for (size_t p = 0; p < prims->size(); ++p) {
            const json& prim = (*prims)[p];
            const std::string path = idx(dot(mpath, "primitives"), p);
            const json* attrs = object(prim, "attributes", path, true);
            for (auto it = attrs->begin(); it != attrs->end(); ++it)
                checkIndexValue(it.value(), dot(path, "attributes") + "." + it.key(), accessors, "accessors");
            index(prim, "indices", path, accessors, "accessors");
            checkIndicesHaveView(prim, path);
            index(prim, "material", path, count("materials"), "materials");
            integer(prim, "mode", path, false);
            // Morph targets are ignored, but tinygltf parses them; keep them well-formed.
            if (const json* targets = objectArray(prim, "targets", path))
                for (size_t t = 0; t < targets->size(); ++t)
                    for (auto it = (*targets)[t].begin(); it != (*targets)[t].end(); ++it)
                        checkIndexValue(it.value(), idx(dot(path, "targets"), t) + "." + it.key(), accessors,
                                        "accessors");
        }
        numberArray((*meshes)[m], "weights", mpath, 0);
    }
}

// Spec 3.6.2.3 allows an accessor without a bufferView (all zeros), but as indices it makes every
// triangle degenerate, and tinygltf 2.7 refuses it with a message that names no property.
void JsonChecker::checkIndicesHaveView(const json& prim, const std::string& path) const {
    const json* indices = find(prim, "indices");
    if (!indices) return;
    const json& accessor = root_.at("accessors").at(indices->get<size_t>());
    if (!accessor.contains("bufferView"))
        fail(dot(path, "indices"), fmt::format("accessors[{}] has no bufferView (all-zero indices draw nothing); "
                                               "index accessors without data are not supported",
                                               indices->get<size_t>()));
}

void JsonChecker::checkNodes() const {
    const json* nodes = objectArray(root_, "nodes", "");
    if (!nodes) return;
    for (size_t i = 0; i < nodes->size(); ++i) {
        const json& n = (*nodes)[i];
        const std::string path = idx("nodes", i);
        index(n, "mesh", path, count("meshes"), "meshes");
        index(n, "camera", path, count("cameras"), "cameras");
        index(n, "skin", path, count("skins"), "skins");
        indexArray(n, "children", path, nodes->size(), "nodes");
        numberArray(n, "translation", path, 3);
        numberArray(n, "rotation", path, 4);
        numberArray(n, "scale", path, 3);
        numberArray(n, "matrix", path, 16);
        numberArray(n, "weights", path, 0);
        // Spec 5.25: a node has either a matrix or TRS; tinygltf would silently drop the TRS.
        if (n.contains("matrix") && (n.contains("translation") || n.contains("rotation") || n.contains("scale")))
            fail(path, "has both matrix and translation/rotation/scale");
        if (const json* ext = object(n, "extensions", path))
            if (const json* lp = object(*ext, "KHR_lights_punctual", dot(path, "extensions")))
                index(*lp, "light", dot(path, "extensions.KHR_lights_punctual"), lightCount_,
                      "KHR_lights_punctual.lights", true);
    }
}

void JsonChecker::checkScenes() const {
    const json* scenes = objectArray(root_, "scenes", "");
    index(root_, "scene", "", scenes ? scenes->size() : 0, "scenes");
    if (!scenes) return;
    for (size_t i = 0; i < scenes->size(); ++i)
        indexArray((*scenes)[i], "nodes", idx("scenes", i), count("nodes"), "nodes");
}

void JsonChecker::checkCameras() const {
    const json* cameras = objectArray(root_, "cameras", "");
    if (!cameras) return;
    for (size_t i = 0; i < cameras->size(); ++i) {
        const json& c = (*cameras)[i];
        const std::string path = idx("cameras", i);
        const std::string* type = string(c, "type", path, true);
        if (*type == "perspective") {
            const json* p = object(c, "perspective", path, true);
            const std::string ppath = dot(path, "perspective");
            number(*p, "yfov", ppath, true);
            number(*p, "znear", ppath, true);
            // Schema: zfar and aspectRatio, when present, are > 0. tinygltf reads an absent one as 0,
            // so an explicit 0 must be refused here, before it is indistinguishable.
            positive(*p, "zfar", ppath);
            positive(*p, "aspectRatio", ppath);
        } else if (*type == "orthographic") {
            object(c, "orthographic", path, true);  // refused later, and only if a node uses it
        } else {
            fail(dot(path, "type"), fmt::format("unknown camera type '{}'", *type));
        }
    }
}

void JsonChecker::checkAnimations() const {
    const json* animations = objectArray(root_, "animations", "");
    if (!animations) return;
    for (size_t a = 0; a < animations->size(); ++a) {
        const json& anim = (*animations)[a];
        const std::string apath = idx("animations", a);
        const json* samplers = objectArray(anim, "samplers", apath, true);
        const json* channels = objectArray(anim, "channels", apath, true);
        for (size_t s = 0; s < samplers->size(); ++s) {
            const std::string path = idx(dot(apath, "samplers"), s);
            index((*samplers)[s], "input", path, count("accessors"), "accessors", true);
            index((*samplers)[s], "output", path, count("accessors"), "accessors", true);
            if (const std::string* interp = string((*samplers)[s], "interpolation", path, false))
                if (*interp != "LINEAR" && *interp != "STEP" && *interp != "CUBICSPLINE")
                    fail(dot(path, "interpolation"), fmt::format("unknown interpolation '{}'", *interp));
        }
        for (size_t c = 0; c < channels->size(); ++c) {
            const std::string path = idx(dot(apath, "channels"), c);
            index((*channels)[c], "sampler", path, samplers->size(), "samplers", true);
            const json* target = object((*channels)[c], "target", path, true);
            const std::string tpath = dot(path, "target");
            // Spec: target.node is optional (an extension may supply the target); we need it.
            index(*target, "node", tpath, count("nodes"), "nodes", true);
            const std::string* p = string(*target, "path", tpath, true);
            if (*p != "translation" && *p != "rotation" && *p != "scale" && *p != "weights")
                fail(dot(tpath, "path"), fmt::format("unknown target path '{}'", *p));
        }
    }
}

void JsonChecker::checkLights() const {
    const json* ext = object(root_, "extensions", "");
    if (!ext) return;
    const json* lp = object(*ext, "KHR_lights_punctual", "extensions");
    if (!lp) return;
    const json* lights = objectArray(*lp, "lights", "KHR_lights_punctual", true);
    for (size_t i = 0; i < lights->size(); ++i) {
        const json& l = (*lights)[i];
        const std::string path = idx("KHR_lights_punctual.lights", i);
        const std::string* type = string(l, "type", path, true);
        if (*type != "spot" && *type != "directional" && *type != "point")
            fail(dot(path, "type"), fmt::format("unknown light type '{}'", *type));
        numberArray(l, "color", path, 3);
        number(l, "intensity", path, false);
        number(l, "range", path, false);
        if (*type == "spot") {
            const json* spot = object(l, "spot", path, false);
            if (spot) {
                number(*spot, "innerConeAngle", dot(path, "spot"), false);
                number(*spot, "outerConeAngle", dot(path, "spot"), false);
            }
        }
    }
}

void JsonChecker::run() {
    if (!root_.is_object()) fail("", fmt::format("top level is {}, expected a JSON object", typeName(root_)));
    checkDepth();
    const json* asset = object(root_, "asset", "", true);
    string(*asset, "version", "asset", true);
    string(*asset, "minVersion", "asset", false);
    stringArray(root_, "extensionsUsed");
    stringArray(root_, "extensionsRequired");
    // Before anything else: a file of another glTF version, or one that needs an extension tavs does
    // not implement (Draco, meshopt, ...), would otherwise fail later on data it cannot read.
    validateAssetHeader(root_, src_);
    // Top-level arrays we do not interpret must still be arrays of objects for tinygltf.
    for (const char* key : {"images", "textures", "samplers", "skins"}) objectArray(root_, key, "");
    // Skins are not used, but tinygltf refuses one without joints with no detail: name it here.
    if (const json* skins = find(root_, "skins"))
        for (size_t i = 0; i < skins->size(); ++i) {
            if (!find((*skins)[i], "joints")) fail(dot(idx("skins", i), "joints"), "required property is missing");
            indexArray((*skins)[i], "joints", idx("skins", i), count("nodes"), "nodes");
        }
    if (const json* ext = find(root_, "extensions"); ext && ext->is_object())
        if (const json* lp = find(*ext, "KHR_lights_punctual"); lp && lp->is_object())
            if (const json* lights = find(*lp, "lights"); lights && lights->is_array()) lightCount_ = lights->size();
    checkLights();
    checkBuffers();
    checkAccessors();
    checkMaterials();
    checkTextures();
    checkMeshes();
    checkCameras();
    checkNodes();
    checkScenes();
    checkAnimations();
    checkIgnoredReferences();
}

}  // namespace

void validateJson(const json& root, const GltfSource& src) { JsonChecker(root, src).run(); }

}  // namespace tavs::scene
