#include "scene/accessor.h"

#include <cmath>
#include <cstring>

#include <fmt/format.h>
#include <tiny_gltf.h>

#include "scene/diagnostics.h"

namespace tavs::scene {
namespace {

constexpr size_t kMaxZeroElements = size_t(1) << 20;  // elements of an accessor without a bufferView

size_t componentBytes(int componentType) {
    switch (componentType) {
        case TINYGLTF_COMPONENT_TYPE_BYTE:
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return 1;
        case TINYGLTF_COMPONENT_TYPE_SHORT:
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return 2;
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
        case TINYGLTF_COMPONENT_TYPE_FLOAT: return 4;
        default: return 0;  // INT and DOUBLE are not valid glTF 2.0 accessor component types
    }
}

size_t componentCount(int type) {
    switch (type) {
        case TINYGLTF_TYPE_SCALAR: return 1;
        case TINYGLTF_TYPE_VEC2: return 2;
        case TINYGLTF_TYPE_VEC3: return 3;
        case TINYGLTF_TYPE_VEC4: return 4;
        case TINYGLTF_TYPE_MAT2: return 4;
        case TINYGLTF_TYPE_MAT3: return 9;
        case TINYGLTF_TYPE_MAT4: return 16;
        default: return 0;
    }
}

const char* typeName(int type) {
    switch (type) {
        case TINYGLTF_TYPE_SCALAR: return "SCALAR";
        case TINYGLTF_TYPE_VEC2: return "VEC2";
        case TINYGLTF_TYPE_VEC3: return "VEC3";
        case TINYGLTF_TYPE_VEC4: return "VEC4";
        case TINYGLTF_TYPE_MAT2: return "MAT2";
        case TINYGLTF_TYPE_MAT3: return "MAT3";
        case TINYGLTF_TYPE_MAT4: return "MAT4";
        default: return "?";
    }
}

std::string element(int accessor, const std::string& use) {
    return use.empty() ? accessorName(accessor) : fmt::format("{} ({})", accessorName(accessor), use);
}

}  // namespace

std::string accessorName(int accessor) { return fmt::format("accessors[{}]", accessor); }

AccessorLayout accessorLayout(const tinygltf::Model& model, int accessor, const std::string& file) {
    const std::string name = accessorName(accessor);
    if (accessor < 0 || static_cast<size_t>(accessor) >= model.accessors.size())
        failInput(file, name, fmt::format("index out of range ({} accessors)", model.accessors.size()));
    const tinygltf::Accessor& a = model.accessors[static_cast<size_t>(accessor)];
    if (a.sparse.isSparse) failInput(file, name, "sparse accessors are not supported");

    AccessorLayout out;
    out.count = a.count;
    out.componentType = a.componentType;
    out.type = a.type;
    out.normalized = a.normalized;
    out.componentSize = componentBytes(a.componentType);
    out.components = componentCount(a.type);
    if (out.componentSize == 0) failInput(file, name, fmt::format("invalid componentType {}", a.componentType));
    if (out.components == 0) failInput(file, name, "invalid type");
    if (a.count == 0) failInput(file, name, "count must be at least 1");
    const size_t elementSize = out.componentSize * out.components;  // <= 64, cannot overflow
    if (a.bufferView < 0) {
        // Spec 3.6.2.3: no bufferView means all zeros; the byte range is then empty. Nothing in the
        // file bounds the count then, so cap what a few bytes of JSON can make tavs allocate.
        if (a.count > kMaxZeroElements)
            failInput(file, name,
                      fmt::format("count {} without a bufferView (all zeros) exceeds the {} elements tavs reads",
                                  a.count, kMaxZeroElements));
        out.stride = elementSize;
        return out;
    }
    if (static_cast<size_t>(a.bufferView) >= model.bufferViews.size())
        failInput(file, name, fmt::format("bufferView {} out of range", a.bufferView));
    const std::string viewName = fmt::format("bufferViews[{}]", a.bufferView);
    const tinygltf::BufferView& view = model.bufferViews[static_cast<size_t>(a.bufferView)];
    if (view.buffer < 0 || static_cast<size_t>(view.buffer) >= model.buffers.size())
        failInput(file, viewName, fmt::format("buffer {} out of range", view.buffer));
    const std::vector<unsigned char>& buffer = model.buffers[static_cast<size_t>(view.buffer)].data;

    size_t viewEnd = 0;
    if (__builtin_add_overflow(view.byteOffset, view.byteLength, &viewEnd) || viewEnd > buffer.size())
        failInput(file, viewName,
                  fmt::format("byteOffset {} + byteLength {} exceeds buffers[{}] ({} bytes)", view.byteOffset,
                              view.byteLength, view.buffer, buffer.size()));

    out.stride = view.byteStride == 0 ? elementSize : view.byteStride;
    if (out.stride < elementSize)
        failInput(
            file, viewName,
            fmt::format("byteStride {} is smaller than the {}-byte elements of {}", out.stride, elementSize, name));
    // Spec 3.6.2.4: the accessor's offset into its view and into its buffer, and the stride, are
    // multiples of the component size; a misaligned accessor would read across component boundaries.
    if (a.byteOffset % out.componentSize != 0)
        failInput(file, name,
                  fmt::format("byteOffset {} is not a multiple of the component size ({} bytes)", a.byteOffset,
                              out.componentSize));
    // Unsigned wrap-around keeps the remainder: every component size divides 2^64.
    if ((view.byteOffset + a.byteOffset) % out.componentSize != 0)
        failInput(file, name,
                  fmt::format("{}.byteOffset {} + byteOffset {} is not a multiple of the component size ({} bytes)",
                              viewName, view.byteOffset, a.byteOffset, out.componentSize));
    if (out.stride % out.componentSize != 0)
        failInput(file, viewName,
                  fmt::format("byteStride {} is not a multiple of the component size ({} bytes) of {}", out.stride,
                              out.componentSize, name));
    // Spec 3.6.2.4: byteOffset + stride * (count - 1) + elementSize <= bufferView.byteLength.
    size_t span = 0, end = 0;
    if (__builtin_mul_overflow(out.stride, a.count - 1, &span) || __builtin_add_overflow(span, elementSize, &span) ||
        __builtin_add_overflow(span, a.byteOffset, &end) || end > view.byteLength)
        failInput(file, name,
                  fmt::format("byteOffset {} + count {} * stride {} exceeds {} ({} bytes)", a.byteOffset, a.count,
                              out.stride, viewName, view.byteLength));
    out.data = buffer.data() + view.byteOffset + a.byteOffset;
    return out;
}

void requireFloat(const tinygltf::Model& model, int accessor, int type, const std::string& file,
                  const std::string& use) {
    const AccessorLayout l = accessorLayout(model, accessor, file);
    if (l.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT || l.type != type || l.normalized)
        failInput(file, element(accessor, use),
                  fmt::format("expected float {}, got componentType {} {}{}", typeName(type), l.componentType,
                              typeName(l.type), l.normalized ? " normalized" : ""));
}

std::vector<glm::vec4> readFloats(const tinygltf::Model& model, int accessor, const std::string& file,
                                  const std::string& use) {
    const AccessorLayout l = accessorLayout(model, accessor, file);
    if (l.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT || l.components > 4)
        failInput(file, element(accessor, use), "expected a float SCALAR/VEC2/VEC3/VEC4 accessor");
    std::vector<glm::vec4> out(l.count, glm::vec4(0.0f));
    if (!l.data) return out;
    for (size_t i = 0; i < l.count; ++i) {
        float v[4] = {0, 0, 0, 0};
        std::memcpy(v, l.data + i * l.stride, l.components * sizeof(float));  // memcpy: may be unaligned
        for (size_t c = 0; c < l.components; ++c)
            if (!std::isfinite(v[c]))
                failInput(file, element(accessor, use), fmt::format("element {} is not finite", i));
        out[i] = glm::vec4(v[0], v[1], v[2], v[3]);
    }
    return out;
}

std::vector<glm::vec2> readTexcoords(const tinygltf::Model& model, int accessor, size_t vertexCount,
                                     const std::string& file, const std::string& use) {
    const AccessorLayout l = accessorLayout(model, accessor, file);
    const bool isFloat = l.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT && !l.normalized;
    const bool isUnorm = l.normalized && (l.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE ||
                                          l.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT);
    if (l.type != TINYGLTF_TYPE_VEC2 || !(isFloat || isUnorm))
        failInput(file, element(accessor, use),
                  fmt::format("expected VEC2 of float or normalized unsigned byte/short, got componentType {} {}{}",
                              l.componentType, typeName(l.type), l.normalized ? " normalized" : ""));
    if (l.count != vertexCount)
        failInput(file, element(accessor, use),
                  fmt::format("count {} differs from the POSITION count {}", l.count, vertexCount));
    std::vector<glm::vec2> out(l.count, glm::vec2(0.0f));
    if (!l.data) return out;
    for (size_t i = 0; i < l.count; ++i) {
        const unsigned char* p = l.data + i * l.stride;
        for (size_t c = 0; c < 2; ++c) {
            float v = 0.0f;
            if (isFloat) {
                std::memcpy(&v, p + 4 * c, 4);  // memcpy: may be unaligned
                if (!std::isfinite(v))
                    failInput(file, element(accessor, use), fmt::format("element {} is not finite", i));
            } else if (l.componentSize == 1) {
                v = float(p[c]) / 255.0f;
            } else {
                uint16_t u = 0;
                std::memcpy(&u, p + 2 * c, 2);
                v = float(u) / 65535.0f;
            }
            out[i][int(c)] = v;
        }
    }
    return out;
}

std::vector<uint32_t> readIndices(const tinygltf::Model& model, int accessor, size_t vertexCount,
                                  const std::string& file, const std::string& use) {
    const AccessorLayout l = accessorLayout(model, accessor, file);
    const bool unsignedType = l.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE ||
                              l.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT ||
                              l.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
    if (!unsignedType || l.type != TINYGLTF_TYPE_SCALAR || l.normalized)
        failInput(file, element(accessor, use),
                  fmt::format("indices must be unsigned byte/short/int SCALAR, got componentType {} {}",
                              l.componentType, typeName(l.type)));
    std::vector<uint32_t> out(l.count, 0u);
    if (l.data) {
        for (size_t i = 0; i < l.count; ++i) {
            const unsigned char* p = l.data + i * l.stride;
            uint32_t value = 0;
            if (l.componentSize == 1) {
                value = *p;
            } else if (l.componentSize == 2) {
                uint16_t v16 = 0;
                std::memcpy(&v16, p, 2);
                value = v16;
            } else {
                std::memcpy(&value, p, 4);
            }
            out[i] = value;
        }
    }
    for (size_t i = 0; i < out.size(); ++i)
        if (out[i] >= vertexCount)
            failInput(file, element(accessor, use),
                      fmt::format("index {} at position {} is out of range ({} vertices)", out[i], i, vertexCount));
    return out;
}

}  // namespace tavs::scene
