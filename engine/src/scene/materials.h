// The parts of glTF materials tavs renders (spec 3.9): base colour factor and texture (texCoord 0/1,
// its sampler and image, KHR_texture_transform), alphaMode and alphaCutoff, and the primitives'
// TEXCOORD_0 / TEXCOORD_1. Images are decoded only when a base-colour texture uses them.
//
// Use: construct before tinygltf parses the file and install imageLoader() as its image callback (it
// keeps the bytes of the images that are used: a file next to the glTF, or a data: URI); then
// apply() per primitive, and images() for Scene::images. GLB bufferView images are read from the
// parsed buffers with a bounds check (tinygltf does not check that view's range).
#pragma once
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "scene/scene.h"

namespace tinygltf {
class Model;
struct Primitive;
struct Image;
}  // namespace tinygltf

namespace tavs::scene {

struct GltfSource;

class MaterialLoader {
public:
    // The JSON must have passed validateJson (types, shapes and index ranges).
    MaterialLoader(const nlohmann::json& root, const GltfSource& src);

    using ImageCallback = bool (*)(tinygltf::Image*, const int, std::string*, std::string*, int, int,
                                   const unsigned char*, int, void*);
    static ImageCallback imageLoader();  // with `this` as its user data

    // Texture coordinates, base colour, texture and alpha of one primitive (mesh.positions loaded).
    void apply(const tinygltf::Model& model, const tinygltf::Primitive& prim, Mesh& mesh, const std::string& primName);

    std::vector<Image> takeImages() { return std::move(images_); }

    // From the image callback: the bytes tinygltf read for image `index` from its uri.
    void keepUriBytes(const tinygltf::Image& image, int index, const unsigned char* bytes, int size);

    static constexpr uint32_t kMaxTextureSize = 8192;  // texels per side

private:
    uint32_t sceneImage(const tinygltf::Model& model, size_t gltfImage);
    const nlohmann::json& root_;
    const GltfSource& src_;
    std::vector<bool> used_;                                 // per glTF image: a base-colour texture uses it
    std::map<size_t, std::vector<unsigned char>> uriBytes_;  // glTF image -> bytes tinygltf read from its uri
    std::map<size_t, uint32_t> loaded_;                      // glTF image -> index into images_
    std::vector<Image> images_;
};

}  // namespace tavs::scene
