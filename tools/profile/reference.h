// The sweep's reference: the same scene, size and frames rendered with method full at many steps,
// cached on disk under a key hashing the scene file's bytes and every setting that affects the image,
// so later sweeps of the same scene skip the (slow) reference render.
#pragma once
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace tavs::profile {

using FrameImages = std::map<uint64_t, std::vector<float>>;  // frame number -> RGBA float

struct ReferenceKey {
    std::string hash;     // hex FNV-1a 64 of the description
    nlohmann::json what;  // the description: scene hash, image settings, AOV, frames, fps
};
ReferenceKey referenceKey(const nlohmann::json& description);

class ReferenceCache {
public:
    explicit ReferenceCache(std::string dir) : dir_(std::move(dir)) {}
    // The cached images of those frames, if a complete entry for the key exists.
    std::optional<FrameImages> load(const ReferenceKey& key, const std::vector<uint64_t>& frames, uint32_t width,
                                    uint32_t height) const;
    // Writes the images, then the manifest (last, atomically: its presence marks a complete entry).
    void store(const ReferenceKey& key, const FrameImages& images, uint32_t width, uint32_t height) const;
    std::string manifestPath(const ReferenceKey& key) const;
    const std::string& dir() const { return dir_; }

private:
    std::string imagePath(const ReferenceKey& key, uint64_t frame) const;
    std::string dir_;
};

}  // namespace tavs::profile
