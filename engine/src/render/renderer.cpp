#include "render/renderer.h"

#include <algorithm>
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

uint32_t bytesPerPixel(Aov a) { return a == Aov::Depth ? 4 : 16; }

constexpr float kNoShadowCasters = 2.0f;  // FrameUniforms::lightPlane.w: lit, but nothing can shadow

}  // namespace

const char* aovName(Aov a) {
    switch (a) {
        case Aov::Beauty: return "beauty";
        case Aov::Surface: return "surface";
        case Aov::Depth: return "depth";
        case Aov::Scatter: return "scatter";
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
      shadowMapPass_(ctx),
      surfacePass_(ctx),
      combinePass_(ctx),
      shadowVolumePass_(ctx),
      scatterPass_(ctx) {
    if (settings.width == 0 || settings.height == 0 || settings.width > 16384 || settings.height > 16384)
        throwBadInput("image size must be between 1x1 and 16384x16384");
    if (settings.shadow.size < 16 || settings.shadow.size > 16384) throwBadInput("shadow map size must be between 16 and 16384");
    if (settings.framesInFlight == 0 || settings.framesInFlight > 8) throwBadInput("frames in flight must be 1..8");
    if (settings.steps == 0 || settings.steps > 4096) throwBadInput("steps must be between 1 and 4096");
    samplers_.shadowCompare = vk::Sampler(ctx, VK_FILTER_LINEAR, VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_BORDER, true);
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
    readback_.clear();
    gpuScene_.reset();
    uniforms_.clear();
    backend_.trimTransients();
}

void Renderer::setScene(const scene::Scene& scene) {
    scene_ = scene;
    gpuScene_ = std::make_unique<GpuScene>(resources_, scene_);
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

    world_ = scene_.worldTransforms(request.time);
    previousWorld_ = scene_.worldTransforms(request.previousTime);
    camera_ = cameraState(scene_.camera, float(w) / float(h));
    light_ = lightState(scene_.light, motionBoundsMin_, motionBoundsMax_);
    light_.present = scene_.light.intensity > 0.0f && glm::any(glm::greaterThan(scene_.light.color, glm::vec3(0.0f)));
    SurfaceSettings surface = settings_.surface;
    surface.shadowMapSize = settings_.shadow.size;
    const auto items = gpuScene_->items();
    casters_ = analyzeCasters(scene_, items, world_, light_, camera_.position,
                              2.0f * glm::length(motionBoundsMax_ - motionBoundsMin_) + camera_.zfar);
    scatterActive_ = light_.present && glm::any(glm::greaterThan(scene_.medium.sigmaS, glm::vec3(0.0f)));
    const bool hybrid = settings_.method == passes::ScatterMethod::Hybrid;
    // No caster can shadow anything the camera sees: the shadow map is only needed by the full marcher.
    const bool needShadowMap = light_.present && (!casters_.casters.empty() || (scatterActive_ && !hybrid));
    gpu::FrameUniforms u = frameUniforms(camera_, light_, scene_.medium, surface, w, h);
    if (light_.present && casters_.casters.empty()) u.lightPlane.w = kNoShadowCasters;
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

    graph::FrameGraph g;
    graph::ImageHandle shadow = needShadowMap ? shadowMapPass_.add(g, pf, settings_.shadow) : g.usePersistent(noShadow_);
    passes::SurfaceOutputs surf = surfacePass_.add(g, pf, shadow);
    graph::ImageHandle scatter;
    if (scatterActive_) {
        passes::ScatterInputs in;
        in.shadowMap = shadow;
        in.distance = surf.distance;
        in.method = settings_.method;
        in.steps = settings_.steps;
        in.cameraVolumeCount = casters_.cameraVolumeCount;
        if (hybrid && !casters_.casters.empty()) in.volumes = shadowVolumePass_.add(g, pf, surf.distance, casters_.casters);
        scatter = scatterPass_.add(g, pf, in);
    }
    graph::ImageHandle beauty = combinePass_.add(g, pf, surf.radiance, scatter);
    for (Aov a : request.readback) {
        auto& target = readback_[slot][size_t(a)];
        if (!target)
            target = std::make_unique<graph::PersistentBuffer>(std::string("readback_") + aovName(a), VK_BUFFER_USAGE_TRANSFER_DST_BIT, true);
        target->ensure(resources_, {VkDeviceSize(w) * h * bytesPerPixel(a)});
        graph::ImageHandle src = a == Aov::Beauty ? beauty : a == Aov::Surface ? surf.radiance : a == Aov::Depth ? surf.distance : scatter;
        if (src.valid()) passes::addReadbackPass(g, pf, aovName(a), src, *target);
        else std::memset(target->physical().mapped, 0, size_t(target->physical().size));  // culled scatter: exactly zero
    }
    if (request.readback.empty()) g.markOutput(beauty);
    g.compile();
    backend_.beginFrame(frameNumber);
    g.execute(backend_, cmd, frameNumber);
    lastPlan_ = g.plan();
}

std::vector<float> Renderer::readAov(Aov aov, uint64_t frameNumber) const {
    const auto& target = readback_[frameNumber % settings_.framesInFlight][size_t(aov)];
    if (!target) throw Error(ErrorKind::Runtime, std::string("AOV '") + aovName(aov) + "' was not read back this frame");
    const size_t n = size_t(settings_.width) * settings_.height;
    std::vector<float> out(n * 4);
    const float* src = static_cast<const float*>(target->physical().mapped);
    if (aov == Aov::Depth) {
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
