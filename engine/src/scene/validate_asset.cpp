// The asset header, checked before any other part of the file: the glTF version (spec 5.2 "Asset")
// and the required extensions (spec 3.12). Both decide whether tavs can read the rest at all, so a
// file that fails here is refused with this reason rather than with whatever breaks first later.
#include <charconv>
#include <cstdint>
#include <string>

#include <fmt/format.h>

#include "scene/diagnostics.h"
#include "scene/gltf_container.h"
#include "scene/validate.h"

namespace tavs::scene {
namespace {

using nlohmann::json;

// The extensions tavs implements; any other one in extensionsRequired refuses the file.
constexpr const char* kSupportedExtensions[] = {"KHR_lights_punctual", "KHR_texture_transform"};

struct Version {
    uint32_t major = 0;
    uint32_t minor = 0;
};

// Schema pattern "^[0-9]+\.[0-9]+$"; false for anything else.
bool parseVersion(const std::string& text, Version& out) {
    const size_t dotPos = text.find('.');
    if (dotPos == std::string::npos || dotPos == 0 || dotPos + 1 == text.size()) return false;
    const char* begin = text.data();
    const char* end = begin + text.size();
    auto [p1, e1] = std::from_chars(begin, begin + dotPos, out.major);
    auto [p2, e2] = std::from_chars(begin + dotPos + 1, end, out.minor);
    return e1 == std::errc() && p1 == begin + dotPos && e2 == std::errc() && p2 == end;
}

bool supported(const std::string& extension) {
    for (const char* e : kSupportedExtensions)
        if (extension == e) return true;
    return false;
}

}  // namespace

void validateAssetHeader(const json& root, const GltfSource& src) {
    const json& asset = root.at("asset");
    const std::string& version = asset.at("version").get_ref<const std::string&>();
    Version v;
    if (!parseVersion(version, v))
        failInput(src.path, "asset.version", fmt::format("'{}' is not a glTF version (<major>.<minor>)", version));
    // Spec 5.2: a loader reads any 2.x file, and no file of another major version.
    if (v.major != 2)
        failInput(src.path, "asset.version", fmt::format("glTF {} is not supported (tavs reads glTF 2.x)", version));
    if (auto it = asset.find("minVersion"); it != asset.end()) {
        const std::string& minText = it->get_ref<const std::string&>();
        Version min;
        if (!parseVersion(minText, min))
            failInput(src.path, "asset.minVersion",
                      fmt::format("'{}' is not a glTF version (<major>.<minor>)", minText));
        if (min.major > v.major || (min.major == v.major && min.minor > v.minor))
            failInput(src.path, "asset.minVersion",
                      fmt::format("{} is greater than asset.version {}", minText, version));
        // tavs implements glTF 2.0: a file that needs anything newer cannot be read correctly.
        if (min.major != 2 || min.minor > 0)
            failInput(src.path, "asset.minVersion",
                      fmt::format("the file requires glTF {}, tavs reads glTF 2.0", minText));
    }
    if (auto it = root.find("extensionsRequired"); it != root.end())
        for (size_t i = 0; i < it->size(); ++i) {
            const std::string& name = (*it)[i].get_ref<const std::string&>();
            if (!supported(name))
                failInput(src.path, fmt::format("extensionsRequired[{}]", i),
                          fmt::format("extension '{}' is required but not supported", name));
        }
}

}  // namespace tavs::scene
