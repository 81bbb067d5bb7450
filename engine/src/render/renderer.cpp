#include "render/renderer.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "passes/publish_pass.h"
#include "passes/readback_pass.h"
#include "passes/upload_pass.h"
#include "vk/check.h"

namespace tavs::render {
namespace {

uint32_t bytesPerPixel(Aov a) { return a == Aov::Depth ? 4 : a == Aov::Mask ? 1 : 16; }

// The motion mask's format. D32_SFLOAT_S8_UINT first: the mask is then the stencil aspect of the
// camera's depth image, whose depth is the same 32-bit float the surface pass always uses, so the
// surface pass can run masked (and be exact). Otherwise a stencil-only or 24-bit depth format for the
// mask alone, and the surface pass is redrawn every frame.
VkFormat chooseStencilFormat(const vk::Context& ctx) {
    for (VkFormat f : {VK_FORMAT_D32_SFLOAT_S8_UINT, VK_FORMAT_S8_UINT, VK_FORMAT_D24_UNORM_S8_UINT}) {
        VkFormatProperties fp{};
        ctx.fn().vkGetPhysicalDeviceFormatProperties(ctx.physicalDevice(), f, &fp);
        const VkFormatFeatureFlags need =
            VK_FORMAT_FEATURE_DEPTH_STENCIL_ATTACHMENT_BIT | VK_FORMAT_FEATURE_TRANSFER_SRC_BIT;
        if ((fp.optimalTilingFeatures & need) == need) return f;
    }
    throw Error(ErrorKind::Unsupported, "the device offers no stencil attachment format");
}

VkFormat surfaceDepthFormat(VkFormat stencilFormat) {
    return stencilFormat == VK_FORMAT_D32_SFLOAT_S8_UINT ? stencilFormat : passes::kDepthFormat;
}

TemporalFrameSettings temporalSettings(const RendererSettings& s) {
    TemporalFrameSettings t;
    t.decisions = s.temporal;
    t.maskDilationTexels = s.maskDilationTexels;
    t.surfacePcfRadius = s.surface.pcfRadius;
    t.steps = s.steps;
    t.shadow = s.shadow;
    t.marchScale = s.marchScale;
    t.refine = s.refine;
    return t;
}

const RendererSettings& checked(const RendererSettings& s) {
    if (s.width == 0 || s.height == 0 || s.width > 16384 || s.height > 16384)
        throwBadInput("image size must be between 1x1 and 16384x16384");
    if (s.shadow.size < 16 || s.shadow.size > 16384) throwBadInput("shadow map size must be between 16 and 16384");
    if (s.framesInFlight == 0 || s.framesInFlight > 8) throwBadInput("frames in flight must be 1..8");
    if (s.steps == 0 || s.steps > 4096) throwBadInput("steps must be between 1 and 4096");
    if (s.marchScale != 1 && s.marchScale != 2 && s.marchScale != 4)
        throwBadInput("march scale must be 1, 2 or 4 (got " + std::to_string(s.marchScale) + ")");
    return s;
}

}  // namespace

const char* aovName(Aov a) {
    switch (a) {
        case Aov::Beauty: return "beauty";
        case Aov::Surface: return "surface";
        case Aov::Depth: return "depth";
        case Aov::Scatter: return "scatter";
        case Aov::Mask: return "mask";
        default: return "?";
    }
}

std::optional<Aov> aovFromName(const std::string& name) {
    for (int i = 0; i < int(Aov::Count); ++i)
        if (name == aovName(Aov(i))) return Aov(i);
    return std::nullopt;
}

Renderer::Renderer(const vk::Context& ctx, const RendererSettings& settings)
    : ctx_(ctx),
      settings_(checked(settings)),
      memory_(ctx),
      resources_(ctx, memory_),
      backend_(ctx, resources_, settings.framesInFlight),
      stencilFormat_(chooseStencilFormat(ctx)),
      passes_(ctx, stencilFormat_, surfaceDepthFormat(stencilFormat_), settings.march == frame::MarchMode::Minmax,
              settings.method == frame::ScatterMethod::Temporal || settings.marchScale > 1,
              settings.method == frame::ScatterMethod::Temporal && settings.temporal.differential,
              settings.slabCapacity),
      temporal_(ctx, resources_, passes_, stencilFormat_, temporalSettings(settings), settings.framesInFlight) {
    samplers_.shadowCompare = vk::Sampler(ctx, VK_FILTER_LINEAR, VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_BORDER, true);
    samplers_.shadowCompareReversedZ =
        vk::Sampler(ctx, VK_FILTER_LINEAR, VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_BORDER, true, true);
    samplers_.nearestClamp = vk::Sampler(ctx, VK_FILTER_NEAREST, VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE);
    // One slice per light, each at an offset the device can bind.
    const VkDeviceSize align = std::max<VkDeviceSize>(ctx.info().limits.minUniformBufferOffsetAlignment, 16);
    uniformStride_ = (sizeof(gpu::FrameUniforms) + align - 1) / align * align;
    for (uint32_t i = 0; i < settings.framesInFlight; ++i)
        uniforms_.emplace_back(resources_, uniformStride_ * gpu::kMaxLights, VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, true,
                               "frame_uniforms." + std::to_string(i));
    readback_.resize(settings.framesInFlight);
    shadowReadback_.resize(settings.framesInFlight);
    noShadow_.ensure(resources_, {passes::kShadowMapFormat, 1, 1});
    for (uint32_t i = 0; i < gpu::kMaxLights; ++i)
        keptSilhouettes_.push_back(std::make_unique<passes::KeptSilhouettes>(resources_, "." + std::to_string(i)));
}

Renderer::~Renderer() {
    // On tavs's own device nobody else waits for the queue: wait here, so that a renderer destroyed with
    // frames in flight (an error path, in any order of destruction) frees nothing the device still uses.
    // A host waits itself before destroying the pass (tavs.h).
    if (ctx_.ownsDevice()) ctx_.fn().vkDeviceWaitIdle(ctx_.device());
    // Persistent resources go first, while the allocators they came from still exist (the temporal
    // frame's history is a member declared after the allocators, so it goes before them too).
    noShadow_.release();
    shadowCache_.release();
    for (auto& k : keptSilhouettes_) k->release();
    scatterOutput_.release();
    maskOutput_.release();
    readback_.clear();
    shadowReadback_.clear();
    gpuScene_.reset();
    uniforms_.clear();
    backend_.trimTransients();
}

void Renderer::setScene(const scene::Scene& scene) {
    scene_ = scene;
    gpuScene_ = std::make_unique<frame::GpuScene>(resources_, scene_);
    temporal_.invalidate();
    shadowCache_.invalidate();
    for (auto& k : keptSilhouettes_) k->invalidate();
    lightBounds_.fitAnimation(scene_);
}

void Renderer::addMesh(scene::Mesh mesh) {
    if (!gpuScene_) throw Error(ErrorKind::Runtime, "Renderer::addMesh before setScene");
    gpuScene_->addMesh(mesh);  // first: a failure leaves the scene as it was
    scene_.meshes.push_back(std::move(mesh));
}

void Renderer::setCamera(const scene::Camera& camera) {
    scene_.camera = camera;
    scene_.camera.node = -1;
}

void Renderer::setLight(const scene::Light& light) {
    scene_.lights = {light};
    scene_.lights[0].node = -1;
}

void Renderer::setShadowProjection(frame::LightState& light, const frame::HostShadowMap* hostMap) const {
    if (!hostMap) {
        // tavs's own map: square, settings_.shadow.size texels; at its centre one texel subtends the
        // largest angle, 2 tan(fov / 2) / n (d atan(u) <= du).
        // A point light's cube faces are 90-degree maps of the same size: 2 / n at a face's centre.
        const float n = float(settings_.shadow.size);
        light.shadowTexel = light.type == scene::LightType::Directional ? 2.0f * light.orthoHalfWidth / n
                                                                        : 2.0f * std::tan(0.5f * light.fov) / n;
        light.shadowExtent = passes::shadowMapExtent(light, settings_.shadow);
        const uint32_t limit = ctx_.info().limits.maxImageDimension2D;
        if (light.shadowExtent.x > limit)
            throw Error(ErrorKind::Unsupported,
                        "point light: a shadow map of " + std::to_string(settings_.shadow.size) +
                            " texels per cube face needs a " + std::to_string(light.shadowExtent.x) + "x" +
                            std::to_string(light.shadowExtent.y) + " atlas, above the device's limit of " +
                            std::to_string(limit));
        return;
    }
    if (light.type == scene::LightType::Point)
        throw Error(ErrorKind::Unsupported,
                    "shadowMap: a host shadow map for a point light is not supported (tavs renders the point "
                    "light's cube faces itself; pass no shadow map)");
    const auto& desc = hostMap->image.desc;
    const frame::ShadowProjection p =
        frame::analyzeHostShadowProjection(hostMap->viewProj, light, desc.width, desc.height, "shadowMap");
    light.viewProj = hostMap->viewProj;
    light.shadowTexel = p.texel;
    light.shadowReversedZ = hostMap->reversedZ;
    light.shadowExtent = glm::uvec2(desc.width, desc.height);
    if (light.type == scene::LightType::Spot) {
        light.fov = 2.0f * p.halfFov;  // the widest ray of the map, for where mask slabs may start
        light.znear = 0.0f;            // the host's near plane is unknown: assume geometry at any distance
    }
}

void Renderer::setInstances(std::vector<scene::DrawItem> items) {
    if (!gpuScene_) throw Error(ErrorKind::Runtime, "Renderer::setInstances before setScene");
    const auto& old = gpuScene_->items();
    bool same = old.size() == items.size();
    for (size_t i = 0; same && i < items.size(); ++i)
        same = old[i].mesh == items[i].mesh && old[i].node == items[i].node && old[i].moving == items[i].moving;
    if (same) return;
    for (const auto& it : items)
        if (it.mesh >= scene_.meshes.size())
            throwBadInput("instance refers to unknown mesh " + std::to_string(it.mesh));
    gpuScene_->setItems(std::move(items), scene_);
    temporal_.invalidate();
    shadowCache_.invalidate();
    for (auto& k : keptSilhouettes_) k->invalidate();
    lightBounds_.forget();
}

const graph::PhysicalImage& Renderer::scatterResult() const {
    if (!hostFrameRecorded_) throw Error(ErrorKind::Runtime, "no frame recorded yet");
    return hostOutputIsHistory_ ? temporal_.scatterHistory().physical() : scatterOutput_.physical();
}

void Renderer::resize(uint32_t width, uint32_t height) {
    if (width == 0 || height == 0 || width > 16384 || height > 16384)
        throwBadInput("image size must be between 1x1 and 16384x16384");
    settings_.width = width;
    settings_.height = height;
    for (auto& slot : readback_)
        for (auto& b : slot) b.reset();
}

void Renderer::prepareLights(const HostFrame* host, float rayReach) {
    std::vector<scene::Light> sceneLights = host ? host->lights : scene_.lightsAt(world_);
    if (sceneLights.size() > scene::kMaxLights)
        throwBadInput("a scene may hold at most " + std::to_string(scene::kMaxLights) + " lights, not " +
                      std::to_string(sceneLights.size()));
    if (sceneLights.empty()) {
        // No light: one absent light keeps every per-light path in place (ambient only, nothing scatters).
        sceneLights.emplace_back();
        sceneLights[0].intensity = 0.0f;
    }
    const size_t n = sceneLights.size();
    lights_.assign(n, {});
    casters_.assign(n, {});
    scatterActive_ = false;
    for (size_t i = 0; i < n; ++i) {
        const scene::Light& sl = sceneLights[i];
        if (sl.type == scene::LightType::Point && settings_.march == frame::MarchMode::Minmax)
            throw Error(ErrorKind::Unsupported,
                        "the minmax march does not support a point light (use the plain march)");
        frame::LightState& light = lights_[i];
        light = frame::lightState(sl, lightBounds_.min(), lightBounds_.max());
        light.present = sl.intensity > 0.0f && glm::any(glm::greaterThan(sl.color, glm::vec3(0.0f)));
        setShadowProjection(light, host && i == 0 ? host->shadowMap : nullptr);  // the host's map is light 0's
        casters_[i] = frame::analyzeCasters(scene_, gpuScene_->items(), world_, light, camera_.position, rayReach);
        scatterActive_ = scatterActive_ || lightScatters(uint32_t(i));
    }
}

Renderer::FramePlan Renderer::prepareFrame(uint64_t frameNumber, const FrameRequest& request) {
    const uint32_t w = settings_.width, h = settings_.height;
    FramePlan plan;
    plan.host = request.host;
    const HostFrame* host = request.host;
    if (host) {
        if (!host->world || host->world->size() < gpuScene_->items().size())
            throwBadInput("host frame: missing instance transforms");
        world_ = *host->world;
        camera_ = host->camera;
        lightBounds_.growToContain(scene_, gpuScene_->items(), world_);
    } else {
        // The camera and the light follow their nodes like the meshes, at the same time.
        world_ = scene_.worldTransforms(request.time);
        camera_ = frame::cameraState(scene_.cameraAt(world_), float(w) / float(h));
    }
    const float rayReach = lightBounds_.reach() + camera_.zfar;
    prepareLights(host, rayReach);
    const size_t n = lights_.size();
    plan.hybrid = settings_.method != frame::ScatterMethod::Full;  // temporal marches like hybrid
    plan.temporal = scatterActive_ && settings_.method == frame::ScatterMethod::Temporal;
    // The tool path's temporal method keeps the surface images too and redraws only masked pixels.
    plan.maskSurface = plan.temporal && !host && passes_.surface.canMask();
    if (plan.temporal) {
        TemporalInputs in;
        in.scene = &scene_;
        in.gpuScene = gpuScene_.get();
        in.world = &world_;
        in.camera = &camera_;
        in.lights = &lights_;
        in.casters = &casters_;
        in.rayReach = rayReach;
        in.sceneMin = lightBounds_.min();
        in.sceneMax = lightBounds_.max();
        in.width = w;
        in.height = h;
        in.maskSurface = plan.maskSurface;
        in.reset = request.reset;
        temporal_.decide(in);
    } else {
        temporal_.idle(settings_.method == frame::ScatterMethod::Temporal ? "no in-scatter" : "not temporal");
    }
    // The temporal method keeps the shadow maps while the light holds still (a reused frame needs no
    // shadow map: building the cache there would be the one pass it runs).
    plan.cacheShadows = plan.temporal && temporal_.decision().mode != TemporalMode::Reused;
    plan.readShadowMaps = request.readShadowMaps;
    frame::SurfaceSettings surface = settings_.surface;
    surface.shadowMapSize = settings_.shadow.size;
    plan.slot = uint32_t(frameNumber % settings_.framesInFlight);
    plan.needShadowMap.assign(n, false);
    for (size_t i = 0; i < n; ++i) {
        const frame::LightState& light = lights_[i];
        const frame::CasterAnalysis& casters = casters_[i];
        // No caster can shadow anything the camera sees: the shadow map is only needed by the full marcher.
        plan.needShadowMap[i] =
            light.present && (!casters.casters.empty() || (lightScatters(uint32_t(i)) && !plan.hybrid));
        gpu::FrameUniforms u = frame::frameUniforms(camera_, light, scene_.medium, surface, w, h);
        u.lightMode.x = !light.present            ? gpu::kLightAbsent
                        : casters.casters.empty() ? gpu::kLightUnshadowed
                                                  : gpu::kLightShadowed;
        u.mask.x = temporal_.maskDilation(light, plan.maskSurface);
        if (i > 0) u.ambient = glm::vec4(0.0f);  // the surface's ambient term is added once, with light 0
        uniforms_[plan.slot].upload(&u, sizeof(u), uniformStride_ * i);
    }

    plan.pf.ctx = &ctx_;
    plan.pf.scene = gpuScene_.get();
    plan.pf.world = &world_;
    plan.pf.uniforms = uniforms_[plan.slot].handle();
    plan.pf.width = w;
    plan.pf.height = h;
    plan.pf.cameraFar = camera_.zfar;
    plan.pf.camera = &camera_;
    plan.pf.cullHiddenFaces = settings_.cullHiddenFaces;
    plan.pf.samplers = &samplers_;
    plan.pf.light = &lights_[0];
    for (size_t i = 0; i < n; ++i) {
        passes::PassFrame lf = plan.pf;
        lf.uniformOffset = uniformStride_ * i;
        lf.light = &lights_[i];
        if (n > 1) lf.lightTag = "[light " + std::to_string(i) + "]";
        lf.maskBit = 1u << i;
        if (settings_.keepSilhouettes) lf.keptSilhouettes = keptSilhouettes_[i].get();
        lf.boundsProxies = settings_.boundsProxies;
        plan.lightFrames.push_back(std::move(lf));
    }
    return plan;
}

bool Renderer::lightScatters(uint32_t index) const {
    return lights_[index].present && glm::any(glm::greaterThan(scene_.medium.sigmaS, glm::vec3(0.0f)));
}

std::vector<passes::SurfaceLight> Renderer::addShadowMaps(graph::FrameGraph& g, const FramePlan& plan) {
    const HostFrame* host = plan.host;
    std::vector<passes::SurfaceLight> out;
    hostShadowMapUsed_ = false;
    for (size_t i = 0; i < plan.lightFrames.size(); ++i) {
        passes::SurfaceLight l{plan.lightFrames[i], {}};
        if (i == 0 && plan.needShadowMap[i] && host && host->shadowMap) {
            // The host may give light 0's shadow map; tavs renders every other light's.
            hostShadowMapUsed_ = true;
            l.shadowMap = g.importImage("host_shadow_map", host->shadowMap->image, host->shadowMap->state,
                                        host->shadowMap->final);
        } else if (!plan.needShadowMap[i]) {
            l.shadowMap = g.usePersistent(noShadow_);
        } else if (plan.cacheShadows) {
            l.shadowMap = shadowCache_.add(g, resources_, passes_.shadowMap, l.frame, settings_.shadow, uint32_t(i));
        } else {
            l.shadowMap = passes_.shadowMap.add(g, l.frame, settings_.shadow);
        }
        out.push_back(std::move(l));
    }
    return out;
}

passes::SurfaceOutputs Renderer::addSurface(graph::FrameGraph& g, const FramePlan& plan,
                                            const std::vector<passes::SurfaceLight>& lights) {
    if (const HostFrame* host = plan.host) {
        passes::SurfaceOutputs surf;
        graph::ImageHandle depth = g.importImage("host_depth", host->depth, host->depthState, host->depthFinal);
        surf.distance = passes_.depthToDistance.add(g, plan.pf, depth, host->clearDepth);
        return surf;
    }
    if (plan.maskSurface) return temporal_.addSurface(g, plan.pf, lights);
    return passes_.surface.add(g, plan.pf, lights);
}

graph::ImageHandle Renderer::addScatter(graph::FrameGraph& g, const FramePlan& plan,
                                        const std::vector<passes::SurfaceLight>& lights,
                                        const passes::SurfaceOutputs& surf) {
    if (!scatterActive_) return {};
    std::vector<graph::ImageHandle> images;
    for (uint32_t i = 0; i < lights.size(); ++i)
        if (lightScatters(i)) images.push_back(addLightScatter(g, plan, lights, i, surf));
    // One light: its image is the scatter AOV (and the host's output); several: their sum (on the host
    // path written into the published output).
    if (lights.size() == 1) return images[0];
    if (plan.maskSurface) return temporal_.addScatterSum(g, plan.pf, images);
    graph::ImageHandle target;
    if (plan.host) {
        scatterOutput_.ensure(resources_, {passes::kHdrFormat, settings_.width, settings_.height});
        target = g.usePersistent(scatterOutput_);
    }
    return passes_.scatterSum.add(g, plan.pf, images, target);
}

graph::ImageHandle Renderer::addLightScatter(graph::FrameGraph& g, const FramePlan& plan,
                                             const std::vector<passes::SurfaceLight>& lights, uint32_t index,
                                             const passes::SurfaceOutputs& surf) {
    const graph::ImageHandle distance = surf.distance;
    const passes::PassFrame& pf = lights[index].frame;
    const frame::CasterAnalysis& casters = casters_[index];
    passes::ScatterInputs in;
    in.shadowMap = lights[index].shadowMap;
    in.distance = distance;
    in.method = settings_.method;
    in.steps = settings_.steps;
    in.cameraVolumeCount = casters.cameraVolumeCount;
    in.cameraDepth = surf.depth;
    const graph::ImageHandle pyramid = addPyramid(g, plan, index, in.shadowMap);
    if (plan.readShadowMaps && pyramid.valid()) addPyramidReadback(g, plan, index, pyramid);
    if (settings_.march == frame::MarchMode::Minmax) in.pyramid = pyramid;
    if (plan.temporal) {
        // Differential re-marching compares this frame's map with the one the history was marched with,
        // where both are maps tavs keeps.
        TemporalShadowMaps maps;
        if (plan.cacheShadows && plan.needShadowMap[index] && !(hostShadowMapUsed_ && index == 0)) {
            maps.currentVersion = shadowCache_.version(index);
            const uint64_t history = temporal_.historyMapVersion(index);
            if (temporal_.plansDelta(index) && history != maps.currentVersion)
                maps.previous = shadowCache_.keptMap(g, index, history);
        }
        return temporal_.addScatter(g, lights, index, in, pyramid, maps);
    }
    if (plan.host && lights.size() == 1) {  // several lights: scatter_sum writes the output
        scatterOutput_.ensure(resources_, {passes::kHdrFormat, settings_.width, settings_.height});
        in.target = g.usePersistent(scatterOutput_);
    }
    if (plan.hybrid && !casters.casters.empty())
        in.volumes =
            passes_.shadowVolume.add(g, pf, distance, casters.casters, in.shadowMap, pyramid, {}, in.cameraDepth);
    if (settings_.marchScale > 1) return addLowresScatter(g, pf, in, distance);
    return passes_.scatter.add(g, pf, in);
}

graph::ImageHandle Renderer::addLowresScatter(graph::FrameGraph& g, const passes::PassFrame& pf,
                                              const passes::ScatterInputs& in, graph::ImageHandle distance) {
    const uint32_t scale = settings_.marchScale;
    // Each sample marches its sample pixel's own ray, distance and volume bounds (common/lowres.glsl).
    passes::ScatterInputs low = in;
    low.target = {};
    low.pixelScale = scale;
    low.name = "march_lowres";
    const graph::ImageHandle samples = passes_.scatter.add(g, pf, low);
    if (!distanceMinMax_.valid()) distanceMinMax_ = passes_.distanceMinMax.add(g, pf, distance, scale);
    const graph::ImageHandle cells =
        passes_.refineClassify.addCells(g, pf, samples, distanceMinMax_, scale, settings_.refine);
    passes::RefineMarkInputs marks;
    marks.cells = cells;
    marks.scale = scale;
    marks.stencil = refineMask_;
    refineMask_ = passes_.refineClassify.addMarks(g, pf, marks);
    // The refined pixels' march into an image of their own (a new one: only they are read), which the
    // upsample blends in by the cells' weights.
    passes::ScatterInputs refine = in;
    refine.target = {};
    refine.mask = refineMask_;
    refine.name = "march_refine";
    const graph::ImageHandle refined = passes_.scatter.add(g, pf, refine);
    return passes_.upsample.add(g, pf, samples, distance, cells, refined, scale, settings_.refine, in.target);
}

glm::uvec2 Renderer::mapExtent(const FramePlan& plan, uint32_t index) const {
    return hostShadowMapUsed_ && index == 0
               ? glm::uvec2(plan.host->shadowMap->image.desc.width, plan.host->shadowMap->image.desc.height)
               : passes::shadowMapExtent(lights_[index], settings_.shadow);
}

graph::ImageHandle Renderer::addPyramid(graph::FrameGraph& g, const FramePlan& plan, uint32_t index,
                                        graph::ImageHandle shadow) {
    // The minmax march and the shadow volumes' slabs read it, and without a caster in view there is nothing to
    // decide. A frame that reuses the history culls it with the march.
    if ((settings_.march != frame::MarchMode::Minmax && !plan.hybrid) || !plan.needShadowMap[index] ||
        casters_[index].casters.empty())
        return {};
    const glm::uvec2 extent = mapExtent(plan, index);
    // tavs's own map on a temporal frame: the pyramid is kept and rebuilt only when the map changed.
    if (plan.cacheShadows && !(hostShadowMapUsed_ && index == 0))
        return shadowCache_.addPyramid(g, resources_, passes_.shadowMinMax, plan.lightFrames[index], index, shadow,
                                       extent);
    return passes_.shadowMinMax.add(g, plan.lightFrames[index], shadow, extent);
}

void Renderer::addHostOutputs(graph::FrameGraph& g, const FramePlan& plan, graph::ImageHandle scatter) {
    hostOutputIsHistory_ = plan.temporal && lights_.size() == 1;  // several lights publish scatter_sum's image
    hostFrameRecorded_ = true;
    if (!scatterActive_) {
        // Nothing scatters: the output is exactly zero.
        scatterOutput_.ensure(resources_, {passes::kHdrFormat, settings_.width, settings_.height});
        scatter = passes::addClearPass(g, plan.pf, "clear_scatter", g.usePersistent(scatterOutput_));
    }
    passes::addPublishPass(g, "publish_scatter", scatter);
    if (!settings_.exportMask) return;
    maskOutput_.ensure(resources_, {passes::kMaskViewFormat, settings_.width, settings_.height});
    const bool marchedAll = scatterActive_ && temporal_.marchesAll();
    graph::ImageHandle view = passes_.maskView.add(
        g, plan.pf, g.usePersistent(maskOutput_),
        temporal_.masked() ? g.usePersistent(temporal_.maskImage()) : graph::ImageHandle{}, marchedAll ? 1.0f : 0.0f);
    passes::addPublishPass(g, "publish_mask", view);
}

void Renderer::addShadowReadbacks(graph::FrameGraph& g, const FramePlan& plan,
                                  const std::vector<passes::SurfaceLight>& maps) {
    for (size_t i = 0; i < maps.size(); ++i) {
        ShadowReadback& r = shadowReadback_[plan.slot][i];
        r.extent = r.pyramidMap = {0, 0};
        if (!plan.needShadowMap[i] || (i == 0 && hostShadowMapUsed_)) continue;
        r.extent = passes::shadowMapExtent(lights_[i], settings_.shadow);
        if (!r.buffer)
            r.buffer = std::make_unique<graph::PersistentBuffer>(plan.lightFrames[i].passName("readback_shadow_map"),
                                                                 VK_BUFFER_USAGE_TRANSFER_DST_BIT, true);
        r.buffer->ensure(resources_, {VkDeviceSize(r.extent.x) * r.extent.y * 4});
        passes::addReadbackPass(g, plan.pf, plan.lightFrames[i].passName("shadow_map"), maps[i].shadowMap, *r.buffer);
    }
}

void Renderer::addPyramidReadback(graph::FrameGraph& g, const FramePlan& plan, uint32_t index,
                                  graph::ImageHandle pyramid) {
    ShadowReadback& r = shadowReadback_[plan.slot][index];
    r.pyramidMap = mapExtent(plan, index);
    const glm::uvec2 atlas = passes::minmaxAtlasExtent(r.pyramidMap);
    if (!r.pyramid)
        r.pyramid = std::make_unique<graph::PersistentBuffer>(plan.lightFrames[index].passName("readback_pyramid"),
                                                              VK_BUFFER_USAGE_TRANSFER_DST_BIT, true);
    r.pyramid->ensure(resources_, {VkDeviceSize(atlas.x) * atlas.y * 8});
    passes::addReadbackPass(g, plan.pf, plan.lightFrames[index].passName("shadow_minmax"), pyramid, *r.pyramid);
}

void Renderer::addReadbacks(graph::FrameGraph& g, const FramePlan& plan, const std::vector<Aov>& aovs,
                            const passes::SurfaceOutputs& surf, graph::ImageHandle scatter, graph::ImageHandle beauty) {
    for (Aov a : aovs) {
        auto& target = readback_[plan.slot][size_t(a)];
        if (!target)
            target = std::make_unique<graph::PersistentBuffer>(std::string("readback_") + aovName(a),
                                                               VK_BUFFER_USAGE_TRANSFER_DST_BIT, true);
        // Whole 32-bit words, so a fill pass covers every byte of a 1-byte-per-pixel AOV.
        const VkDeviceSize bytes = VkDeviceSize(settings_.width) * settings_.height * bytesPerPixel(a);
        target->ensure(resources_, {(bytes + 3) / 4 * 4});
        if (a == Aov::Mask) {
            // The stencil mask only exists on masked frames; otherwise every pixel (full) or none was marched.
            // Reduced-resolution marching: the refine mask, the pixels marched at full resolution.
            if (refineMask_.valid())
                passes::addReadbackPass(g, plan.pf, aovName(a), refineMask_, *target);
            else if (temporal_.masked())
                passes::addReadbackPass(g, plan.pf, aovName(a), g.usePersistent(temporal_.maskImage()), *target);
            else
                passes::addReadbackFillPass(g, plan.pf, aovName(a),
                                            scatterActive_ && temporal_.marchesAll() ? 0x01010101u : 0u, *target);
            continue;
        }
        graph::ImageHandle src = a == Aov::Beauty    ? beauty
                                 : a == Aov::Surface ? surf.radiance
                                 : a == Aov::Depth   ? surf.distance
                                                     : scatter;
        if (src.valid())
            passes::addReadbackPass(g, plan.pf, aovName(a), src, *target);
        else
            passes::addReadbackFillPass(g, plan.pf, aovName(a), 0u, *target);  // culled scatter: exactly zero
    }
}

void Renderer::record(VkCommandBuffer cmd, uint64_t frameNumber, const FrameRequest& request) {
    if (!gpuScene_) throw Error(ErrorKind::Runtime, "Renderer::record before setScene");
    shadowCache_.beginFrame();
    for (auto& k : keptSilhouettes_) k->beginFrame();
    const FramePlan plan = prepareFrame(frameNumber, request);
    graph::FrameGraph g;
    distanceMinMax_ = {};
    refineMask_ = {};
    frame::StagedUploads& uploads = gpuScene_->uploads();
    uploads.retire(frameNumber, settings_.framesInFlight);
    const bool uploading = uploads.pending();
    if (uploading) passes::addUploadPass(g, plan.pf, uploads.copies());
    const std::vector<passes::SurfaceLight> lights = addShadowMaps(g, plan);
    if (request.readShadowMaps) addShadowReadbacks(g, plan, lights);
    passes::SurfaceOutputs surf = addSurface(g, plan, lights);
    graph::ImageHandle scatter = addScatter(g, plan, lights, surf);
    if (plan.host) {
        addHostOutputs(g, plan, scatter);
    } else {
        graph::ImageHandle beauty = plan.maskSurface ? temporal_.addCombine(g, plan.pf, surf.radiance, scatter)
                                                     : passes_.combine.add(g, plan.pf, surf.radiance, scatter);
        addReadbacks(g, plan, request.readback, surf, scatter, beauty);
        if (request.readback.empty()) g.markOutput(beauty);
    }
    executeFrame(g, cmd, frameNumber);
    if (uploading) uploads.recorded(frameNumber);
}

void Renderer::executeFrame(graph::FrameGraph& g, VkCommandBuffer cmd, uint64_t frameNumber) {
    g.compile();
    backend_.beginFrame(frameNumber);
    // The mask's coverage is counted where it is marched: on the reduced grid at a march scale above 1.
    const glm::uvec2 marched = passes::lowresExtent(settings_.width, settings_.height, settings_.marchScale);
    temporal_.beginFrame(frameNumber, uint64_t(marched.x) * marched.y);
    g.execute(backend_, cmd, frameNumber);
    shadowCache_.commit();
    for (auto& k : keptSilhouettes_) k->commit();
    lastPlan_ = g.plan();
    temporal_.finishFrame();
}

std::vector<float> Renderer::readAov(Aov aov, uint64_t frameNumber) const {
    const auto& target = readback_[frameNumber % settings_.framesInFlight][size_t(aov)];
    if (!target)
        throw Error(ErrorKind::Runtime, std::string("AOV '") + aovName(aov) + "' was not read back this frame");
    const size_t n = size_t(settings_.width) * settings_.height;
    std::vector<float> out(n * 4);
    const float* src = static_cast<const float*>(target->physical().mapped);
    if (aov == Aov::Mask) {
        const uint8_t* bytes = static_cast<const uint8_t*>(target->physical().mapped);
        for (size_t i = 0; i < n; ++i) {
            out[4 * i + 0] = out[4 * i + 1] = out[4 * i + 2] = bytes[i] != 0 ? 1.0f : 0.0f;
            out[4 * i + 3] = 1.0f;
        }
    } else if (aov == Aov::Depth) {
        for (size_t i = 0; i < n; ++i) {
            out[4 * i + 0] = out[4 * i + 1] = out[4 * i + 2] = src[i];
            out[4 * i + 3] = 1.0f;
        }
    } else {
        std::memcpy(out.data(), src, n * 16);
    }
    return out;
}

std::vector<float> Renderer::readShadowMap(uint32_t light, uint64_t frameNumber, glm::uvec2* extent) const {
    const ShadowReadback& r = shadowReadback_.at(frameNumber % settings_.framesInFlight).at(light);
    if (extent) *extent = r.extent;
    if (!r.buffer || r.extent.x == 0) return {};
    const float* src = static_cast<const float*>(r.buffer->physical().mapped);
    return std::vector<float>(src, src + size_t(r.extent.x) * r.extent.y);
}

std::vector<float> Renderer::readPyramid(uint32_t light, uint64_t frameNumber, glm::uvec2* mapExtent) const {
    const ShadowReadback& r = shadowReadback_.at(frameNumber % settings_.framesInFlight).at(light);
    if (mapExtent) *mapExtent = r.pyramidMap;
    if (!r.pyramid || r.pyramidMap.x == 0) return {};
    // The atlas's texels outside every level are never written: only the levels are returned.
    const glm::uvec2 atlas = passes::minmaxAtlasExtent(r.pyramidMap);
    const float* src = static_cast<const float*>(r.pyramid->physical().mapped);
    std::vector<float> out;
    for (uint32_t k = 0; k < passes::minmaxLevelCount(r.pyramidMap); ++k) {
        const glm::uvec2 o = passes::minmaxLevelOrigin(r.pyramidMap, k), n = passes::minmaxLevelExtent(r.pyramidMap, k);
        for (uint32_t y = 0; y < n.y; ++y) {
            const float* row = src + (size_t(o.y + y) * atlas.x + o.x) * 2;
            out.insert(out.end(), row, row + size_t(n.x) * 2);
        }
    }
    return out;
}

std::optional<vk::FrameTimings> Renderer::lastTimings() {
    backend_.timer().collect();
    return backend_.timer().lastCompleted();
}

}  // namespace tavs::render
