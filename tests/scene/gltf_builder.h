// Test helper: builds glTF files in code (JSON with nlohmann, binary data as a base64 data URI, an
// external .bin or a GLB BIN chunk) so each test states exactly the input it feeds the loader.
#pragma once
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/error.h"
#include "scene/gltf_loader.h"

namespace tavs::scene::test {

using nlohmann::json;

enum class Container { DataUri, ExternalBin, Glb };

inline std::string base64(const std::vector<unsigned char>& data) {
    static const char* kAlphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    size_t i = 0;
    for (; i + 2 < data.size(); i += 3) {
        const uint32_t v = (uint32_t(data[i]) << 16) | (uint32_t(data[i + 1]) << 8) | data[i + 2];
        for (int s = 18; s >= 0; s -= 6) out += kAlphabet[(v >> s) & 63];
    }
    if (i + 1 == data.size()) {
        const uint32_t v = uint32_t(data[i]) << 16;
        out += kAlphabet[(v >> 18) & 63];
        out += kAlphabet[(v >> 12) & 63];
        out += "==";
    } else if (i + 2 == data.size()) {
        const uint32_t v = (uint32_t(data[i]) << 16) | (uint32_t(data[i + 1]) << 8);
        out += kAlphabet[(v >> 18) & 63];
        out += kAlphabet[(v >> 12) & 63];
        out += kAlphabet[(v >> 6) & 63];
        out += '=';
    }
    return out;
}

// A fresh directory per test: <tmp>/tavs_scene_tests/<build>/<suite>.<test>/, where <build> is a hash
// of this test binary's path, so that runs from several build folders (the normal build and the
// sanitizer build, or other checkouts on the machine) never share files.
inline std::string testDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    const std::filesystem::path dir =
        std::filesystem::temp_directory_path() / "tavs_scene_tests" /
        std::to_string(std::hash<std::string>{}(std::filesystem::read_symlink("/proc/self/exe").string())) /
        (std::string(info->test_suite_name()) + "." + info->name());
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir.string();
}

inline void writeBytes(const std::string& path, const void* data, size_t size) {
    std::ofstream out(path, std::ios::binary);
    out.write(static_cast<const char*>(data), static_cast<std::streamsize>(size));
}

inline std::vector<unsigned char> readBytes(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return std::vector<unsigned char>(std::istreambuf_iterator<char>(in), {});
}

class GltfBuilder {
public:
    json j = {{"asset", {{"version", "2.0"}}}};
    std::vector<unsigned char> bin;

    // Appends raw bytes (4-byte aligned) as a new bufferView of buffer 0; returns its index.
    int addView(const void* data, size_t size, int byteStride = 0) {
        while (bin.size() % 4) bin.push_back(0);
        const size_t offset = bin.size();
        bin.resize(offset + size);
        std::memcpy(bin.data() + offset, data, size);
        json view = {{"buffer", 0}, {"byteOffset", offset}, {"byteLength", size}};
        if (byteStride) view["byteStride"] = byteStride;
        j["bufferViews"].push_back(view);
        return static_cast<int>(j["bufferViews"].size() - 1);
    }

    int addAccessor(int view, int componentType, size_t count, const char* type, size_t byteOffset = 0) {
        json a = {{"bufferView", view}, {"componentType", componentType}, {"count", count}, {"type", type}};
        if (byteOffset) a["byteOffset"] = byteOffset;
        j["accessors"].push_back(a);
        return static_cast<int>(j["accessors"].size() - 1);
    }

    int addVec3(const std::vector<glm::vec3>& v) {
        return addAccessor(addView(v.data(), v.size() * sizeof(glm::vec3)), 5126, v.size(), "VEC3");
    }
    int addVec4(const std::vector<glm::vec4>& v) {
        return addAccessor(addView(v.data(), v.size() * sizeof(glm::vec4)), 5126, v.size(), "VEC4");
    }
    int addScalars(const std::vector<float>& v) {
        return addAccessor(addView(v.data(), v.size() * sizeof(float)), 5126, v.size(), "SCALAR");
    }
    template <typename T>
    int addIndices(const std::vector<T>& v) {
        const int ct = sizeof(T) == 1 ? 5121 : sizeof(T) == 2 ? 5123 : 5125;
        return addAccessor(addView(v.data(), v.size() * sizeof(T)), ct, v.size(), "SCALAR");
    }

    // One mesh with one primitive; returns the mesh index.
    int addMesh(int positions, int indices = -1, int normals = -1, int mode = -1, int material = -1) {
        json prim = {{"attributes", {{"POSITION", positions}}}};
        if (normals >= 0) prim["attributes"]["NORMAL"] = normals;
        if (indices >= 0) prim["indices"] = indices;
        if (mode >= 0) prim["mode"] = mode;
        if (material >= 0) prim["material"] = material;
        j["meshes"].push_back({{"primitives", json::array({prim})}});
        return static_cast<int>(j["meshes"].size() - 1);
    }

    int addNode(json node) {
        j["nodes"].push_back(std::move(node));
        return static_cast<int>(j["nodes"].size() - 1);
    }

    void setScene(std::vector<int> roots) {
        j["scenes"] = json::array({{{"nodes", roots}}});
        j["scene"] = 0;
    }

    // Adds buffers[0] describing `bin` (unless the test already wrote its own `buffers`).
    void finishBuffers(Container c, const std::string& binName) {
        if (j.contains("buffers") || bin.empty()) return;
        while (bin.size() % 4) bin.push_back(0);
        json buffer = {{"byteLength", bin.size()}};
        if (c == Container::DataUri) buffer["uri"] = "data:application/octet-stream;base64," + base64(bin);
        if (c == Container::ExternalBin) buffer["uri"] = binName;
        j["buffers"] = json::array({buffer});
    }

    // Writes <dir>/<name> (.gltf or .glb by container) and returns its path.
    std::string write(const std::string& dir, const std::string& name, Container c = Container::DataUri) {
        const std::string path = dir + "/" + name;
        const std::string binName = name + ".bin";
        finishBuffers(c, binName);
        if (c == Container::ExternalBin) writeBytes(dir + "/" + binName, bin.data(), bin.size());
        std::string text = j.dump();
        if (c != Container::Glb) {
            writeBytes(path, text.data(), text.size());
            return path;
        }
        while (text.size() % 4) text += ' ';  // GLB 4.4.3: JSON chunk padded with spaces
        std::vector<unsigned char> glb;
        auto u32 = [&](uint32_t v) {
            for (int i = 0; i < 4; ++i) glb.push_back(static_cast<unsigned char>(v >> (8 * i)));
        };
        const size_t total = 12 + 8 + text.size() + (bin.empty() ? 0 : 8 + bin.size());
        u32(0x46546C67);
        u32(2);
        u32(static_cast<uint32_t>(total));
        u32(static_cast<uint32_t>(text.size()));
        u32(0x4E4F534A);
        glb.insert(glb.end(), text.begin(), text.end());
        if (!bin.empty()) {
            u32(static_cast<uint32_t>(bin.size()));
            u32(0x004E4942);
            glb.insert(glb.end(), bin.begin(), bin.end());
        }
        writeBytes(path, glb.data(), glb.size());
        return path;
    }
};

// A unit quad in the XY plane (4 vertices, 2 triangles, u16 indices unless given) on node 0 of scene 0.
template <typename Index = uint16_t>
GltfBuilder quadScene(const std::vector<Index>& indices = {0, 1, 2, 0, 2, 3}) {
    GltfBuilder b;
    const int pos = b.addVec3({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}});
    const int idx = b.addIndices<Index>(indices);
    b.addMesh(pos, idx);
    b.addNode({{"mesh", 0}});
    b.setScene({0});
    return b;
}

// Asserts that loading `path` throws tavs::Error(BadInput) whose message is one line, names the file
// and contains every `needle` (the element and the gist of the problem).
inline void expectBadInput(const std::string& path, const std::vector<std::string>& needles) {
    const std::string file = std::filesystem::path(path).filename().string();
    try {
        (void)loadScene(path);
        ADD_FAILURE() << "loadScene(" << path << ") did not throw";
    } catch (const tavs::Error& e) {
        const std::string msg = e.what();
        EXPECT_EQ(e.kind(), tavs::ErrorKind::BadInput) << msg;
        EXPECT_EQ(msg.find('\n'), std::string::npos) << "message is not one line: " << msg;
        EXPECT_NE(msg.find(file), std::string::npos) << "message does not name the file: " << msg;
        for (const std::string& needle : needles)
            EXPECT_NE(msg.find(needle), std::string::npos) << "message lacks '" << needle << "': " << msg;
    } catch (const std::exception& e) {
        ADD_FAILURE() << "threw a non-tavs exception: " << e.what();
    }
}

}  // namespace tavs::scene::test
