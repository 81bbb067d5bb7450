// The static casters' silhouettes kept across frames, per light (shaders/shadow_silhouettes.comp). Their
// volume polygons and their slabs' edge pieces depend only on the light and on the casters, so while
// both hold still a frame replays them instead of extracting the static casters' triangles again: the
// polygons are copied and each piece's slab is derived anew (where a slab starts comes from this frame's
// shadow-map pyramid, which the movers change, and which of its faces are drawn from this frame's camera).
// Only the movers' triangles are extracted. The records are the same as extracting every caster, in
// another order, and the volume pass combines them order-independently (MAX blending, and an ADD of
// whole counts), so the bounds and counts are the same bits. With the camera moving too, hybrid and
// full temporal frames replay.
//
// The key: the light's state (which includes its shadow map's extent) and, per static caster (a draw item
// that is not `moving`), its item, transform, triangles, caps and slab pieces. Like the kept shadow
// maps, the cache is built on the second frame with the same key, so a light that moves every frame
// pays nothing for it. New geometry or instances drop it (invalidate()).
#pragma once
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "frame/frame_setup.h"
#include "graph/persistent.h"

namespace tavs::passes {

class KeptSilhouettes {
public:
    // alloc: where the kept buffers come from.
    KeptSilhouettes(graph::PersistentAllocator& alloc, const std::string& tag);
    // Before a frame's graph is built.
    void beginFrame() {
        building_.reset();
        recorded_ = false;
    }
    // After the frame was recorded: what it wrote into the kept buffers is theirs.
    void commit();
    void invalidate();
    void release();

    // The static casters as one frame's extraction sees them.
    struct Caster {
        uint32_t item = 0;
        glm::mat4 world{1.0f};
        uint32_t triangles = 0, pieces = 1;
        float start = 0.0f;
        bool caps = false;
        friend bool operator==(const Caster&, const Caster&) = default;
    };
    struct Key {
        frame::LightState light;
        std::vector<Caster> casters;
        friend bool operator==(const Key&, const Key&) = default;
    };
    enum class Use { None, Build, Replay };
    // What this frame does with the cache for `key`: replay contents kept for it, build them (the second
    // frame in a row with this key), or neither. Build: the buffers are (re)made for these capacities.
    Use plan(const Key& key, uint32_t volumeCapacity, uint32_t pieceCapacity);
    // The frame's extraction recorded the build.
    void recorded() { recorded_ = true; }
    graph::PersistentBuffer& volumes() { return volumes_; }
    graph::PersistentBuffer& pieces() { return pieces_; }
    uint32_t volumeCapacity() const { return volumeCapacity_; }
    uint32_t pieceCapacity() const { return pieceCapacity_; }

private:
    graph::PersistentAllocator& alloc_;
    graph::PersistentBuffer volumes_, pieces_;
    std::optional<Key> last_;      // the key of the last frame that asked
    std::optional<Key> kept_;      // the key of the contents, once a build was recorded
    std::optional<Key> building_;  // the key this frame builds for
    bool recorded_ = false;
    uint32_t volumeCapacity_ = 0, pieceCapacity_ = 0;
};

}  // namespace tavs::passes
