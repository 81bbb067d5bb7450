#include "scene/gltf_container.h"

#include <cctype>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>

#include <fmt/format.h>

#include "scene/diagnostics.h"

namespace tavs::scene {
namespace {

constexpr uint32_t kGlbMagic = 0x46546C67;   // "glTF"
constexpr uint32_t kChunkJson = 0x4E4F534A;  // "JSON"
constexpr uint32_t kChunkBin = 0x004E4942;   // "BIN\0"

uint32_t readU32(const std::vector<unsigned char>& bytes, size_t offset) {
    uint32_t value = 0;  // GLB is little-endian, as is every platform we build for
    std::memcpy(&value, bytes.data() + offset, sizeof value);
    return value;
}

bool hasGlbExtension(const std::string& path) {
    if (path.size() < 4) return false;
    std::string ext = path.substr(path.size() - 4);
    for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return ext == ".glb";
}

void splitGlb(GltfSource& src) {
    const auto& b = src.bytes;
    const size_t size = b.size();
    if (size < 12) failInput(src.path, "glb header", fmt::format("file has {} bytes, the header needs 12", size));
    if (readU32(b, 0) != kGlbMagic) failInput(src.path, "glb header", "bad magic (expected \"glTF\")");
    const uint32_t version = readU32(b, 4);
    if (version != 2) failInput(src.path, "glb header", fmt::format("container version {} (expected 2)", version));
    const uint32_t length = readU32(b, 8);
    if (length != size)
        failInput(src.path, "glb header", fmt::format("declared length {} but the file has {} bytes", length, size));

    // Chunk 0 must be JSON; chunk 1, if any, BIN. Lengths are checked in 64-bit so nothing wraps.
    uint64_t offset = 12;
    if (offset + 8 > size) failInput(src.path, "glb chunk 0", "truncated chunk header");
    const uint64_t jsonLength = readU32(b, 12);
    if (readU32(b, 16) != kChunkJson) failInput(src.path, "glb chunk 0", "first chunk is not JSON");
    offset += 8;
    if (jsonLength == 0 || offset + jsonLength > size)
        failInput(src.path, "glb chunk 0",
                  fmt::format("chunk length {} exceeds the {} bytes left in the file", jsonLength, size - offset));
    src.json = std::string_view(reinterpret_cast<const char*>(b.data() + offset), jsonLength);
    offset += jsonLength;
    // Spec 4.4.3: chunks start on 4-byte boundaries (the JSON chunk is padded with spaces).
    if (offset % 4 != 0) failInput(src.path, "glb chunk 0", "chunk length is not a multiple of 4");

    if (offset == size) return;  // no BIN chunk
    if (offset + 8 > size) failInput(src.path, "glb chunk 1", "truncated chunk header");
    const uint64_t binLength = readU32(b, offset);
    const uint32_t binType = readU32(b, offset + 4);
    offset += 8;
    if (binType != kChunkBin) failInput(src.path, "glb chunk 1", "second chunk is not BIN");
    if (offset + binLength > size)
        failInput(src.path, "glb chunk 1",
                  fmt::format("chunk length {} exceeds the {} bytes left in the file", binLength, size - offset));
    src.binOffset = offset;
    src.binSize = binLength;
    // Further chunks are allowed by the spec and ignored.
}

}  // namespace

GltfSource readGltfSource(const std::string& path) {
    const size_t slash = path.find_last_of('/');
    const std::string baseDir = (slash == std::string::npos) ? std::string(".") : path.substr(0, slash + 1);

    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) failInput(path, "", "file not found");
    if (!std::filesystem::is_regular_file(path, ec)) failInput(path, "", "not a regular file");
    std::ifstream in(path, std::ios::binary | std::ios::ate);
    if (!in) failInput(path, "", "cannot open file (missing or unreadable)");
    const std::streamoff end = in.tellg();
    if (end < 0) failInput(path, "", "cannot determine the file size");
    // tinygltf takes lengths as unsigned int; refuse what it cannot address rather than truncate.
    if (static_cast<uint64_t>(end) > std::numeric_limits<uint32_t>::max())
        failInput(path, "", "file is larger than 4 GiB");
    std::vector<unsigned char> bytes(static_cast<size_t>(end));
    in.seekg(0);
    if (!in.read(reinterpret_cast<char*>(bytes.data()), end)) failInput(path, "", "read error");
    return gltfSourceFromBytes(path, std::move(bytes), baseDir);
}

GltfSource gltfSourceFromBytes(const std::string& path, std::vector<unsigned char> bytes, const std::string& baseDir) {
    if (bytes.empty()) failInput(path, "", "file is empty");
    if (bytes.size() > std::numeric_limits<uint32_t>::max()) failInput(path, "", "file is larger than 4 GiB");
    GltfSource src;
    src.path = path;
    src.baseDir = baseDir;
    src.bytes = std::move(bytes);
    const bool glbMagic = src.bytes.size() >= 4 && std::memcmp(src.bytes.data(), "glTF", 4) == 0;
    src.binary = glbMagic || hasGlbExtension(path);
    if (src.binary) {
        splitGlb(src);
    } else {
        src.json = std::string_view(reinterpret_cast<const char*>(src.bytes.data()), src.bytes.size());
    }
    return src;
}

}  // namespace tavs::scene
