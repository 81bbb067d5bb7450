#include "render/static_shadow_cache.h"

#include <string>

#include "scene/scene.h"

namespace tavs::render {

StaticShadowCache::StaticShadowCache() {
    for (uint32_t i = 0; i < scene::kMaxLights; ++i)
        entries_.push_back(std::make_unique<Entry>(i == 0 ? std::string("shadow_map_static")
                                                          : "shadow_map_static[light " + std::to_string(i) + "]"));
}

StaticShadowCache::~StaticShadowCache() { release(); }

void StaticShadowCache::release() {
    for (auto& e : entries_) e->image.release();
}

graph::ImageHandle StaticShadowCache::add(graph::FrameGraph& g, graph::PersistentAllocator& alloc,
                                          const passes::ShadowMapPass& pass, const passes::PassFrame& frame,
                                          const frame::ShadowMapSettings& settings, uint32_t index) {
    Entry& e = *entries_.at(index);
    Key key{*frame.light, settings, {}};
    bool movers = false, statics = false;
    for (const scene::DrawItem& item : frame.scene->items()) {
        movers = movers || item.moving;
        if (item.moving) continue;
        statics = true;
        key.staticWorld.push_back((*frame.world)[item.node]);
    }
    const bool held = e.last && *e.last == key;
    e.last = std::move(key);
    // A light, setting or static caster that changed since the last frame: draw everything in one pass
    // (it may change again next frame). Without static casters there is nothing to keep.
    if (!held || !statics) {
        e.image.setValid(false);
        return pass.add(g, frame, settings);
    }
    const glm::uvec2 extent = passes::shadowMapExtent(*frame.light, settings);
    e.image.ensure(alloc, {passes::kShadowMapFormat, extent.x, extent.y});
    graph::ImageHandle cache = g.usePersistent(e.image);
    e.building = !e.image.valid();
    if (e.building) cache = pass.addStatic(g, frame, settings, cache);
    return movers ? pass.addOverStatic(g, frame, settings, cache) : cache;
}

void StaticShadowCache::beginFrame() {
    for (auto& e : entries_) e->building = false;
}

void StaticShadowCache::commit() {
    for (auto& e : entries_) {
        if (e->building) e->image.setValid(true);
        e->building = false;
    }
}

void StaticShadowCache::invalidate() {
    for (auto& e : entries_) {
        e->image.setValid(false);
        e->last.reset();
        e->building = false;
    }
}

}  // namespace tavs::render
