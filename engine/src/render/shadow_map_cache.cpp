#include "render/shadow_map_cache.h"

#include <string>

#include "scene/scene.h"

namespace tavs::render {
namespace {

constexpr VkImageUsageFlags kDepthUsage = VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT |
                                          VK_IMAGE_USAGE_TRANSFER_SRC_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT |
                                          VK_IMAGE_USAGE_SAMPLED_BIT;

}  // namespace

ShadowMapCache::Entry::Entry(const std::string& tag)
    : statics("shadow_map_static" + tag, kDepthUsage),
      map("shadow_map_kept" + tag, kDepthUsage),
      pyramid("shadow_minmax_kept" + tag,
              VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT) {}

ShadowMapCache::ShadowMapCache() {
    for (uint32_t i = 0; i < scene::kMaxLights; ++i)
        entries_.push_back(std::make_unique<Entry>(i == 0 ? std::string() : "[light " + std::to_string(i) + "]"));
}

ShadowMapCache::~ShadowMapCache() { release(); }

void ShadowMapCache::release() {
    for (auto& e : entries_)
        for (Kept* k : {&e->statics, &e->map, &e->pyramid}) k->image.release();
}

void ShadowMapCache::beginFrame() {
    for (auto& e : entries_)
        for (Kept* k : {&e->statics, &e->map, &e->pyramid}) k->building = false;
}

graph::ImageHandle ShadowMapCache::add(graph::FrameGraph& g, graph::PersistentAllocator& alloc,
                                       const passes::ShadowMapPass& pass, const passes::PassFrame& frame,
                                       const frame::ShadowMapSettings& settings, uint32_t index) {
    Entry& e = *entries_.at(index);
    Key key{*frame.light, settings, {}};
    std::vector<glm::mat4> movers;
    for (const scene::DrawItem& item : frame.scene->items())
        (item.moving ? movers : key.staticWorld).push_back((*frame.world)[item.node]);
    const bool held = e.last && *e.last == key;
    const bool statics = !key.staticWorld.empty();
    e.last = std::move(key);
    // A light, setting or static caster that changed since the last frame: draw everything in one pass
    // (it may change again next frame). Without static casters there is nothing to keep.
    if (!held || !statics) {
        for (Kept* k : {&e.statics, &e.map}) k->image.setValid(false);
        e.current = ++versions_;
        return pass.add(g, frame, settings);
    }
    const glm::uvec2 extent = passes::shadowMapExtent(*frame.light, settings);
    e.statics.image.ensure(alloc, {passes::kShadowMapFormat, extent.x, extent.y});
    graph::ImageHandle cache = g.usePersistent(e.statics.image);
    if (!e.statics.image.valid()) {
        e.statics.build(++versions_);
        cache = pass.addStatic(g, frame, settings, cache);
    }
    if (movers.empty()) {
        e.current = e.statics.version;
        return cache;
    }
    e.map.image.ensure(alloc, {passes::kShadowMapFormat, extent.x, extent.y});
    graph::ImageHandle map = g.usePersistent(e.map.image);
    // The same static depth and the movers where they were: the kept map is this frame's.
    if (!e.map.image.valid() || e.statics.building || e.mapMovers != movers) {
        e.map.build(++versions_);
        e.mapMovers = std::move(movers);
        map = pass.addOverStatic(g, frame, settings, cache, map);
    }
    e.current = e.map.version;
    return map;
}

graph::ImageHandle ShadowMapCache::addPyramid(graph::FrameGraph& g, graph::PersistentAllocator& alloc,
                                              const passes::ShadowMinMaxPass& pass, const passes::PassFrame& frame,
                                              uint32_t index, graph::ImageHandle shadow, glm::uvec2 extent) {
    Entry& e = *entries_.at(index);
    const glm::uvec2 atlas = passes::minmaxAtlasExtent(extent);
    e.pyramid.image.ensure(alloc, {passes::kMinmaxPyramidFormat, atlas.x, atlas.y});
    graph::ImageHandle pyramid = g.usePersistent(e.pyramid.image);
    // Built from this very map (same version, still valid): nothing to do.
    if (e.pyramid.image.valid() && e.pyramid.version == e.current) return pyramid;
    e.pyramid.build(e.current);
    return pass.add(g, frame, shadow, extent, pyramid);
}

void ShadowMapCache::commit() {
    for (auto& e : entries_)
        for (Kept* k : {&e->statics, &e->map, &e->pyramid}) {
            if (k->building) k->image.setValid(true);
            k->building = false;
        }
}

void ShadowMapCache::invalidate() {
    for (auto& e : entries_) {
        for (Kept* k : {&e->statics, &e->map, &e->pyramid}) {
            k->image.setValid(false);
            k->building = false;
        }
        e->last.reset();
    }
}

}  // namespace tavs::render
