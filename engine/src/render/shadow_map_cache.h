// The temporal method's shadow maps kept across frames, per light, while the light, the shadow-map
// settings and the static casters hold still:
//   - the static casters' depth (`shadow_map_static`, built once): a frame copies it and draws only the
//     movers on top (ShadowMapPass::addOverStatic), which equals drawing every caster bit for bit (the
//     depth test keeps the nearest depth whatever the draw order); a scene without movers uses it as is;
//   - that frame's map itself: when no mover moved since it was drawn (the camera moved, say), the next
//     frame uses it again with no shadow pass at all. Two such images alternate, so the map before the
//     newest one survives it (differential re-marching compares the two: keptMap());
//   - the map's min/max pyramid (the slabs, the minmax march): rebuilt only when the map changed, and then
//     only over the texels the movers can have covered in the map it was built from or in the new one
//     (both are the same static depth with movers on top, so they differ nowhere else).
//
// The cache is built on the second frame with the same key, so a light that moves every frame draws its
// map in one pass as before and pays no copy. The key is the light's state (its projection and extent),
// the shadow-map settings (size, biases) and the static items' transforms; new geometry or a new instance
// list drops every light's cache (invalidate()).
#pragma once
#include <cstdint>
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
#include "passes/shadow_minmax_pass.h"

namespace tavs::render {

class ShadowMapCache {
public:
    ShadowMapCache();
    ~ShadowMapCache();
    ShadowMapCache(const ShadowMapCache&) = delete;
    ShadowMapCache& operator=(const ShadowMapCache&) = delete;

    // Before a frame's graph is built: nothing is being built yet.
    void beginFrame();
    // Light `index`'s shadow map for this frame (frame: that light's pass frame, its scene and transforms).
    graph::ImageHandle add(graph::FrameGraph& g, graph::PersistentAllocator& alloc, const passes::ShadowMapPass& pass,
                           const passes::PassFrame& frame, const frame::ShadowMapSettings& settings, uint32_t index);
    // The min/max pyramid of the map add() returned for light `index` this frame (of `extent` texels).
    graph::ImageHandle addPyramid(graph::FrameGraph& g, graph::PersistentAllocator& alloc,
                                  const passes::ShadowMinMaxPass& pass, const passes::PassFrame& frame, uint32_t index,
                                  graph::ImageHandle shadow, glm::uvec2 extent);
    // The version of the map add() returned for light `index` this frame (0: add() was not asked).
    uint64_t version(uint32_t index) const { return entries_.at(index)->asked ? entries_.at(index)->current : 0; }
    // The kept image holding version `v` of light `index`'s map, if one still does and this frame does not
    // write it (else an invalid handle).
    graph::ImageHandle keptMap(graph::FrameGraph& g, uint32_t index, uint64_t v);
    // After the frame was recorded: the images it built hold their contents.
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
    // What a kept map holds: the static depth of version `statics` (0: unknown contents) and the movers
    // drawn on top, inside these world bounds.
    struct Contents {
        uint64_t statics = 0;
        std::vector<std::pair<glm::vec3, glm::vec3>> movers;
    };
    struct Kept {
        Kept(std::string name, VkImageUsageFlags usage) : image(std::move(name), usage) {}
        graph::PersistentImage image;
        uint64_t version = 0;   // of the contents: which map they belong to
        Contents contents;      // maps: what they hold; the pyramid: what its map held
        bool building = false;  // this frame writes the image: valid once it is recorded
        // Starts writing the image (its contents invalid until commit()).
        void build(uint64_t v, Contents c) {
            image.setValid(false);
            version = v;
            contents = std::move(c);
            building = true;
        }
    };
    struct Entry {
        explicit Entry(const std::string& tag);
        Kept statics, pyramid;
        Kept maps[2];                      // the movers over the static depth, alternating
        uint32_t newest = 0;               // which of `maps` was drawn last
        std::optional<Key> last;           // the key of the last frame that asked for this light's map
        std::vector<glm::mat4> mapMovers;  // the movers' transforms maps[newest] was drawn with
        uint64_t current = 0;              // the version of the map add() returned this frame
        bool asked = false;                // add() ran this frame
        std::vector<Kept*> all() { return {&statics, &pyramid, &maps[0], &maps[1]}; }
        // The kept map holding version v, if one does.
        const Kept* map(uint64_t v) const;
    };
    // Where two maps of `extent` texels with contents a and b can differ.
    struct Difference {
        enum class Kind { Anywhere, Nowhere, Texels } kind = Kind::Anywhere;
        passes::MapTexelRect texels;  // Kind::Texels: these
    };
    static Difference difference(const Contents& a, const Contents& b, const frame::LightState& light,
                                 glm::uvec2 extent);
    std::vector<std::unique_ptr<Entry>> entries_;
    uint64_t versions_ = 0;  // every map a frame returns has its own version
};

}  // namespace tavs::render
