// The static casters' shadow-map depth per light, kept across frames while the light, the shadow-map
// settings and the static casters hold still: a frame then copies it and draws only the movers on top
// (ShadowMapPass::addOverStatic), which equals drawing every caster bit for bit (the depth test keeps the
// nearest depth whatever the draw order). A scene without movers samples the kept image itself.
//
// The cache is built on the second frame with the same key, so a light that moves every frame draws its
// map in one pass as before and pays no extra copy. The key is the light's state (its projection and
// extent), the shadow-map settings (size, biases) and the static items' transforms; new geometry or a
// new instance list drops every light's cache (invalidate()).
#pragma once
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "frame/frame_setup.h"
#include "frame/settings.h"
#include "graph/frame_graph.h"
#include "graph/persistent.h"
#include "passes/pass_frame.h"
#include "passes/shadow_map_pass.h"

namespace tavs::render {

class StaticShadowCache {
public:
    StaticShadowCache();
    ~StaticShadowCache();
    StaticShadowCache(const StaticShadowCache&) = delete;
    StaticShadowCache& operator=(const StaticShadowCache&) = delete;

    // Before a frame's graph is built: nothing is being built yet.
    void beginFrame();
    // Light `index`'s shadow map for this frame (frame: that light's pass frame, its scene and transforms).
    graph::ImageHandle add(graph::FrameGraph& g, graph::PersistentAllocator& alloc, const passes::ShadowMapPass& pass,
                           const passes::PassFrame& frame, const frame::ShadowMapSettings& settings, uint32_t index);
    // After the frame was recorded: the caches it built hold their casters' depth.
    void commit();
    // New geometry or instances: every light's cache is rebuilt from scratch.
    void invalidate();
    void release();

private:
    struct Key {
        frame::LightState light;
        frame::ShadowMapSettings settings;
        std::vector<glm::mat4> staticWorld;  // the static items' transforms, in item order
        friend bool operator==(const Key&, const Key&) = default;
    };
    struct Entry {
        explicit Entry(std::string name)
            : image(std::move(name), VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT |
                                         VK_IMAGE_USAGE_SAMPLED_BIT) {}
        graph::PersistentImage image;
        std::optional<Key> last;  // the key of the last frame that asked for this light's map
        bool building = false;    // this frame draws the static casters into the image
    };
    std::vector<std::unique_ptr<Entry>> entries_;
};

}  // namespace tavs::render
