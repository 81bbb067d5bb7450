#include "tools/profile/reference.h"

#include <filesystem>
#include <fstream>

#include "core/error.h"
#include "io/image_io.h"
#include "tools/profile/hash.h"

namespace tavs::profile {

namespace fs = std::filesystem;

// Bump when the cache layout or the meaning of a key field changes.
constexpr int kCacheFormat = 1;

ReferenceKey referenceKey(const nlohmann::json& description) {
    ReferenceKey k;
    k.what = description;
    k.what["cache_format"] = kCacheFormat;
    k.hash = Fnv1a64().add(k.what.dump()).hex();  // dump() sorts keys: stable across runs
    return k;
}

std::string ReferenceCache::manifestPath(const ReferenceKey& key) const {
    return (fs::path(dir_) / ("ref-" + key.hash + ".json")).string();
}

std::string ReferenceCache::imagePath(const ReferenceKey& key, uint64_t frame) const {
    return (fs::path(dir_) / ("ref-" + key.hash + "-" + std::to_string(frame) + ".exr")).string();
}

std::optional<FrameImages> ReferenceCache::load(const ReferenceKey& key, const std::vector<uint64_t>& frames,
                                                uint32_t width, uint32_t height) const {
    std::ifstream f(manifestPath(key));
    if (!f) return std::nullopt;
    // A damaged or foreign entry is a cache miss, not an error: it is rendered again and replaced.
    nlohmann::json m = nlohmann::json::parse(f, nullptr, false);
    if (m.is_discarded() || !m.contains("key") || m["key"] != key.what) return std::nullopt;
    FrameImages out;
    try {
        for (uint64_t k : frames) {
            io::ImageRgba img = io::readImage(imagePath(key, k));
            if (img.width != width || img.height != height) return std::nullopt;
            out[k] = std::move(img.pixels);
        }
    } catch (const Error&) {
        return std::nullopt;
    }
    return out;
}

void ReferenceCache::store(const ReferenceKey& key, const FrameImages& images, uint32_t width, uint32_t height) const {
    std::error_code ec;
    fs::create_directories(dir_, ec);
    if (ec) throwRuntime("cannot create cache folder " + dir_ + ": " + ec.message());
    nlohmann::json frames = nlohmann::json::array();
    for (const auto& [k, pixels] : images) {
        io::writeExr(imagePath(key, k), io::ImageRgba{width, height, pixels});
        frames.push_back({{"frame", k}, {"file", fs::path(imagePath(key, k)).filename().string()}});
    }
    nlohmann::json m = {{"key", key.what}, {"frames", frames}};
    io::writeTextAtomic(manifestPath(key), m.dump(2) + "\n");
}

}  // namespace tavs::profile
