#include "scene/materials.h"

#include <cmath>

#include <fmt/format.h>
#include <tiny_gltf.h>

#include "scene/accessor.h"
#include "scene/diagnostics.h"
#include "scene/gltf_container.h"
#include "scene/image_decode.h"

namespace tavs::scene {
namespace {

using nlohmann::json;

const json* member(const json& obj, const char* key) {
    auto it = obj.find(key);
    return it == obj.end() ? nullptr : &*it;
}

// materials[m].pbrMetallicRoughness.baseColorTexture, or nullptr.
// The material's baseColorTexture, or null: none, or a reference that names no texture (such as -1; the
// loader's warnings report it, ignored_features.cpp, and the material renders with its factor).
const json* baseColorInfo(const json& root, const json& material) {
    const json* pbr = member(material, "pbrMetallicRoughness");
    const json* info = pbr ? member(*pbr, "baseColorTexture") : nullptr;
    if (!info) return nullptr;
    const json& index = info->at("index");  // an integer: validateJson
    const json* textures = member(root, "textures");
    const bool names = index.is_number_unsigned() && textures && index.get<uint64_t>() < textures->size();
    return names ? info : nullptr;
}

Wrap wrapMode(const json& sampler, const char* key) {
    switch (sampler.value(key, uint64_t(10497))) {
        case 33071: return Wrap::ClampToEdge;
        case 33648: return Wrap::MirroredRepeat;
        default: return Wrap::Repeat;
    }
}

// Spec 5.26 enums (validated): 9728 NEAREST, 9729 LINEAR, 9984..9987 {NEAREST,LINEAR}_MIPMAP_{NEAREST,LINEAR}.
Sampler readSampler(const json& s) {
    Sampler out;
    out.mag = s.value("magFilter", uint64_t(9729)) == 9728 ? Filter::Nearest : Filter::Linear;
    switch (s.value("minFilter", uint64_t(9987))) {
        case 9728: out.min = Filter::Nearest, out.mip = MipFilter::None; break;
        case 9729: out.min = Filter::Linear, out.mip = MipFilter::None; break;
        case 9984: out.min = Filter::Nearest, out.mip = MipFilter::Nearest; break;
        case 9985: out.min = Filter::Linear, out.mip = MipFilter::Nearest; break;
        case 9986: out.min = Filter::Nearest, out.mip = MipFilter::Linear; break;
        default: out.min = Filter::Linear, out.mip = MipFilter::Linear; break;
    }
    out.wrapS = wrapMode(s, "wrapS");
    out.wrapT = wrapMode(s, "wrapT");
    return out;
}

// KHR_texture_transform: uv' = T(offset) * R(rotation) * S(scale) * (uv, 1), with the extension's
// rotation matrix [cos sin; -sin cos] (row-major in its specification; glm is column-major).
glm::mat3 uvTransform(const json& tt) {
    const json* o = member(tt, "offset");
    const json* s = member(tt, "scale");
    const float r = tt.value("rotation", 0.0f);
    const glm::vec2 offset = o ? glm::vec2((*o)[0].get<float>(), (*o)[1].get<float>()) : glm::vec2(0.0f);
    const glm::vec2 scale = s ? glm::vec2((*s)[0].get<float>(), (*s)[1].get<float>()) : glm::vec2(1.0f);
    glm::mat3 t(1.0f), rot(1.0f), sc(1.0f);
    t[2] = glm::vec3(offset, 1.0f);
    rot[0] = glm::vec3(std::cos(r), -std::sin(r), 0.0f);
    rot[1] = glm::vec3(std::sin(r), std::cos(r), 0.0f);
    sc[0][0] = scale.x;
    sc[1][1] = scale.y;
    return t * rot * sc;
}

}  // namespace

MaterialLoader::MaterialLoader(const json& root, const GltfSource& src) : root_(root), src_(src) {
    const json* images = member(root, "images");
    used_.assign(images ? images->size() : 0, false);
    const json* materials = member(root, "materials");
    const json* textures = member(root, "textures");
    if (!materials || !textures) return;
    for (const json& m : *materials)
        if (const json* info = baseColorInfo(root_, m)) {
            const json& tex = (*textures)[info->at("index").get<size_t>()];
            if (const json* source = member(tex, "source")) used_[source->get<size_t>()] = true;
        }
}

namespace {

bool collectImageBytes(tinygltf::Image* image, const int index, std::string*, std::string*, int, int,
                       const unsigned char* bytes, int size, void* user) {
    auto* loader = static_cast<MaterialLoader*>(user);
    loader->keepUriBytes(*image, index, bytes, size);
    return true;  // never fails the parse: a missing or broken image is reported where it is used
}

}  // namespace

void MaterialLoader::keepUriBytes(const tinygltf::Image& image, int index, const unsigned char* bytes, int size) {
    // bufferView images are read after parsing, with a bounds check.
    if (index < 0 || size_t(index) >= used_.size() || !used_[size_t(index)] || image.bufferView >= 0 || size <= 0)
        return;
    uriBytes_[size_t(index)].assign(bytes, bytes + size);
}

MaterialLoader::ImageCallback MaterialLoader::imageLoader() { return collectImageBytes; }

uint32_t MaterialLoader::sceneImage(const tinygltf::Model& model, size_t gltfImage) {
    if (auto it = loaded_.find(gltfImage); it != loaded_.end()) return it->second;
    const std::string& file = src_.path;
    const std::string name = fmt::format("images[{}]", gltfImage);
    const json& im = root_.at("images").at(gltfImage);
    const unsigned char* data = nullptr;
    size_t size = 0;
    if (const json* view = member(im, "bufferView")) {
        const size_t vi = view->get<size_t>();
        const tinygltf::BufferView& bv = model.bufferViews[vi];
        const std::string vname = fmt::format("bufferViews[{}]", vi);
        if (bv.buffer < 0 || size_t(bv.buffer) >= model.buffers.size())
            failInput(file, vname, fmt::format("buffer {} out of range", bv.buffer));
        const std::vector<unsigned char>& buffer = model.buffers[size_t(bv.buffer)].data;
        size_t end = 0;
        if (__builtin_add_overflow(bv.byteOffset, bv.byteLength, &end) || end > buffer.size())
            failInput(file, vname,
                      fmt::format("byteOffset {} + byteLength {} exceeds buffers[{}] ({} bytes)", bv.byteOffset,
                                  bv.byteLength, bv.buffer, buffer.size()));
        data = buffer.data() + bv.byteOffset;
        size = bv.byteLength;
    } else {
        auto it = uriBytes_.find(gltfImage);
        const std::string& uri = im.at("uri").get_ref<const std::string&>();
        if (it == uriBytes_.end()) {
            if (uri.rfind("data:", 0) == 0)
                failInput(file, name, "data URI is not base64 image/png or image/jpeg data");
            failInput(file, name, fmt::format("cannot read '{}' (relative to {})", oneLine(uri, 200), src_.baseDir));
        }
        data = it->second.data();
        size = it->second.size();
    }
    const std::string actual = imageMimeType(data, size);
    if (const json* mime = member(im, "mimeType"); mime && !actual.empty() && mime->get<std::string>() != actual)
        failInput(file, name, fmt::format("mimeType is {}, but the data is {}", mime->get<std::string>(), actual));
    std::string error;
    std::optional<DecodedImage> decoded = decodeImage(data, size, kMaxTextureSize, error);
    if (!decoded) failInput(file, name, error);
    Image image;
    image.name = im.value("name", name);
    image.width = decoded->width;
    image.height = decoded->height;
    image.rgba = std::move(decoded->rgba);
    uriBytes_.erase(gltfImage);
    const auto index = uint32_t(images_.size());
    images_.push_back(std::move(image));
    loaded_[gltfImage] = index;
    return index;
}

void MaterialLoader::apply(const tinygltf::Model& model, const tinygltf::Primitive& prim, Mesh& mesh,
                           const std::string& primName) {
    const std::string& file = src_.path;
    for (uint32_t set = 0; set < 2; ++set) {
        const std::string attr = fmt::format("TEXCOORD_{}", set);
        if (auto it = prim.attributes.find(attr); it != prim.attributes.end())
            mesh.texcoords[set] =
                readTexcoords(model, it->second, mesh.positions.size(), file, primName + ".attributes." + attr);
    }
    if (prim.material < 0) return;
    const auto mi = size_t(prim.material);
    const std::vector<double>& c = model.materials[mi].pbrMetallicRoughness.baseColorFactor;
    mesh.baseColor = glm::vec4(float(c[0]), float(c[1]), float(c[2]), float(c[3]));
    const json& m = root_.at("materials").at(mi);
    const std::string mode = m.value("alphaMode", std::string("OPAQUE"));
    mesh.alphaMode = mode == "MASK" ? AlphaMode::Mask : mode == "BLEND" ? AlphaMode::Blend : AlphaMode::Opaque;
    mesh.alphaCutoff = m.value("alphaCutoff", 0.5f);
    const json* info = baseColorInfo(root_, m);
    if (!info) return;
    const std::string infoName = fmt::format("materials[{}].pbrMetallicRoughness.baseColorTexture", mi);
    TextureRef ref;
    ref.texCoord = info->value("texCoord", 0u);
    if (const json* ext = member(*info, "extensions"))
        if (const json* tt = member(*ext, "KHR_texture_transform")) {
            ref.uvTransform = uvTransform(*tt);
            ref.texCoord = tt->value("texCoord", ref.texCoord);  // the extension's texCoord overrides
        }
    if (mesh.texcoords[ref.texCoord].empty())
        failInput(file, primName,
                  fmt::format("{} reads TEXCOORD_{}, which the primitive does not have", infoName, ref.texCoord));
    const auto ti = info->at("index").get<size_t>();
    const json& tex = root_.at("textures").at(ti);
    const json* source = member(tex, "source");
    if (!source) failInput(file, fmt::format("textures[{}]", ti), "no source image (tavs reads PNG and JPEG images)");
    if (const json* s = member(tex, "sampler")) ref.sampler = readSampler(root_.at("samplers").at(s->get<size_t>()));
    ref.image = sceneImage(model, source->get<size_t>());
    mesh.baseColorTexture = ref;
}

}  // namespace tavs::scene
