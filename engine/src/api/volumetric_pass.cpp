// The public API (tavs/tavs.h) over the renderer: argument checks, conversions from the host's plain
// structs, and the boundary where internal exceptions become Status codes (nothing is thrown across it).
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include <glm/gtc/type_ptr.hpp>

#include "api/abi_v0_4.h"
#include "api/guarded.h"
#include "api/settings_check.h"
#include "core/error.h"
#include "core/frame_stage.h"
#include "render/renderer.h"
#include "scene/adjacency.h"
#include "tavs/tavs.h"
#include "vk/check.h"
#include "vk/context.h"

namespace tavs {
namespace {

render::RendererSettings toRendererSettings(const Settings& s, uint32_t framesInFlight) {
    validateSettings(s);
    render::RendererSettings r;
    r.width = s.width;
    r.height = s.height;
    switch (s.method) {
        case Method::Full: r.method = frame::ScatterMethod::Full; break;
        case Method::Hybrid: r.method = frame::ScatterMethod::Hybrid; break;
        case Method::Temporal: r.method = frame::ScatterMethod::Temporal; break;
        default: break;  // validateSettings rejected it
    }
    r.steps = s.steps;
    r.march = s.march == March::Plain ? frame::MarchMode::Plain : frame::MarchMode::Minmax;
    r.marchScale = s.marchScale;
    r.temporal.refresh = s.refresh;
    r.temporal.maskThreshold = s.maskThreshold;
    r.temporal.differential = s.differential;
    r.maskDilationTexels = s.maskDilationTexels;
    r.shadow.size = s.shadowMapSize;
    r.shadow.biasConstant = s.shadowBiasConstant;
    r.shadow.biasSlope = s.shadowBiasSlope;
    r.framesInFlight = framesInFlight;
    r.exportMask = s.exportMask;
    return r;
}

bool finite(const float* v, int n) {
    for (int i = 0; i < n; ++i)
        if (!std::isfinite(v[i])) return false;
    return true;
}

// Throws Unsupported unless the device can sample `format`.
void checkSampledShadowFormat(const vk::Context& ctx, VkFormat format) {
    VkFormatProperties fp{};
    ctx.fn().vkGetPhysicalDeviceFormatProperties(ctx.physicalDevice(), format, &fp);
    // Depth comparison with a linear filter needs only SAMPLED_IMAGE (VUID-vkCmdDraw-magFilter-04553
    // concerns samplers without comparison), as tavs's own D32_SFLOAT map relies on.
    if (!(fp.optimalTilingFeatures & VK_FORMAT_FEATURE_SAMPLED_IMAGE_BIT))
        throwUnsupported("record: the device lacks sampling of shadowMap.format");
}

// The host's shadow map as the renderer takes it; throws BadInput naming the problem.
frame::HostShadowMap hostShadowMap(const ShadowMapInput& sm) {
    if (!sm.image || !sm.view) throwBadInput("record: shadowMap needs its image and view");
    if (!(graph::aspectOf(sm.format) & VK_IMAGE_ASPECT_DEPTH_BIT))
        throwBadInput("record: shadowMap.format must be a depth format");
    if (sm.width == 0 || sm.height == 0 || sm.width > 16384 || sm.height > 16384)
        throwBadInput("record: shadowMap width and height must be 1..16384");
    if (sm.layout == VK_IMAGE_LAYOUT_UNDEFINED || sm.layout == VK_IMAGE_LAYOUT_PREINITIALIZED)
        throwBadInput("record: shadowMap.layout must be the layout its depths are in (not UNDEFINED)");
    if (!finite(sm.lightViewProj, 16)) throwBadInput("record: shadowMap.lightViewProj must be finite");
    frame::HostShadowMap m;
    m.image.image = sm.image;
    m.image.view = sm.view;
    m.image.depthView = sm.view;
    m.image.desc = {sm.format, sm.width, sm.height};
    m.state = {sm.layout, sm.stages, sm.access};
    m.final = sm.restoreLayout ? graph::ImageState{sm.layout, sm.stages, sm.access} : graph::ImageState{};
    m.viewProj = glm::make_mat4(sm.lightViewProj);
    m.reversedZ = sm.reversedZ;
    return m;
}

uint32_t headerMinor(uint32_t headerVersion) { return (headerVersion >> 12) & 0x3ff; }

// PassTiming gained `stage` (appended) in 0.3: a host built against an 0.2 header passes an array of the
// shorter struct, so the library writes with that stride and leaves the stage out.
size_t passTimingSize(uint32_t headerVersion) {
    return headerMinor(headerVersion) >= 3 ? sizeof(PassTiming) : offsetof(PassTiming, stage);
}

// Settings gained `march` (appended) in 0.4, `marchScale` in 0.6 and `differential` in 0.7: a host built
// against an older header passes the shorter struct, so only its fields are read and the rest keep their
// defaults.
Settings hostSettings(const Settings& s, uint32_t headerVersion) {
    const uint32_t minor = headerMinor(headerVersion);
    if (minor >= 7) return s;
    Settings out;
    const size_t known = minor >= 6   ? offsetof(Settings, differential)
                         : minor >= 4 ? offsetof(Settings, marchScale)
                                      : offsetof(Settings, march);
    std::memcpy(static_cast<void*>(&out), &s, known);
    return out;
}

// Light and FrameInputs grew in 0.5 (Light::range, the additional lights): a host built against an older
// header passes the 0.4 layout (abi_v0_4.h), read as that and converted.
FrameInputs hostFrameInputs(const FrameInputs& given, uint32_t headerVersion) {
    if (headerMinor(headerVersion) >= 5) return given;
    abi_v0_4::FrameInputs old;
    std::memcpy(static_cast<void*>(&old), &given, sizeof old);
    return abi_v0_4::upgraded(old);
}

// The host's light `field` (for the messages) as the renderer takes it; throws BadInput naming the field.
scene::Light hostLight(const Light& in, const std::string& field) {
    if (in.type != LightType::Spot && in.type != LightType::Directional && in.type != LightType::Point)
        throwBadInput("record: " + field + ".type must be Spot, Directional or Point");
    const bool point = in.type == LightType::Point;
    scene::Light l;
    l.type = in.type == LightType::Directional ? scene::LightType::Directional
             : point                           ? scene::LightType::Point
                                               : scene::LightType::Spot;
    l.position = glm::make_vec3(in.position);
    l.direction = glm::make_vec3(in.direction);
    l.color = glm::make_vec3(in.color);
    l.intensity = in.intensity;
    l.innerConeAngle = in.innerConeAngle;
    l.outerConeAngle = in.outerConeAngle;
    l.range = in.range;
    if (point) {  // no direction, no cone
        l.direction = glm::vec3(0.0f, -1.0f, 0.0f);
        if (!finite(in.position, 3) || !(in.intensity >= 0.0f))
            throwBadInput("record: " + field + ": a point light must have a finite position and intensity >= 0");
    } else if (!finite(in.position, 3) || !finite(in.direction, 3) || glm::length(l.direction) == 0.0f ||
               !(in.intensity >= 0.0f) || !(in.innerConeAngle >= 0.0f) || !(in.innerConeAngle < in.outerConeAngle) ||
               !(in.outerConeAngle <= 1.5707964f)) {
        throwBadInput("record: " + field + " must be finite with 0 <= inner < outer <= pi/2 and a non-zero direction");
    }
    if (!std::isfinite(in.range) || !(in.range >= 0.0f))
        throwBadInput("record: " + field + ".range must be finite and >= 0 (0: infinite)");
    return l;
}

// Every light of the frame: `light`, then the additional ones.
std::vector<scene::Light> hostLights(const FrameInputs& in) {
    constexpr uint32_t kMaxAdditional = uint32_t(scene::kMaxLights) - 1;
    if (in.additionalLightCount > kMaxAdditional)
        throwBadInput("record: additionalLightCount is " + std::to_string(in.additionalLightCount) + ", at most " +
                      std::to_string(kMaxAdditional) + " (" + std::to_string(scene::kMaxLights) + " lights in all)");
    if (in.additionalLightCount && !in.additionalLights)
        throwBadInput("record: additionalLights is null with additionalLightCount " +
                      std::to_string(in.additionalLightCount));
    std::vector<scene::Light> lights{hostLight(in.light, "light")};
    for (uint32_t i = 0; i < in.additionalLightCount; ++i)
        lights.push_back(hostLight(in.additionalLights[i], "additionalLights[" + std::to_string(i) + "]"));
    return lights;
}

class PassImpl final : public VolumetricPass {
public:
    PassImpl(const HostDevice& device, const Settings& settings)
        : log_(device.log, device.logUser),
          framesInFlight_(device.framesInFlight),
          passTimingSize_(passTimingSize(device.headerVersion)),
          headerVersion_(device.headerVersion),
          settings_(hostSettings(settings, device.headerVersion)) {
        vk::AdoptInfo info;
        info.instance = device.instance;
        info.physicalDevice = device.physicalDevice;
        info.device = device.device;
        info.queueFamily = device.queueFamily;
        info.getInstanceProcAddr = device.getInstanceProcAddr;
        info.getDeviceProcAddr = device.getDeviceProcAddr;
        info.occlusionQueryPreciseEnabled = device.occlusionQueryPreciseEnabled;
        info.allocator = device.allocator;
        ctx_ = vk::Context::adopt(info);
        log_(LogLevel::Info, "tavs " + std::to_string(TAVS_VERSION_MAJOR) + "." + std::to_string(TAVS_VERSION_MINOR) +
                                 " on " + ctx_->info().deviceName + " (" + ctx_->info().driverInfo + ")");
        rebuild(settings);
    }

    ~PassImpl() override {
        // The host owns the queue: it must have waited for tavs's last frames before destroying the pass
        // (documented); we still make sure nothing of ours is in use.
        if (ctx_ && !lost_) ctx_->fn().vkDeviceWaitIdle(ctx_->device());
    }

    Status registerMesh(const MeshDesc& desc, MeshId* id) override {
        return call([&] {
            if (!id) throwBadInput("registerMesh: id is null");
            if (!desc.positions || !desc.indices || desc.vertexCount == 0 || desc.indexCount == 0 ||
                desc.indexCount % 3)
                throwBadInput("registerMesh: positions, a vertex count and a multiple of 3 indices are required");
            scene::Mesh m;
            m.name = "mesh" + std::to_string(scene_.meshes.size());
            m.positions.resize(desc.vertexCount);
            for (uint32_t v = 0; v < desc.vertexCount; ++v) {
                if (!finite(desc.positions + 3 * size_t(v), 3)) throwBadInput("registerMesh: positions must be finite");
                m.positions[v] = glm::make_vec3(desc.positions + 3 * size_t(v));
            }
            m.indices.assign(desc.indices, desc.indices + desc.indexCount);
            for (uint32_t i : m.indices)
                if (i >= desc.vertexCount)
                    throwBadInput("registerMesh: index " + std::to_string(i) + " >= vertex count");
            m.normals.assign(m.positions.size(), glm::vec3(0, 1, 0));  // shading normals are the host's business
            scene::buildAdjacency(m);
            renderer_->addMesh(m);  // first: a failure leaves the pass without the mesh, as it was
            *id = MeshId(scene_.meshes.size());
            scene_.meshes.push_back(std::move(m));  // kept for rebuild() (setSettings)
        });
    }

    Status record(VkCommandBuffer cmd, const FrameInputs& given, FrameOutputs* out) override {
        return call([&] {
            const FrameInputs in = hostFrameInputs(given, headerVersion_);
            if (!cmd) throwBadInput("record: command buffer is null");
            if (!in.depth.image || !in.depth.view || in.depth.format == VK_FORMAT_UNDEFINED)
                throwBadInput("record: the depth image, its view and its format are required");
            if (in.instanceCount && !in.instances) throwBadInput("record: instances is null");
            if (!finite(in.camera.view, 16) || !finite(in.camera.projection, 16) || !(in.camera.farDistance > 0.0f))
                throwBadInput("record: camera matrices must be finite and farDistance > 0");
            std::vector<scene::Light> lights = hostLights(in);  // checked before anything changes
            std::vector<scene::DrawItem> items(in.instanceCount);
            world_.resize(in.instanceCount);
            for (uint32_t i = 0; i < in.instanceCount; ++i) {
                const Instance& inst = in.instances[i];
                if (inst.mesh >= scene_.meshes.size())
                    throwBadInput("record: instances[" + std::to_string(i) + "] has an unknown mesh id");
                if (!finite(inst.transform, 16))
                    throwBadInput("record: instances[" + std::to_string(i) + "] transform is not finite");
                items[i] = {inst.mesh, i, inst.moving};
                world_[i] = glm::make_mat4(inst.transform);
            }
            renderer_->setInstances(std::move(items));

            scene::Medium medium;
            medium.sigmaA = glm::make_vec3(in.medium.sigmaA);
            medium.sigmaS = glm::make_vec3(in.medium.sigmaS);
            medium.g = in.medium.g;
            if (!finite(in.medium.sigmaA, 3) || !finite(in.medium.sigmaS, 3) ||
                glm::any(glm::lessThan(medium.sigmaA, glm::vec3(0))) ||
                glm::any(glm::lessThan(medium.sigmaS, glm::vec3(0))) || !(medium.g > -1.0f && medium.g < 1.0f))
                throwBadInput("record: medium coefficients must be finite and >= 0, g in (-1, 1)");
            renderer_->setMedium(medium);

            render::HostFrame host;
            const glm::mat4 view = glm::make_mat4(in.camera.view);
            host.camera.view = view;
            host.camera.proj = glm::make_mat4(in.camera.projection);
            host.camera.position = glm::vec3(glm::inverse(view)[3]);
            host.camera.zfar = in.camera.farDistance;
            host.lights = std::move(lights);
            host.depth.image = in.depth.image;
            host.depth.view = in.depth.view;
            host.depth.depthView = in.depth.view;
            host.depth.desc = {in.depth.format, settings_.width, settings_.height};
            host.depthState = {in.depth.layout, in.depth.stages, in.depth.access};
            host.depthFinal = in.depth.restoreLayout
                                  ? graph::ImageState{in.depth.layout, in.depth.stages, in.depth.access}
                                  : graph::ImageState{};
            host.clearDepth = in.depth.clearDepth;
            host.world = &world_;
            frame::HostShadowMap shadowMap;
            if (in.shadowMap) {
                shadowMap = hostShadowMap(*in.shadowMap);
                if (in.shadowMap->format != sampledShadowFormat_) {  // queried once per format, not per frame
                    checkSampledShadowFormat(*ctx_, in.shadowMap->format);
                    sampledShadowFormat_ = in.shadowMap->format;
                }
                host.shadowMap = &shadowMap;
            }
            render::FrameRequest req;
            req.reset = in.reset;
            req.host = &host;
            renderer_->record(cmd, frame_, req);
            ++frame_;
            if (out) {
                const auto& img = renderer_->scatterResult();
                out->scatterImage = img.image;
                out->scatterView = img.view;
                out->scatterLayout = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL;
                out->depthLayout = in.depth.restoreLayout ? in.depth.layout : VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL;
                out->shadowMapLayout = !in.shadowMap ? VK_IMAGE_LAYOUT_UNDEFINED
                                       : (in.shadowMap->restoreLayout || !renderer_->hostShadowMapUsed())
                                           ? in.shadowMap->layout
                                           : VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL;
                out->temporalMode = render::temporalModeName(renderer_->lastTemporal().mode);
                out->maskImage = settings_.exportMask ? renderer_->maskResult().image : VK_NULL_HANDLE;
                out->maskView = settings_.exportMask ? renderer_->maskResult().view : VK_NULL_HANDLE;
            }
        });
    }

    Status resize(uint32_t width, uint32_t height) override {
        return call([&] {
            Settings s = settings_;
            s.width = width;
            s.height = height;
            toRendererSettings(s, framesInFlight_);  // validates
            settings_ = s;
            renderer_->resize(width, height);
        });
    }

    Status setSettings(const Settings& hostValue) override {
        return call([&] {
            const Settings settings = hostSettings(hostValue, headerVersion_);
            toRendererSettings(settings, framesInFlight_);         // validates before anything changes
            TAVS_VK(ctx_->fn().vkDeviceWaitIdle(ctx_->device()));  // the old renderer's resources may be in flight
            rebuild(settings);
        });
    }

    Status lastTimings(PassTiming* timings, uint32_t capacity, uint32_t* count) override {
        return call([&] {
            if (!count) throwBadInput("lastTimings: count is null");
            *count = 0;
            auto t = renderer_->lastTimings();
            if (!t) return;
            for (const auto& p : t->passes) {
                if (timings && *count < capacity) {
                    // The host's array has the element size of the header it was built with.
                    auto* out =
                        reinterpret_cast<PassTiming*>(reinterpret_cast<char*>(timings) + *count * passTimingSize_);
                    std::snprintf(out->name, sizeof out->name, "%s", p.name.c_str());
                    out->milliseconds = p.ms();
                    if (passTimingSize_ >= sizeof(PassTiming)) {
                        const auto stage = frameStageFromId(p.stage);
                        std::snprintf(out->stage, sizeof out->stage, "%s",
                                      stage ? std::string(frameStageName(*stage)).c_str() : "unstaged");
                    }
                }
                ++*count;
            }
        });
    }

    const Logger& log() const { return log_; }

private:
    // Every entry point: a lost device is reported once by the call that met it, then every later call
    // returns DeviceLost without touching the device (the host destroys the pass; nothing retries).
    template <class F>
    Status call(F&& f) {
        if (lost_) return Status::DeviceLost;
        const Status s = guarded(log_, std::forward<F>(f));
        if (s == Status::DeviceLost) lost_ = true;
        return s;
    }

    // The renderer for `settings` with every registered mesh. Built before the old one goes, so that a
    // failure leaves the pass as it was (a new renderer holds pipelines and meshes; its images come with
    // its first frame).
    void rebuild(const Settings& settings) {
        auto next = std::make_unique<render::Renderer>(*ctx_, toRendererSettings(settings, framesInFlight_));
        next->setScene(scene_);
        renderer_ = std::move(next);
        settings_ = settings;
    }

    Logger log_;
    uint32_t framesInFlight_;
    size_t passTimingSize_;  // sizeof(PassTiming) in the host's header version
    uint32_t headerVersion_;
    Settings settings_;
    std::unique_ptr<vk::Context> ctx_;
    std::unique_ptr<render::Renderer> renderer_;
    scene::Scene scene_;
    std::vector<glm::mat4> world_;
    uint64_t frame_ = 0;
    bool lost_ = false;
    VkFormat sampledShadowFormat_ = VK_FORMAT_UNDEFINED;  // the last host shadow-map format found samplable
};

}  // namespace

const char* statusName(Status s) {
    switch (s) {
        case Status::Ok: return "Ok";
        case Status::InvalidArgument: return "InvalidArgument";
        case Status::VersionMismatch: return "VersionMismatch";
        case Status::Unsupported: return "Unsupported";
        case Status::OutOfMemory: return "OutOfMemory";
        case Status::DeviceLost: return "DeviceLost";
        case Status::VulkanError: return "VulkanError";
        case Status::InternalError: return "InternalError";
    }
    return "Unknown";
}

Status createPass(const HostDevice& device, const Settings& settings, std::unique_ptr<VolumetricPass>* pass) {
    Logger log(device.log, device.logUser);
    if (!pass) return Status::InvalidArgument;
    pass->reset();
    const uint32_t major = device.headerVersion >> 22, minor = headerMinor(device.headerVersion);
    if (major != TAVS_VERSION_MAJOR || minor > TAVS_VERSION_MINOR) {
        log(LogLevel::Error, "tavs: the host was built against header version " + std::to_string(major) + "." +
                                 std::to_string(minor) + ", this library is " + std::to_string(TAVS_VERSION_MAJOR) +
                                 "." + std::to_string(TAVS_VERSION_MINOR));
        return Status::VersionMismatch;
    }
    if (device.framesInFlight == 0 || device.framesInFlight > 8) {
        log(LogLevel::Error, "tavs: framesInFlight must be 1..8");
        return Status::InvalidArgument;
    }
    return guarded(log, [&] {
        validateSettings(hostSettings(settings, device.headerVersion));  // before the device is adopted
        *pass = std::make_unique<PassImpl>(device, settings);
    });
}

}  // namespace tavs
