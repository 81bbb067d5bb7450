#include "render/temporal_frame.h"

#include <algorithm>
#include <string>

#include <glm/gtc/matrix_access.hpp>

#include "core/error.h"
#include "passes/caster_slab.h"
#include "passes/outline_footprint.h"
#include "passes/screen_rects.h"
#include "scene/scene.h"

namespace tavs::render {

TemporalFrame::TemporalFrame(const vk::Context& ctx, vk::ResourceAllocator& resources, const PassSet& passes,
                             VkFormat stencilFormat, const TemporalFrameSettings& settings, uint32_t framesInFlight)
    : resources_(resources),
      passes_(passes),
      stencilFormat_(stencilFormat),
      settings_(settings),
      state_(settings.decisions),
      coverage_(ctx, framesInFlight) {
    const VkImageUsageFlags kept = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_STORAGE_BIT |
                                   VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
    for (uint32_t i = 0; i < scene::kMaxLights; ++i) {
        const std::string tag = i == 0 ? std::string() : "[light " + std::to_string(i) + "]";
        scatterHistory_.push_back(std::make_unique<graph::PersistentImage>("scatter_history" + tag, kept));
        sampleHistory_.push_back(std::make_unique<graph::PersistentImage>("lowres_history" + tag, kept));
        cellsHistory_.push_back(std::make_unique<graph::PersistentImage>(
            "refine_cells_history" + tag, VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT));
        refinedHistory_.push_back(std::make_unique<graph::PersistentImage>("refined_history" + tag, kept));
    }
}

TemporalFrame::~TemporalFrame() {
    for (auto& h : scatterHistory_) h->release();
    for (auto& h : sampleHistory_) h->release();
    for (auto& h : cellsHistory_) h->release();
    for (auto& h : refinedHistory_) h->release();
    surfaceHistory_.release();
    distanceHistory_.release();
    beautyHistory_.release();
    sumHistory_.release();
    motionMask_.release();
}

float TemporalFrame::maskDilation(const frame::LightState& light, bool maskSurface) const {
    // Slab half-width: maskDilationTexels shadow-map texels (spot: the largest angle a texel subtends,
    // so the slab covers every medium point a bilinear lookup could connect to a texel the object
    // covers; directional: a texel's width in scene units; see Renderer::setShadowProjection).
    // A masked surface pass also needs the surface's PCF taps covered: (2r+1)^2 bilinear lookups read
    // texels up to r + 1 texels away per axis, (r + 1) sqrt(2) in all (+ margin for rounding).
    float texels = settings_.maskDilationTexels;
    if (maskSurface) texels = std::max(texels, float(settings_.surfacePcfRadius + 1) * 1.41421356f + 0.25f);
    return texels * light.shadowTexel;
}

void TemporalFrame::idle(const char* reason) {
    active_ = false;
    beautyHistory_.setValid(false);  // this frame's beauty and scatter sum are not kept
    sumHistory_.setValid(false);
    decision_ = {TemporalMode::Full, reason};
}

const TemporalDecision& TemporalFrame::decide(const TemporalInputs& in) {
    in_ = in;
    const uint32_t w = in.width, h = in.height;
    const auto& lights = *in.lights;
    if (lights.size() > scatterHistory_.size())
        throw Error(ErrorKind::Runtime, "temporal method: more lights than histories");
    bool historyValid = true;
    for (uint32_t i = 0; i < lights.size(); ++i)
        if (scatters(i)) {
            scatterHistory_[i]->ensure(resources_, {passes::kHdrFormat, w, h});
            historyValid = historyValid && scatterHistory_[i]->valid();
            if (settings_.marchScale > 1) {
                // The samples and the refine cells are history as much as the full-resolution image.
                const glm::uvec2 low = passes::lowresExtent(w, h, settings_.marchScale), cells = 2u * low - 1u;
                sampleHistory_[i]->ensure(resources_, {passes::kHdrFormat, low.x, low.y});
                cellsHistory_[i]->ensure(resources_, {VK_FORMAT_R32_SFLOAT, cells.x, cells.y});
                refinedHistory_[i]->ensure(resources_, {passes::kHdrFormat, w, h});
                historyValid = historyValid && cellsHistory_[i]->valid();
            }
        }
    motionMask_.ensure(resources_, {stencilFormat_, w, h});
    if (in.maskSurface) {
        surfaceHistory_.ensure(resources_, {passes::kHdrFormat, w, h});
        distanceHistory_.ensure(resources_, {passes::kDistanceFormat, w, h});
        beautyHistory_.ensure(resources_, {passes::kHdrFormat, w, h});
        if (lights.size() > 1) sumHistory_.ensure(resources_, {passes::kHdrFormat, w, h});
    }
    const auto& items = in.gpuScene->items();
    const auto& world = *in.world;
    if (historyWorld_.size() != world.size()) historyWorld_ = world;
    // The movers this frame must mask, per light: those whose transform differs from the history's and
    // that can change that light's image at either pose (in the camera's view, or where they can cast
    // for that light). A mover that kept its pose, or moved where neither the camera nor the light sees
    // it, left that light's history exact, so it is neither drawn into the light's mask nor a reason for
    // it to march: a light none of whose movers changed re-marches nothing.
    const glm::mat4 cameraClip = in.camera->proj * in.camera->view;
    movers_.clear();
    lightMovers_.assign(lights.size(), {});
    lightFootprintOnly_.assign(lights.size(), {});
    poseBoxes_.resize(items.size());
    for (uint32_t i = 0; i < items.size(); ++i) {
        const auto& mesh = in.scene->meshes[items[i].mesh];
        const uint32_t node = items[i].node;
        if (!items[i].moving || mesh.indices.empty() || historyWorld_[node] == world[node]) continue;
        bool inView = false;
        std::vector<bool> casts(lights.size(), false);
        poseBoxes_[i] = {frame::transformedBox(historyWorld_[node], mesh.boundsMin, mesh.boundsMax),
                         frame::transformedBox(world[node], mesh.boundsMin, mesh.boundsMax)};
        for (const auto& [mn, mx] : poseBoxes_[i]) {
            inView = inView || frame::boxMayIntersectFrustum(cameraClip, mn, mx);
            for (size_t l = 0; l < lights.size(); ++l)
                casts[l] = casts[l] || (lights[l].present &&
                                        frame::boxMayCast(lights[l], mn, mx, maskDilation(lights[l], in.maskSurface)));
        }
        bool seen = false;
        for (size_t l = 0; l < lights.size(); ++l)
            if (lights[l].present && (inView || casts[l])) {
                lightMovers_[l].push_back(i);
                // In view but casting nothing this light's values see: only its footprint can change them.
                lightFootprintOnly_[l].push_back(!casts[l]);
                seen = true;
            }
        if (seen) movers_.push_back(i);
    }
    const bool moved = !movers_.empty();
    planPyramids();

    key_ = {};
    key_.camera = *in.camera;
    key_.lights = lights;
    key_.sigmaA = in.scene->medium.sigmaA;
    key_.sigmaS = in.scene->medium.sigmaS;
    key_.g = in.scene->medium.g;
    key_.steps = settings_.steps;
    key_.shadow = settings_.shadow;  // with a host map its extent and projection are in key_.light
    key_.width = w;
    key_.height = h;
    for (const frame::CasterAnalysis& c : *in.casters) key_.cameraVolumeCounts.push_back(c.cameraVolumeCount);
    decision_ = state_.decide(key_, historyValid, in.reset, moved, moved && cameraNearMovers(), lastMaskCoverage());
    active_ = true;
    moversRect_ = moversScreenRect(cameraClip);
    planDelta();
    planSurfaceRect();
    surfaceMask_ = lowresMask_ = movedRefine_ = newRefine_ = distanceMinMax_ = {};
    std::fill(cellsWritten_.begin(), cellsWritten_.end(), false);
    coverageCounted_ = false;
    beautyWritten_ = false;
    sumWritten_ = false;
    return decision_;
}

std::optional<VkRect2D> TemporalFrame::moversScreenRect(const glm::mat4& cameraClip) const {
    // Each mover's outline (points whose convex hull holds it) at both poses: the projection of the hull
    // holds the footprint, and lies within the projected points' rectangle. A mover without one: its boxes.
    std::vector<glm::dvec3> points;
    std::vector<std::pair<glm::vec3, glm::vec3>> boxes;
    const auto& items = in_.gpuScene->items();
    // A footprint drawn as its outline's grown polygon (passes/outline_footprint.h): that polygon's rectangle.
    std::vector<VkRect2D> rects;
    for (uint32_t m : movers_) {
        const auto& mesh = in_.gpuScene->meshes()[items[m].mesh];
        if (mesh.outline.empty()) {
            boxes.insert(boxes.end(), poseBoxes_[m].begin(), poseBoxes_[m].end());
            continue;
        }
        for (const glm::mat4* pose : {&historyWorld_[items[m].node], &(*in_.world)[items[m].node]}) {
            if (const auto polygon = passes::outlineFootprint(cameraClip, mesh, *pose, in_.width, in_.height)) {
                rects.push_back(polygon->rect);
                continue;
            }
            const glm::dmat4 world(*pose);
            for (const glm::vec3& p : mesh.outline) points.emplace_back(world * glm::dvec4(glm::dvec3(p), 1.0));
        }
    }
    const auto fromPoints = passes::screenRectOfPoints(cameraClip, points, in_.width, in_.height);
    const auto fromBoxes = passes::screenRectOfBoxes(cameraClip, boxes, in_.width, in_.height);
    if (!fromPoints || !fromBoxes) return std::nullopt;
    rects.push_back(*fromPoints);
    rects.push_back(*fromBoxes);
    return passes::boundingRect(rects);
}

std::vector<std::pair<glm::vec3, glm::vec3>> TemporalFrame::castingBoxes(uint32_t light) const {
    std::vector<std::pair<glm::vec3, glm::vec3>> boxes;
    for (size_t m = 0; m < lightMovers_[light].size(); ++m)
        if (!lightFootprintOnly_[light][m])  // else it casts nothing this light's values see
            boxes.insert(boxes.end(), poseBoxes_[lightMovers_[light][m]].begin(),
                         poseBoxes_[lightMovers_[light][m]].end());
    return boxes;
}

void TemporalFrame::planDelta() {
    const auto& lights = *in_.lights;
    footprintRects_.clear();
    deltaPlanned_.assign(lights.size(), false);
    changeRegion_.assign(lights.size(), {});
    frameMapVersion_.assign(lights.size(), 0);
    // kFootprintBit is light 7's bit in a scene with eight lights.
    if (!settings_.decisions.differential || decision_.mode != TemporalMode::Masked || lights.size() >= 8) return;
    for (uint32_t l = 0; l < lights.size(); ++l) {
        const frame::LightState& light = lights[l];
        // The point light's cube faces clamp their taps per face; a host's reversed-Z map is not kept.
        if (!light.present || light.type == scene::LightType::Point || light.shadowReversedZ ||
            historyMapVersion_[l] == 0 || lightMovers_[l].empty())
            continue;
        const auto region =
            passes::shadowChangeRegion(light, light.shadowExtent, castingBoxes(l), settings_.shadow.depthBounded());
        if (!region) continue;
        changeRegion_[l] = *region;
        deltaPlanned_[l] = true;
    }
    planFootprintRects();
}

void TemporalFrame::planFootprintRects() {
    // kFootprintBit is set by every planned light's footprints (its movers, both poses: all within the
    // movers' screen rectangle) and refresh band; a light's pixels marched whole have it set.
    if (!moversRect_) return;  // a mover reaches behind the camera: anywhere
    std::vector<VkRect2D> rects{*moversRect_};
    for (uint32_t l = 0; l < deltaPlanned_.size(); ++l) {
        if (!deltaPlanned_[l]) continue;
        const passes::MaskDeltaMarks marks = deltaMarks(l);
        if (marks.rows && marks.rowsCount > 0)
            rects.push_back({{0, int32_t(marks.rowsFirst)}, {in_.width, marks.rowsCount}});
    }
    footprintRects_ = passes::disjointUnion(rects);
    // Nothing has the bit (every mover off screen, no band): one pixel, which the stencil test rejects.
    if (footprintRects_.empty()) footprintRects_.push_back({{0, 0}, {1, 1}});
}

void TemporalFrame::planSurfaceRect() {
    surfaceRect_.reset();
    surfaceMarked_ = false;
    surfaceRegions_.assign(in_.lights->size(), std::nullopt);
    if (decision_.mode != TemporalMode::Masked || !in_.maskSurface) return;
    // Where the geometry can change: the movers' footprints, inside their bounds at both poses.
    if (!moversRect_) return;
    std::vector<VkRect2D> rects{*moversRect_};
    const glm::mat4 cameraClip = in_.camera->proj * in_.camera->view;
    // Where a light's shading can change: a surface point whose PCF taps read a texel the movers covered at
    // either pose (common/frame.glsl's shadowVisibility: (2r + 1)^2 bilinear taps r texels apart) and that
    // lies behind the movers' nearest depth key (nearer points compare lit against both maps), inside the
    // scene's bounds and in front of the camera: a convex region, bounded by its vertices' projection.
    const glm::dmat4 camera(cameraClip);
    for (uint32_t l = 0; l < in_.lights->size(); ++l) {
        const frame::LightState& light = (*in_.lights)[l];
        if (!light.present || lightMovers_[l].empty()) continue;
        if (light.type == scene::LightType::Point || light.shadowReversedZ) return;  // no one projection / not kept
        const std::vector<std::pair<glm::vec3, glm::vec3>> casting = castingBoxes(l);
        if (casting.empty()) continue;
        const auto region = passes::shadowChangeRegion(
            light, light.shadowExtent, casting, settings_.shadow.depthBounded(), float(settings_.surfacePcfRadius));
        if (!region) return;
        if (region->empty()) continue;
        surfaceRegions_[l] = *region;
        const glm::dmat4 m(light.viewProj);
        const glm::dvec4 x = glm::row(m, 0), y = glm::row(m, 1), z = glm::row(m, 2), w = glm::row(m, 3);
        std::vector<glm::dvec4> halfSpaces = {x - double(region->ndc.x) * w, double(region->ndc.z) * w - x,
                                              y - double(region->ndc.y) * w, double(region->ndc.w) * w - y};
        if (region->nearZ > -1.0e30f) halfSpaces.push_back(z - double(region->nearZ) * w);
        for (int a = 0; a < 3; ++a) {
            glm::dvec4 lo(0.0), hi(0.0);
            lo[a] = 1.0;
            lo.w = -double(in_.sceneMin[a]);
            hi[a] = -1.0;
            hi.w = double(in_.sceneMax[a]);
            halfSpaces.push_back(lo);
            halfSpaces.push_back(hi);
        }
        halfSpaces.push_back(glm::row(camera, 3) - glm::dvec4(0.0, 0.0, 0.0, 1e-5));  // w > 0: in front of the eye
        const auto shaded = passes::screenRectOfRegion(cameraClip, halfSpaces, in_.width, in_.height);
        if (!shaded) return;
        rects.push_back(*shaded);
    }
    surfaceRect_ = passes::boundingRect(rects);
    // Every light's region bounded: the surface pass can redraw just the pixels they and the footprints
    // mark (kSurfaceBit, free with at most six lights; not while the mask marks everything).
    surfaceMarked_ = in_.lights->size() <= 6 && !settings_.decisions.maskEverything;
}

passes::MaskDeltaMarks TemporalFrame::deltaMarks(uint32_t light) const {
    passes::MaskDeltaMarks marks;
    marks.surface = surfaceMarked_;
    if (settings_.decisions.maskEverything) {  // one band over every row: the light's bit everywhere
        marks.rows = true;
        marks.rowsCount = in_.height;
        return marks;
    }
    if (!plansDelta(light)) return marks;
    const uint32_t period = std::max(settings_.decisions.deltaRefresh, 1u);
    marks.footprints = true;
    // Rows only where corrections can happen: nothing that casts for this light moved, nothing to correct.
    marks.rows = settings_.decisions.deltaRefresh > 0 && !changeRegion_[light].empty();
    // The rows cut into `period` bands, the next one each correcting frame: every row is in one band, so
    // each pixel is marched whole at least once every `period` correcting frames.
    const uint64_t band = deltaFrames_[light] % period, height = in_.height;
    marks.rowsFirst = uint32_t(band * height / period);
    marks.rowsCount = uint32_t((band + 1) * height / period) - marks.rowsFirst;
    return marks;
}

bool TemporalFrame::scatters(uint32_t light) const {
    return (*in_.lights)[light].present && glm::any(glm::greaterThan(in_.scene->medium.sigmaS, glm::vec3(0.0f)));
}

void TemporalFrame::planPyramids() {
    const auto& lights = *in_.lights;
    lightPyramids_.assign(lights.size(), {});
    for (uint32_t l = 0; l < lights.size(); ++l) {
        const size_t count = lightMovers_[l].size();
        lightPyramids_[l].resize(2 * count);
        const float halfWidth = maskDilation(lights[l], in_.maskSurface);
        for (size_t m = 0; m < count; ++m) {
            const scene::DrawItem& item = in_.gpuScene->items()[lightMovers_[l][m]];
            const frame::GpuMesh& mesh = in_.gpuScene->meshes()[item.mesh];
            if (lightFootprintOnly_[l][m] || mesh.maskPoints.empty()) continue;  // no slabs, or the slabs
            const frame::GpuMesh& drawn = mesh.maskProxy ? *mesh.maskProxy : mesh;
            for (int pose = 0; pose < 2; ++pose) {
                const glm::mat4& model = pose == 0 ? historyWorld_[item.node] : (*in_.world)[item.node];
                std::vector<glm::vec3> points;
                points.reserve(mesh.maskPoints.size());
                for (const glm::vec3& p : mesh.maskPoints) points.emplace_back(model * glm::vec4(p, 1.0f));
                lightPyramids_[l][size_t(pose) * count + m] =
                    passes::maskPyramid(lights[l], points, halfWidth,
                                        passes::slabStart(lights[l], model, drawn.boundsMin, drawn.boundsMax));
            }
        }
    }
}

bool TemporalFrame::cameraNearMovers() const {
    // The mask cannot see a change along a ray that starts inside a changing shadow without crossing its
    // slab: if the camera-to-light segment comes near a mover (at either pose), recompute everything.
    // Several lights: any light's segment.
    const glm::vec3 camera = in_.camera->position;
    for (const frame::LightState& light : *in_.lights) {
        if (!light.present) continue;
        const bool directional = light.type == scene::LightType::Directional;
        const glm::vec3 seg = directional ? -light.direction * in_.rayReach : light.position - camera;
        const float delta = 2.0f * maskDilation(light, in_.maskSurface);
        for (uint32_t i : movers_)
            for (const auto& [mn, mx] : poseBoxes_[i]) {
                float pad = directional
                                ? delta
                                : delta * (glm::length(0.5f * (mn + mx) - light.position) + glm::length(mx - mn));
                pad += 1e-4f * glm::length(mx - mn);
                if (frame::segmentMayHitBox(camera, seg, mn - pad, mx + pad)) return true;
            }
    }
    // A mover drawn as a pyramid: a ray from a camera inside it may cross none of its faces.
    for (const auto& pyramids : lightPyramids_)
        for (const auto& p : pyramids)
            if (p && p->contains(camera, 1e-3)) return true;
    return false;
}

graph::ImageHandle TemporalFrame::addMask(graph::FrameGraph& g, const std::vector<passes::SurfaceLight>& lights,
                                          graph::ImageHandle stencil, bool keepDepth) {
    // Each light's movers into its own bit: the first drawn clears the stencil, the others add their bits.
    bool first = true;
    for (size_t i = 0; i < lights.size(); ++i) {
        if (lightMovers_[i].empty()) continue;
        stencil =
            passes_.motionMask.add(g, lights[i].frame, stencil, lightMovers_[i], {&historyWorld_, in_.world}, keepDepth,
                                   !first, lightFootprintOnly_[i], deltaMarks(uint32_t(i)), lightPyramids_[i]);
        first = false;
    }
    return stencil;
}

passes::SurfaceOutputs TemporalFrame::addSurface(graph::FrameGraph& g, const passes::PassFrame& pf,
                                                 const std::vector<passes::SurfaceLight>& lights) {
    passes::SurfaceTargets t;
    t.images = {g.usePersistent(surfaceHistory_), g.usePersistent(distanceHistory_), g.usePersistent(motionMask_)};
    if (decision_.mode == TemporalMode::Reused) return t.images;  // nothing moved: the history is the surface too
    if (decision_.mode == TemporalMode::Masked) {
        // The mask goes into the stencil of the camera's depth image; the surface pass then redraws
        // only those pixels, and the scatter pass tests the same stencil.
        t.images.depth = addMask(g, lights, t.images.depth, /*keepDepth*/ true);
        t.masked = true;
        t.bounds = surfaceRect_;
        if (surfaceMarked_) {
            // The footprints have kSurfaceBit; each light marks the pixels its changed texels can shade.
            uint32_t lightBits = 0;
            for (const passes::SurfaceLight& l : lights) lightBits |= l.frame.maskBit;
            for (size_t l = 0; l < lights.size(); ++l)
                if (surfaceRegions_[l])
                    t.images.depth = passes_.surfaceMark.add(g, lights[l].frame, t.images.depth, t.images.distance,
                                                             surfaceRegions_[l], lightBits, surfaceRect_);
            t.stencilBits = passes::kSurfaceBit;
        }
    }
    passes::SurfaceOutputs out = passes_.surface.add(g, pf, lights, &t);
    if (t.masked) surfaceMask_ = out.depth;
    return out;
}

graph::ImageHandle TemporalFrame::addScatter(graph::FrameGraph& g, const std::vector<passes::SurfaceLight>& lights,
                                             uint32_t index, passes::ScatterInputs in, graph::ImageHandle pyramid,
                                             const TemporalShadowMaps& maps) {
    passes::PassFrame pf = lights[index].frame;
    in.target = g.usePersistent(*scatterHistory_[index]);
    if (decision_.mode == TemporalMode::Reused) return in.target;
    frameMapVersion_[index] = maps.currentVersion;
    if (decision_.mode == TemporalMode::Masked) {
        // No mover changed what this light sees: its history is this frame's.
        if (lightMovers_[index].empty()) return in.target;
        // One mask image for every light (a bit each): drawn by the first light that needs it.
        if (!surfaceMask_.valid()) surfaceMask_ = addMask(g, lights, g.usePersistent(motionMask_), false);
        in.mask = surfaceMask_;
        // The first masked march counts its pixels (the coverage the mask decisions look at).
        if (!coverageCounted_) in.coverage = &coverage_;
        coverageCounted_ = true;
        // Differential re-marching: the pixels outside the movers' footprints keep their rays and are
        // corrected by the cells whose lookups changed, against the map the history was marched with.
        // (The same map as the history's: nothing they read changed.)
        const bool sameMap = maps.currentVersion != 0 && maps.currentVersion == historyMapVersion_[index];
        if (plansDelta(index) && (sameMap || (maps.currentVersion != 0 && maps.previous.valid()))) {
            in.splitByFootprint = true;
            pf.maskAlso = passes::kFootprintBit;  // the shadow volumes: only for the pixels marched whole
            pf.footprintRects = footprintRects_;
            const passes::ShadowChangeRegion& region = changeRegion_[index];
            if (!sameMap && !region.empty()) {
                in.previousShadowMap = maps.previous;
                in.region = region;
            }
        }
    }
    if (settings_.marchScale > 1) return addLowresScatter(g, pf, index, in, pyramid);  // pf: the volumes' test
    // A masked frame's volumes are rasterised under its mask: the masked march reads no other pixel.
    const auto& casters = (*in_.casters)[index].casters;
    if (!casters.empty())
        in.volumes =
            passes_.shadowVolume.add(g, pf, in.distance, casters, in.shadowMap, pyramid, in.mask, in.cameraDepth);
    pf.maskAlso = 0;  // the scatter pass splits the mask itself
    return passes_.scatter.add(g, pf, in);
}

graph::ImageHandle TemporalFrame::addScatterSum(graph::FrameGraph& g, const passes::PassFrame& pf,
                                                const std::vector<graph::ImageHandle>& images) {
    if (!in_.maskSurface || !passes_.scatterSum.canMask() || !sumHistory_.exists())
        return passes_.scatterSum.add(g, pf, images);
    graph::ImageHandle target = g.usePersistent(sumHistory_), mask;
    if (sumHistory_.valid()) {
        // Every light's image is its history: so is their sum.
        if (decision_.mode == TemporalMode::Reused) return target;
        // A light's image changed only under its bit of the mask, so the sum only under their union (at a
        // reduced march scale also where the upsample or the refine cells changed: anywhere).
        if (decision_.mode == TemporalMode::Masked && surfaceMask_.valid() && settings_.marchScale == 1)
            mask = surfaceMask_;
    }
    sumWritten_ = true;
    return passes_.scatterSum.add(g, pf, images, target, mask);
}

graph::ImageHandle TemporalFrame::addCombine(graph::FrameGraph& g, const passes::PassFrame& pf,
                                             graph::ImageHandle surface, graph::ImageHandle scatter) {
    if (!in_.maskSurface || !passes_.combine.canMask()) return passes_.combine.add(g, pf, surface, scatter);
    passes::CombineTarget target;
    target.beauty = g.usePersistent(beautyHistory_);
    if (beautyHistory_.valid()) {
        // Surface and scatter are the history's: so is their sum.
        if (decision_.mode == TemporalMode::Reused) return target.beauty;
        // Only masked pixels' surface or scatter changed: the sum changes there alone (not so at a reduced
        // march scale: the upsample and the refine cells change beyond the mask).
        if (decision_.mode == TemporalMode::Masked && surfaceMask_.valid() && settings_.marchScale == 1)
            target.mask = surfaceMask_;
    }
    beautyWritten_ = true;
    return passes_.combine.add(g, pf, surface, scatter, target);
}

void TemporalFrame::beginFrame(uint64_t frameNumber, uint64_t pixels) { coverage_.beginFrame(frameNumber, pixels); }

void TemporalFrame::finishFrame() {
    if (!active_) return;
    // The recorded frame leaves a complete result in the persistent image (masked frames keep the rest
    // from before): it becomes the history for the poses of this frame.
    for (uint32_t i = 0; i < in_.lights->size(); ++i) {
        if (scatters(i)) scatterHistory_[i]->setValid(true);
        if (cellsWritten_[i]) cellsHistory_[i]->setValid(true);
    }
    if (beautyWritten_) beautyHistory_.setValid(true);
    if (sumWritten_) sumHistory_.setValid(true);
    // A reused frame marched nothing: every history keeps the map it was marched with.
    if (decision_.mode != TemporalMode::Reused)
        for (uint32_t i = 0; i < in_.lights->size(); ++i) {
            historyMapVersion_[i] = frameMapVersion_[i];
            // The next correcting frame refreshes the next rows.
            if (deltaMarks(i).rows) ++deltaFrames_[i];
        }
    historyWorld_ = *in_.world;
    state_.committed(decision_, key_);
}

void TemporalFrame::invalidate() {
    for (auto& h : scatterHistory_) h->setValid(false);
    for (auto& h : cellsHistory_) h->setValid(false);
    beautyHistory_.setValid(false);
    sumHistory_.setValid(false);
    state_.reset();
    historyWorld_.clear();
    std::fill(historyMapVersion_.begin(), historyMapVersion_.end(), 0);
}

std::optional<double> TemporalFrame::lastMaskCoverage() {
    coverage_.collect();
    const auto& r = coverage_.lastCompleted();
    if (!r) return std::nullopt;
    return r->pixels ? double(r->samples) / double(r->pixels) : 0.0;
}

std::optional<double> TemporalFrame::maskCoverageOf(uint64_t frameNumber) {
    const std::optional<double> c = lastMaskCoverage();
    return c && coverage_.lastCompleted()->frame == frameNumber ? c : std::nullopt;
}

}  // namespace tavs::render
