// Bounds-checked access to glTF accessor data (glTF 2.0 spec 3.6.2 "Accessors"). tinygltf does not
// check any of these ranges, so every read goes through accessorLayout(), which proves with
// overflow-safe arithmetic that all `count` elements lie inside the bufferView and the buffer.
#pragma once
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace tinygltf {
class Model;
}

namespace tavs::scene {

struct AccessorLayout {
    const unsigned char* data = nullptr;  // first element; nullptr: no bufferView (all zeros, spec 3.6.2.3)
    size_t count = 0;
    size_t stride = 0;         // bytes between elements
    size_t components = 0;     // 1 (SCALAR) .. 16 (MAT4)
    size_t componentSize = 0;  // bytes
    int componentType = 0;     // TINYGLTF_COMPONENT_TYPE_*
    int type = 0;              // TINYGLTF_TYPE_*
    bool normalized = false;
};

// "accessors[i]" for messages.
std::string accessorName(int accessor);

// Throws BadInput naming the accessor / bufferView when any byte of the accessor lies outside its
// bufferView or buffer, or the stride is smaller than an element.
AccessorLayout accessorLayout(const tinygltf::Model& model, int accessor, const std::string& file);

// Throws unless the accessor is non-normalized float of `type` (TINYGLTF_TYPE_VEC3 ...). `use` says what
// the accessor is used for (e.g. "meshes[0].primitives[0].attributes.POSITION").
void requireFloat(const tinygltf::Model& model, int accessor, int type, const std::string& file,
                  const std::string& use);

// Float accessor (validated with requireFloat), components into xyzw (unused ones 0). Throws on NaN/Inf.
std::vector<glm::vec4> readFloats(const tinygltf::Model& model, int accessor, const std::string& file,
                                  const std::string& use);

// TEXCOORD_n accessor (spec 3.7.2.1): VEC2 of float, or of normalized unsigned byte / short (mapped to
// [0, 1]), with `vertexCount` elements. Throws on any other layout or count, and on NaN/Inf.
std::vector<glm::vec2> readTexcoords(const tinygltf::Model& model, int accessor, size_t vertexCount,
                                     const std::string& file, const std::string& use);

// Index accessor: SCALAR u8/u16/u32, not normalized. Throws on an index >= vertexCount.
std::vector<uint32_t> readIndices(const tinygltf::Model& model, int accessor, size_t vertexCount,
                                  const std::string& file, const std::string& use);

}  // namespace tavs::scene
