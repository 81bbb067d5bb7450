#include "render/renderer.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "passes/readback_pass.h"
#include "vk/check.h"

namespace tavs::render {
namespace {

void expand(glm::vec3& mn, glm::vec3& mx, const glm::mat4& m, glm::vec3 a, glm::vec3 b) {
    for (int i = 0; i < 8; ++i) {
        glm::vec3 c((i & 1) ? b.x : a.x, (i & 2) ? b.y : a.y, (i & 4) ? b.z : a.z);
        glm::vec3 w = glm::vec3(m * glm::vec4(c, 1.0f));
        mn = glm::min(mn, w);
        mx = glm::max(mx, w);
    }
}

uint32_t bytesPerPixel(Aov a) { return a == Aov::Depth ? 4 : a == Aov::Mask ? 1 : 16; }

// The motion mask's format. D32_SFLOAT_S8_UINT first: the mask is then the stencil aspect of the
// camera's depth image, whose depth is the same 32-bit float the surface pass always uses, so the
// surface pass can run masked (and be exact). Otherwise a stencil-only or 24-bit depth format for the
// mask alone, and the surface pass is redrawn every frame.
VkFormat chooseStencilFormat(const vk::Context& ctx) {
    for (VkFormat f : {VK_FORMAT_D32_SFLOAT_S8_UINT, VK_FORMAT_S8_UINT, VK_FORMAT_D24_UNORM_S8_UINT}) {
        VkFormatProperties fp{};
        ctx.fn().vkGetPhysicalDeviceFormatProperties(ctx.physicalDevice(), f, &fp);
        const VkFormatFeatureFlags need = VK_FORMAT_FEATURE_DEPTH_STENCIL_ATTACHMENT_BIT | VK_FORMAT_FEATURE_TRANSFER_SRC_BIT;
        if ((fp.optimalTilingFeatures & need) == need) return f;
    }
    throw Error(ErrorKind::Unsupported, "the device offers no stencil attachment format");
}

VkFormat surfaceDepthFormat(VkFormat stencilFormat) {
    return stencilFormat == VK_FORMAT_D32_SFLOAT_S8_UINT ? stencilFormat : passes::kDepthFormat;
}


constexpr float kNoShadowCasters = 2.0f;  // FrameUniforms::lightPlane.w: lit, but nothing can shadow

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
      settings_(settings),
      memory_(ctx),
      resources_(ctx, memory_),
      backend_(ctx, resources_, settings.framesInFlight),
      stencilFormat_(chooseStencilFormat(ctx)),
      shadowMapPass_(ctx),
      surfacePass_(ctx, surfaceDepthFormat(stencilFormat_)),
      combinePass_(ctx),
      depthToDistancePass_(ctx),
      shadowVolumePass_(ctx),
      scatterPass_(ctx, stencilFormat_),
      maskPass_(ctx, stencilFormat_),
      maskViewPass_(ctx, stencilFormat_),
      coverage_(ctx, settings.framesInFlight),
      temporal_(settings.temporal) {
    if (settings.width == 0 || settings.height == 0 || settings.width > 16384 || settings.height > 16384)
        throwBadInput("image size must be between 1x1 and 16384x16384");
    if (settings.shadow.size < 16 || settings.shadow.size > 16384) throwBadInput("shadow map size must be between 16 and 16384");
    if (settings.framesInFlight == 0 || settings.framesInFlight > 8) throwBadInput("frames in flight must be 1..8");
    if (settings.steps == 0 || settings.steps > 4096) throwBadInput("steps must be between 1 and 4096");
    samplers_.shadowCompare = vk::Sampler(ctx, VK_FILTER_LINEAR, VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_BORDER, true);
    samplers_.shadowCompareReversedZ = vk::Sampler(ctx, VK_FILTER_LINEAR, VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_BORDER, true, true);
    samplers_.nearestClamp = vk::Sampler(ctx, VK_FILTER_NEAREST, VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE);
    samplers_.linearClamp = vk::Sampler(ctx, VK_FILTER_LINEAR, VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE);
    for (uint32_t i = 0; i < settings.framesInFlight; ++i)
        uniforms_.emplace_back(resources_, sizeof(gpu::FrameUniforms), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, true,
                               "frame_uniforms." + std::to_string(i));
    readback_.resize(settings.framesInFlight);
    noShadow_.ensure(resources_, {passes::kShadowMapFormat, 1, 1});
}

Renderer::~Renderer() {
    // Persistent resources go first, while the allocators they came from still exist.
    noShadow_.release();
    scatterHistory_.release();
    surfaceHistory_.release();
    distanceHistory_.release();
    scatterOutput_.release();
    maskOutput_.release();
    motionMask_.release();
    readback_.clear();
    gpuScene_.reset();
    uniforms_.clear();
    backend_.trimTransients();
}

void Renderer::setScene(const scene::Scene& scene) {
    scene_ = scene;
    gpuScene_ = std::make_unique<GpuScene>(resources_, scene_);
    scatterHistory_.setValid(false);
    temporal_.reset();
    historyWorld_.clear();
    // Bounds over the whole animation: the light's frustum must contain every position a mover takes.
    motionBoundsMin_ = glm::vec3(std::numeric_limits<float>::max());
    motionBoundsMax_ = glm::vec3(-std::numeric_limits<float>::max());
    float duration = 0.0f;
    for (const auto& a : scene_.animations) duration = std::max(duration, a.duration);
    const int samples = duration > 0.0f ? 64 : 1;
    const auto items = scene::drawItems(scene_);
    for (int s = 0; s < samples; ++s) {
        auto world = scene_.worldTransforms(samples > 1 ? duration * double(s) / double(samples - 1) : 0.0);
        for (const auto& it : items) {
            if (s > 0 && !it.moving) continue;
            const auto& m = scene_.meshes[it.mesh];
            if (m.positions.empty()) continue;
            expand(motionBoundsMin_, motionBoundsMax_, world[it.node], m.boundsMin, m.boundsMax);
        }
    }
    if (motionBoundsMin_.x > motionBoundsMax_.x) {
        motionBoundsMin_ = glm::vec3(-1.0f);
        motionBoundsMax_ = glm::vec3(1.0f);
    }
}

float Renderer::maskDilation() const {
    // Slab half-width: maskDilationTexels shadow-map texels (spot: the largest angle a texel subtends,
    // so the slab covers every medium point a bilinear lookup could connect to a texel the object
    // covers; directional: a texel's width in scene units). See setShadowProjection.
    // A masked surface pass also needs the surface's PCF taps covered: (2r+1)^2 bilinear lookups read
    // texels up to r + 1 texels away per axis, (r + 1) sqrt(2) in all (+ margin for rounding).
    float texels = settings_.maskDilationTexels;
    if (maskSurface_) texels = std::max(texels, float(settings_.surface.pcfRadius + 1) * 1.41421356f + 0.25f);
    return texels * light_.shadowTexel;
}

void Renderer::setShadowProjection(const HostShadowMap* hostMap) {
    if (!hostMap) {
        // tavs's own map: square, settings_.shadow.size texels; at its centre one texel subtends the
        // largest angle, 2 tan(fov / 2) / n (d atan(u) <= du).
        const float n = float(settings_.shadow.size);
        light_.shadowTexel = light_.type == scene::LightType::Spot ? 2.0f * std::tan(0.5f * light_.fov) / n : 2.0f * light_.orthoHalfWidth / n;
        light_.shadowExtent = glm::uvec2(settings_.shadow.size);
        return;
    }
    const auto& desc = hostMap->image.desc;
    const ShadowProjection p = analyzeHostShadowProjection(hostMap->viewProj, light_, desc.width, desc.height, "shadowMap");
    light_.viewProj = hostMap->viewProj;
    light_.shadowTexel = p.texel;
    light_.shadowReversedZ = hostMap->reversedZ;
    light_.shadowExtent = glm::uvec2(desc.width, desc.height);
    if (light_.type == scene::LightType::Spot) {
        light_.fov = 2.0f * p.halfFov;  // the widest ray of the map, for where mask slabs may start
        light_.znear = 0.0f;            // the host's near plane is unknown: assume geometry at any distance
    }
}

bool Renderer::cameraNearMovers(const std::vector<uint32_t>& movers) const {
    // The mask cannot see a change along a ray that starts inside a changing shadow without crossing its
    // slab: if the camera-to-light segment comes near a mover (at either pose), recompute everything.
    const auto& items = gpuScene_->items();
    const bool directional = light_.type == scene::LightType::Directional;
    const float reach = 2.0f * glm::length(motionBoundsMax_ - motionBoundsMin_) + camera_.zfar;
    const glm::vec3 seg = directional ? -light_.direction * reach : light_.position - camera_.position;
    const float delta = 2.0f * maskDilation();
    for (const auto* pose : {&historyWorld_, &world_}) {
        for (uint32_t i : movers) {
            const auto& mesh = scene_.meshes[items[i].mesh];
            glm::vec3 mn(std::numeric_limits<float>::max()), mx(-std::numeric_limits<float>::max());
            expand(mn, mx, (*pose)[items[i].node], mesh.boundsMin, mesh.boundsMax);
            float pad = directional ? delta : delta * (glm::length(0.5f * (mn + mx) - light_.position) + glm::length(mx - mn));
            pad += 1e-4f * glm::length(mx - mn);
            if (segmentMayHitBox(camera_.position, seg, mn - pad, mx + pad)) return true;
        }
    }
    return false;
}

void Renderer::decideTemporal(bool reset) {
    const uint32_t w = settings_.width, h = settings_.height;
    scatterHistory_.ensure(resources_, {passes::kHdrFormat, w, h});
    motionMask_.ensure(resources_, {stencilFormat_, w, h});
    if (maskSurface_) {
        surfaceHistory_.ensure(resources_, {passes::kHdrFormat, w, h});
        distanceHistory_.ensure(resources_, {passes::kDistanceFormat, w, h});
    }
    const auto& items = gpuScene_->items();
    movers_.clear();
    for (uint32_t i = 0; i < items.size(); ++i)
        if (items[i].moving && !scene_.meshes[items[i].mesh].indices.empty()) movers_.push_back(i);
    if (historyWorld_.size() != world_.size()) historyWorld_ = world_;
    bool moved = false;
    for (uint32_t i : movers_) moved = moved || historyWorld_[items[i].node] != world_[items[i].node];

    HistoryKey key;
    key.camera = camera_;
    key.light = light_;
    key.sigmaA = scene_.medium.sigmaA;
    key.sigmaS = scene_.medium.sigmaS;
    key.g = scene_.medium.g;
    key.steps = settings_.steps;
    key.shadow = settings_.shadow;  // with a host map its extent and projection are in key.light
    key.width = w;
    key.height = h;
    key.cameraVolumeCount = casters_.cameraVolumeCount;
    std::optional<double> coverage = lastMaskCoverage();
    lastTemporal_ = temporal_.decide(key, scatterHistory_.valid(), reset, moved, moved && cameraNearMovers(movers_), coverage);
    pendingKey_ = key;
    commitHistory_ = true;
}

passes::SurfaceOutputs Renderer::addTemporalSurface(graph::FrameGraph& g, const passes::PassFrame& pf, graph::ImageHandle shadow,
                                                    graph::ImageHandle* mask) {
    passes::SurfaceTargets t;
    t.images = {g.usePersistent(surfaceHistory_), g.usePersistent(distanceHistory_), g.usePersistent(motionMask_)};
    if (lastTemporal_.mode == TemporalMode::Reused) return t.images;  // nothing moved: the history is the surface too
    if (lastTemporal_.mode == TemporalMode::Masked) {
        // The mask goes into the stencil of the camera's depth image; the surface pass then redraws
        // only those pixels, and the scatter pass tests the same stencil.
        t.images.depth = maskPass_.add(g, pf, t.images.depth, movers_, {&historyWorld_, &world_}, /*keepDepth*/ true);
        t.masked = true;
    }
    passes::SurfaceOutputs out = surfacePass_.add(g, pf, shadow, &t);
    if (t.masked) *mask = out.depth;
    return out;
}

graph::ImageHandle Renderer::addTemporalScatter(graph::FrameGraph& g, const passes::PassFrame& pf, passes::ScatterInputs in,
                                                graph::ImageHandle mask) {
    in.target = g.usePersistent(scatterHistory_);
    if (lastTemporal_.mode == TemporalMode::Reused) return in.target;
    if (lastTemporal_.mode == TemporalMode::Masked)
        in.mask = mask.valid() ? mask : maskPass_.add(g, pf, g.usePersistent(motionMask_), movers_, {&historyWorld_, &world_});
    in.coverage = &coverage_;
    if (!casters_.casters.empty()) in.volumes = shadowVolumePass_.add(g, pf, in.distance, casters_.casters);
    return scatterPass_.add(g, pf, in);
}

std::optional<double> Renderer::lastMaskCoverage() {
    coverage_.collect();
    const auto& r = coverage_.lastCompleted();
    if (!r) return std::nullopt;
    return r->pixels ? double(r->samples) / double(r->pixels) : 0.0;
}

void Renderer::setInstances(std::vector<scene::DrawItem> items) {
    if (!gpuScene_) throw Error(ErrorKind::Runtime, "Renderer::setInstances before setScene");
    const auto& old = gpuScene_->items();
    bool same = old.size() == items.size();
    for (size_t i = 0; same && i < items.size(); ++i)
        same = old[i].mesh == items[i].mesh && old[i].node == items[i].node && old[i].moving == items[i].moving;
    if (same) return;
    for (const auto& it : items)
        if (it.mesh >= scene_.meshes.size()) throwBadInput("instance refers to unknown mesh " + std::to_string(it.mesh));
    gpuScene_->setItems(std::move(items), scene_);
    scatterHistory_.setValid(false);
    temporal_.reset();
    historyWorld_.clear();
    hostBoundsSet_ = false;
}

const graph::PhysicalImage& Renderer::scatterResult() const {
    if (!lastScatter_) throw Error(ErrorKind::Runtime, "no frame recorded yet");
    return lastScatter_->physical();
}

void Renderer::growHostBounds() {
    // The light's shadow frustum is fitted to these bounds; it must not change every frame (that would
    // invalidate the temporal history), so the bounds only grow, by a quarter more than needed.
    glm::vec3 mn(std::numeric_limits<float>::max()), mx(-std::numeric_limits<float>::max());
    for (const auto& it : gpuScene_->items()) {
        const auto& mesh = scene_.meshes[it.mesh];
        if (mesh.positions.empty()) continue;
        expand(mn, mx, world_[it.node], mesh.boundsMin, mesh.boundsMax);
    }
    if (mn.x > mx.x) return;
    const bool inside = glm::all(glm::greaterThanEqual(mn, motionBoundsMin_)) && glm::all(glm::lessThanEqual(mx, motionBoundsMax_));
    if (inside && hostBoundsSet_) return;
    glm::vec3 nmn = hostBoundsSet_ ? glm::min(mn, motionBoundsMin_) : mn;
    glm::vec3 nmx = hostBoundsSet_ ? glm::max(mx, motionBoundsMax_) : mx;
    hostBoundsSet_ = true;
    const glm::vec3 pad = 0.125f * (nmx - nmn) + 1e-3f;
    motionBoundsMin_ = nmn - pad;
    motionBoundsMax_ = nmx + pad;
}

void Renderer::resize(uint32_t width, uint32_t height) {
    if (width == 0 || height == 0 || width > 16384 || height > 16384) throwBadInput("image size must be between 1x1 and 16384x16384");
    settings_.width = width;
    settings_.height = height;
    for (auto& slot : readback_)
        for (auto& b : slot) b.reset();
}

void Renderer::record(VkCommandBuffer cmd, uint64_t frameNumber, const FrameRequest& request) {
    if (!gpuScene_) throw Error(ErrorKind::Runtime, "Renderer::record before setScene");
    const uint32_t slot = uint32_t(frameNumber % settings_.framesInFlight);
    const uint32_t w = settings_.width, h = settings_.height;

    const HostFrame* host = request.host;
    if (host) {
        if (!host->world || host->world->size() < gpuScene_->items().size()) throwBadInput("host frame: missing instance transforms");
        world_ = *host->world;
        previousWorld_ = world_;
        camera_ = host->camera;
        growHostBounds();
    } else {
        world_ = scene_.worldTransforms(request.time);
        previousWorld_ = scene_.worldTransforms(request.previousTime);
        camera_ = cameraState(scene_.camera, float(w) / float(h));
    }
    const scene::Light& sceneLight = host ? host->light : scene_.light;
    light_ = lightState(sceneLight, motionBoundsMin_, motionBoundsMax_);
    light_.present = sceneLight.intensity > 0.0f && glm::any(glm::greaterThan(sceneLight.color, glm::vec3(0.0f)));
    setShadowProjection(host ? host->shadowMap : nullptr);
    SurfaceSettings surface = settings_.surface;
    surface.shadowMapSize = settings_.shadow.size;
    const auto items = gpuScene_->items();
    casters_ = analyzeCasters(scene_, items, world_, light_, camera_.position,
                              2.0f * glm::length(motionBoundsMax_ - motionBoundsMin_) + camera_.zfar);
    scatterActive_ = light_.present && glm::any(glm::greaterThan(scene_.medium.sigmaS, glm::vec3(0.0f)));
    const bool hybrid = settings_.method != passes::ScatterMethod::Full;  // temporal marches like hybrid
    const bool temporal = scatterActive_ && settings_.method == passes::ScatterMethod::Temporal;
    // The tool path's temporal method keeps the surface images too and redraws only masked pixels.
    maskSurface_ = temporal && !host && surfacePass_.canMask();
    commitHistory_ = false;
    lastTemporal_ = {TemporalMode::Full, settings_.method == passes::ScatterMethod::Temporal ? "no in-scatter" : "not temporal"};
    if (temporal) decideTemporal(request.reset);
    // No caster can shadow anything the camera sees: the shadow map is only needed by the full marcher.
    const bool needShadowMap = light_.present && (!casters_.casters.empty() || (scatterActive_ && !hybrid));
    gpu::FrameUniforms u = frameUniforms(camera_, light_, scene_.medium, surface, w, h);
    if (light_.present && casters_.casters.empty()) u.lightPlane.w = kNoShadowCasters;
    u.ambient.w = maskDilation();
    uniforms_[slot].upload(&u, sizeof(u));

    passes::PassFrame pf;
    pf.ctx = &ctx_;
    pf.scene = gpuScene_.get();
    pf.world = &world_;
    pf.previousWorld = &previousWorld_;
    pf.uniforms = uniforms_[slot].handle();
    pf.width = w;
    pf.height = h;
    pf.cameraFar = camera_.zfar;
    pf.samplers = &samplers_;
    pf.light = &light_;

    graph::FrameGraph g;
    hostShadowMapUsed_ = needShadowMap && host && host->shadowMap;
    graph::ImageHandle shadow;
    if (hostShadowMapUsed_)
        shadow = g.importImage("host_shadow_map", host->shadowMap->image, host->shadowMap->state, host->shadowMap->final);
    else
        shadow = needShadowMap ? shadowMapPass_.add(g, pf, settings_.shadow) : g.usePersistent(noShadow_);
    passes::SurfaceOutputs surf;
    graph::ImageHandle temporalMask;  // masked frames with a masked surface pass: the mask, in its depth image
    if (host) {
        graph::ImageHandle depth = g.importImage("host_depth", host->depth, host->depthState, host->depthFinal);
        surf.distance = depthToDistancePass_.add(g, pf, depth, host->clearDepth);
    } else if (maskSurface_) {
        surf = addTemporalSurface(g, pf, shadow, &temporalMask);
    } else {
        surf = surfacePass_.add(g, pf, shadow);
    }
    graph::ImageHandle scatter;
    if (temporal) {
        passes::ScatterInputs in;
        in.shadowMap = shadow;
        in.distance = surf.distance;
        in.method = settings_.method;
        in.steps = settings_.steps;
        in.cameraVolumeCount = casters_.cameraVolumeCount;
        scatter = addTemporalScatter(g, pf, in, temporalMask);
    } else if (scatterActive_) {
        passes::ScatterInputs in;
        if (host) {
            scatterOutput_.ensure(resources_, {passes::kHdrFormat, w, h});
            in.target = g.usePersistent(scatterOutput_);
        }
        in.shadowMap = shadow;
        in.distance = surf.distance;
        in.method = settings_.method;
        in.steps = settings_.steps;
        in.cameraVolumeCount = casters_.cameraVolumeCount;
        if (hybrid && !casters_.casters.empty()) in.volumes = shadowVolumePass_.add(g, pf, surf.distance, casters_.casters);
        scatter = scatterPass_.add(g, pf, in);
    }
    if (host) {
        lastScatter_ = settings_.method == passes::ScatterMethod::Temporal && scatterActive_ ? &scatterHistory_ : &scatterOutput_;
        if (!scatterActive_) {
            // Nothing scatters: the output is exactly zero.
            scatterOutput_.ensure(resources_, {passes::kHdrFormat, w, h});
            struct Clear {
                graph::ImageHandle image;
            };
            const auto& c = g.addPass<Clear>(
                "clear_scatter", [&](graph::PassBuilder& b, Clear& d) { d.image = b.write(g.usePersistent(scatterOutput_), graph::Access::TransferDst); },
                [this](graph::PassContext& pc, const Clear& d) {
                    VkClearColorValue zero{};
                    VkImageSubresourceRange range{VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
                    ctx_.fn().vkCmdClearColorImage(pc.cmd(), pc.image(d.image).image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, &zero, 1, &range);
                });
            scatter = c.image;
        }
        // Leave the result readable by the host's shaders (the barrier comes from this declaration).
        struct Publish {
            graph::ImageHandle image;
        };
        g.addPass<Publish>(
            "publish_scatter",
            [&](graph::PassBuilder& b, Publish& d) {
                d.image = b.read(scatter, graph::Access::ShaderSampled);
                b.sideEffect();
            },
            [](graph::PassContext&, const Publish&) {});
        if (settings_.exportMask) {
            maskOutput_.ensure(resources_, {passes::kMaskViewFormat, w, h});
            const bool masked = commitHistory_ && lastTemporal_.mode == TemporalMode::Masked;
            const bool marchedAll = scatterActive_ && (!commitHistory_ || lastTemporal_.mode == TemporalMode::Full);
            graph::ImageHandle view = maskViewPass_.add(g, pf, g.usePersistent(maskOutput_),
                                                        masked ? g.usePersistent(motionMask_) : graph::ImageHandle{}, marchedAll ? 1.0f : 0.0f);
            g.addPass<Publish>(
                "publish_mask",
                [&](graph::PassBuilder& b, Publish& d) {
                    d.image = b.read(view, graph::Access::ShaderSampled);
                    b.sideEffect();
                },
                [](graph::PassContext&, const Publish&) {});
        }
        executeFrame(g, cmd, frameNumber);
        return;
    }
    graph::ImageHandle beauty = combinePass_.add(g, pf, surf.radiance, scatter);
    for (Aov a : request.readback) {
        auto& target = readback_[slot][size_t(a)];
        if (!target)
            target = std::make_unique<graph::PersistentBuffer>(std::string("readback_") + aovName(a), VK_BUFFER_USAGE_TRANSFER_DST_BIT, true);
        target->ensure(resources_, {VkDeviceSize(w) * h * bytesPerPixel(a)});
        graph::ImageHandle src = a == Aov::Beauty ? beauty : a == Aov::Surface ? surf.radiance : a == Aov::Depth ? surf.distance : scatter;
        if (a == Aov::Mask) {
            // The stencil mask only exists on masked frames; otherwise every pixel (full) or none was marched.
            const bool masked = commitHistory_ && lastTemporal_.mode == TemporalMode::Masked;
            if (masked) passes::addReadbackPass(g, pf, aovName(a), g.usePersistent(motionMask_), *target);
            else std::memset(target->physical().mapped, (scatterActive_ && lastTemporal_.mode == TemporalMode::Full) ? 1 : 0,
                             size_t(target->physical().size));
            continue;
        }
        if (src.valid()) passes::addReadbackPass(g, pf, aovName(a), src, *target);
        else std::memset(target->physical().mapped, 0, size_t(target->physical().size));  // culled scatter: exactly zero
    }
    if (request.readback.empty()) g.markOutput(beauty);
    executeFrame(g, cmd, frameNumber);
}

void Renderer::executeFrame(graph::FrameGraph& g, VkCommandBuffer cmd, uint64_t frameNumber) {
    g.compile();
    backend_.beginFrame(frameNumber);
    coverage_.beginFrame(frameNumber, uint64_t(settings_.width) * settings_.height);
    g.execute(backend_, cmd, frameNumber);
    lastPlan_ = g.plan();
    finishTemporalFrame();
}

void Renderer::finishTemporalFrame() {
    if (commitHistory_) {
        // The recorded frame leaves a complete result in the persistent image (masked frames keep the
        // rest from before): it becomes the history for the poses of this frame.
        scatterHistory_.setValid(true);
        historyWorld_ = world_;
        temporal_.committed(lastTemporal_, pendingKey_);
    }
}

std::vector<float> Renderer::readAov(Aov aov, uint64_t frameNumber) const {
    const auto& target = readback_[frameNumber % settings_.framesInFlight][size_t(aov)];
    if (!target) throw Error(ErrorKind::Runtime, std::string("AOV '") + aovName(aov) + "' was not read back this frame");
    const size_t n = size_t(settings_.width) * settings_.height;
    std::vector<float> out(n * 4);
    const float* src = static_cast<const float*>(target->physical().mapped);
    if (aov == Aov::Mask) {
        const uint8_t* bytes = static_cast<const uint8_t*>(target->physical().mapped);
        for (size_t i = 0; i < n; ++i) {
            out[4 * i + 0] = out[4 * i + 1] = out[4 * i + 2] = (bytes[i] & 1u) ? 1.0f : 0.0f;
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

std::optional<vk::FrameTimings> Renderer::lastTimings() {
    backend_.timer().collect();
    return backend_.timer().lastCompleted();
}

}  // namespace tavs::render
