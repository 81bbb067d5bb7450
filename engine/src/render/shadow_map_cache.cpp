#include "render/shadow_map_cache.h"

#include <string>

#include "frame/casters.h"
#include "passes/shadow_change_region.h"
#include "scene/scene.h"

namespace tavs::render {
namespace {

constexpr VkImageUsageFlags kDepthUsage = VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT |
                                          VK_IMAGE_USAGE_TRANSFER_SRC_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT |
                                          VK_IMAGE_USAGE_SAMPLED_BIT;

}  // namespace

ShadowMapCache::Entry::Entry(const std::string& tag)
    : statics("shadow_map_static" + tag, kDepthUsage),
      pyramid("shadow_minmax_kept" + tag,
              VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT),
      maps{Kept("shadow_map_kept" + tag, kDepthUsage), Kept("shadow_map_kept_b" + tag, kDepthUsage)} {}

ShadowMapCache::ShadowMapCache() {
    for (uint32_t i = 0; i < scene::kMaxLights; ++i)
        entries_.push_back(std::make_unique<Entry>(i == 0 ? std::string() : "[light " + std::to_string(i) + "]"));
}

ShadowMapCache::~ShadowMapCache() { release(); }

void ShadowMapCache::release() {
    for (auto& e : entries_)
        for (Kept* k : e->all()) k->image.release();
}

void ShadowMapCache::beginFrame() {
    for (auto& e : entries_) {
        for (Kept* k : e->all()) k->building = false;
        e->asked = false;
    }
}

graph::ImageHandle ShadowMapCache::add(graph::FrameGraph& g, graph::PersistentAllocator& alloc,
                                       const passes::ShadowMapPass& pass, const passes::PassFrame& frame,
                                       const frame::ShadowMapSettings& settings, uint32_t index) {
    Entry& e = *entries_.at(index);
    Key key{*frame.light, settings, {}};
    std::vector<glm::mat4> movers;
    Contents drawn;  // what a map drawn over the static depth holds (its statics version set below)
    for (const scene::DrawItem& item : frame.scene->items()) {
        const glm::mat4& world = (*frame.world)[item.node];
        (item.moving ? movers : key.staticWorld).push_back(world);
        if (!item.moving) continue;
        const frame::GpuMesh& mesh = frame.scene->meshes()[item.mesh];
        drawn.movers.push_back(frame::transformedBox(world, mesh.boundsMin, mesh.boundsMax));
    }
    const bool held = e.last && *e.last == key;
    const bool statics = !key.staticWorld.empty();
    e.last = std::move(key);
    e.asked = true;
    // A light, setting or static caster that changed since the last frame: draw everything in one pass
    // (it may change again next frame). Without static casters there is nothing to keep.
    if (!held || !statics) {
        for (Kept* k : {&e.statics, &e.maps[0], &e.maps[1]}) k->image.setValid(false);
        e.current = ++versions_;
        return pass.add(g, frame, settings);
    }
    const glm::uvec2 extent = passes::shadowMapExtent(*frame.light, settings);
    e.statics.image.ensure(alloc, {passes::kShadowMapFormat, extent.x, extent.y});
    graph::ImageHandle cache = g.usePersistent(e.statics.image);
    if (!e.statics.image.valid()) {
        e.statics.build(++versions_, {});
        e.statics.contents.statics = e.statics.version;
        cache = pass.addStatic(g, frame, settings, cache);
    }
    drawn.statics = e.statics.version;
    if (movers.empty()) {
        e.current = e.statics.version;
        return cache;
    }
    // The same static depth and the movers where they were: the newest kept map is this frame's. Else the
    // other image is drawn, and the newest stays as it was.
    Kept* newest = &e.maps[e.newest];
    if (!newest->image.valid() || e.statics.building || e.mapMovers != movers) {
        e.newest ^= 1u;
        newest = &e.maps[e.newest];
        newest->image.ensure(alloc, {passes::kShadowMapFormat, extent.x, extent.y});
        newest->build(++versions_, std::move(drawn));
        e.mapMovers = std::move(movers);
        e.current = newest->version;
        return pass.addOverStatic(g, frame, settings, cache, g.usePersistent(newest->image));
    }
    e.current = newest->version;
    return g.usePersistent(newest->image);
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
    const Kept* source = e.map(e.current);
    Contents contents = source ? source->contents : Contents{};
    Difference diff;
    if (e.pyramid.image.valid()) diff = difference(e.pyramid.contents, contents, *frame.light, extent);
    e.pyramid.build(e.current, std::move(contents));
    if (diff.kind == Difference::Kind::Nowhere) return pyramid;
    return pass.add(g, frame, shadow, extent, pyramid, diff.kind == Difference::Kind::Texels ? &diff.texels : nullptr);
}

const ShadowMapCache::Kept* ShadowMapCache::Entry::map(uint64_t v) const {
    for (const Kept* k : {&statics, &maps[0], &maps[1]})
        if (k->version == v && k->contents.statics != 0) return k;
    return nullptr;
}

ShadowMapCache::Difference ShadowMapCache::difference(const Contents& a, const Contents& b,
                                                      const frame::LightState& light, glm::uvec2 extent) {
    Difference d;
    // Different static depth, or contents not known: anywhere. A point light's faces are not one projection.
    if (a.statics == 0 || a.statics != b.statics || light.type == scene::LightType::Point) return d;
    std::vector<std::pair<glm::vec3, glm::vec3>> boxes = a.movers;
    boxes.insert(boxes.end(), b.movers.begin(), b.movers.end());
    const auto region = passes::shadowChangeRegion(light, extent, boxes, false);
    if (!region) return d;  // a mover reaches behind a spot light
    const auto texels = passes::regionTexels(*region, extent);
    d.kind = texels ? Difference::Kind::Texels : Difference::Kind::Nowhere;
    if (texels) d.texels = *texels;
    return d;
}

graph::ImageHandle ShadowMapCache::keptMap(graph::FrameGraph& g, uint32_t index, uint64_t v) {
    Entry& e = *entries_.at(index);
    if (v == 0) return {};
    for (Kept* k : {&e.statics, &e.maps[0], &e.maps[1]})
        if (k->image.valid() && !k->building && k->version == v) return g.usePersistent(k->image);
    return {};
}

void ShadowMapCache::commit() {
    for (auto& e : entries_)
        for (Kept* k : e->all()) {
            if (k->building) k->image.setValid(true);
            k->building = false;
        }
}

void ShadowMapCache::invalidate() {
    for (auto& e : entries_) {
        for (Kept* k : e->all()) {
            k->image.setValid(false);
            k->building = false;
        }
        e->last.reset();
    }
}

}  // namespace tavs::render
