// The example host's frame: its own depth pre-pass over its own meshes, then tavs recorded into the same
// command buffer through the public API only (tavs/tavs.h), submitted by the host with its own fences.
// tavs-example-host (main.cpp), the host tests and tavs-view are built on it; docs/integration.md walks
// through it.
#pragma once
#include <array>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "host_pipeline.h"
#include "host_scene.h"
#include "host_shadow_map.h"
#include "host_vulkan.h"
#include "tavs/tavs.h"

namespace host {

// The scene's primitives in GPU buffers (interleaved position + normal, u32 indices), each registered
// with tavs once (registerMesh) so tavs can render its shadow map and shadow volumes from them.
struct GpuMesh {
    Buffer vertices, indices;
    uint32_t indexCount = 0;
    tavs::MeshId id = 0;
};

class MeshSet {
public:
    MeshSet(const Device& device, const Scene& scene, tavs::VolumetricPass* pass);  // pass may be null (upload only)
    ~MeshSet();
    MeshSet(const MeshSet&) = delete;
    MeshSet& operator=(const MeshSet&) = delete;
    const GpuMesh& operator[](size_t i) const { return meshes_[i]; }
    size_t size() const { return meshes_.size(); }

private:
    const Device& device_;
    std::vector<GpuMesh> meshes_;
};

// How a depth-only pass rasterises: the camera's pre-pass (no bias), or a shadow map (a depth bias that
// pushes depths away from the light; reversed-Z: cleared to 0, GREATER test, negative bias).
struct DepthPassOptions {
    float biasConstant = 0.0f;
    float biasSlope = 0.0f;
    bool reversedZ = false;
};

class DepthPrepass {
public:
    explicit DepthPrepass(const Device& device, const DepthPassOptions& options = {});
    ~DepthPrepass();
    DepthPrepass(const DepthPrepass&) = delete;
    DepthPrepass& operator=(const DepthPrepass&) = delete;
    // Clears `depth` (already in DEPTH_ATTACHMENT_OPTIMAL) to 1 (reversed-Z: 0) and draws every draw item.
    void record(VkCommandBuffer cmd, const Image& depth, const Scene& scene, const MeshSet& meshes,
                const std::vector<glm::mat4>& world, const glm::mat4& viewProj) const;

private:
    const Device& device_;
    DepthPassOptions options_;
    VkPipelineLayout layout_ = VK_NULL_HANDLE;
    VkPipeline pipeline_ = VK_NULL_HANDLE;
};

// Which shadow map tavs integrates against: the one tavs renders from the registered meshes, or the
// host's own (FrameInputs::shadowMap), rendered by ShadowMapper with standard or reversed depth.
enum class ShadowSource { Tavs, Host, HostReversedZ };

struct HostOptions {
    uint32_t width = 256, height = 256;
    uint32_t framesInFlight = 2;
    tavs::Settings settings;                           // width / height filled from the above
    const VkAllocationCallbacks* allocator = nullptr;  // handed to tavs (HostDevice::allocator)
    ShadowSource shadow = ShadowSource::Host;
    uint32_t shadowMapSize = 1024;
    bool restoreShadowLayout = true;  // ShadowMapInput::restoreLayout (false: tavs leaves it sampled)
    PFN_vkGetDeviceProcAddr getDeviceProcAddr = nullptr;  // tests: wrap tavs's device entry points
    uint32_t headerVersion = TAVS_VERSION;                // tests: pose as a host built against an older header
    // Tests: record through this instead of pass.record (a host built against an older header passes
    // its older structs).
    std::function<tavs::Status(tavs::VolumetricPass&, VkCommandBuffer, const tavs::FrameInputs&, tavs::FrameOutputs*)>
        record;
};

// What a windowed host adds to a frame (tavs-view): its own passes after tavs, and the semaphores of
// swapchain acquire / present.
struct FrameHooks {
    std::function<void(VkCommandBuffer, const tavs::FrameOutputs&)> afterTavs;  // only called when record() succeeded
    VkSemaphore wait = VK_NULL_HANDLE;
    VkPipelineStageFlags waitStage = VK_PIPELINE_STAGE_TRANSFER_BIT;
    VkSemaphore signal = VK_NULL_HANDLE;
};

// The whole host frame loop: depth image, per-slot command buffers and fences, the tavs pass.
class ExampleHost {
public:
    // Throws std::runtime_error (with the tavs status name) if the pass cannot be created.
    ExampleHost(Device& device, const Scene& scene, const HostOptions& options);
    ~ExampleHost();
    ExampleHost(const ExampleHost&) = delete;
    ExampleHost& operator=(const ExampleHost&) = delete;

    // The frame's tavs inputs at animation time t (camera, every light, medium from the scene; every draw
    // item as an instance, moving where the node is animated). The depth fields are filled by frame(); the
    // instances and additional lights it points to stay valid until the next inputs().
    tavs::FrameInputs inputs(double t);
    // Records depth pre-pass + tavs (with `in`) into this slot's command buffer and submits it. Returns
    // tavs's status (the frame is still submitted, without tavs, when record() fails).
    tavs::Status frame(const tavs::FrameInputs& in, tavs::FrameOutputs* out = nullptr,
                       const FrameHooks* hooks = nullptr);
    // Waits until the next frame's slot is free (its previous submission finished): a windowed host
    // calls it before acquiring a swapchain image with that slot's semaphore.
    void waitForSlot() const;
    uint32_t slot() const { return uint32_t(frame_ % cmds_.size()); }
    tavs::Status frame(double t, tavs::FrameOutputs* out = nullptr) { return frame(inputs(t), out); }
    // Waits for the device, then reads the last frame's scatter image (RGBA float, row 0 at the top).
    std::vector<float> readScatter();
    tavs::Status resize(uint32_t width, uint32_t height);  // waits for the device, recreates the depth image

    tavs::VolumetricPass& pass() { return *pass_; }
    const MeshSet& meshes() const { return *meshes_; }
    const std::vector<glm::mat4>& world() const { return world_; }  // of the last inputs()
    const Image& depth() const { return depth_; }
    const ShadowMapper* shadowMapper() const { return shadowMapper_.get(); }
    ShadowMapper* shadowMapper() { return shadowMapper_.get(); }  // a host that samples the map sets its layout
    VkImageLayout depthLayout() const { return depthLayout_; }
    uint32_t width() const { return width_; }
    uint32_t height() const { return height_; }
    const tavs::FrameOutputs& lastOutputs() const { return last_; }

private:
    void waitIdle() const;
    void release();
    Device& device_;
    const Scene& scene_;
    uint32_t width_, height_;
    std::unique_ptr<tavs::VolumetricPass> pass_;
    std::unique_ptr<MeshSet> meshes_;
    std::unique_ptr<DepthPrepass> prepass_;
    std::unique_ptr<ShadowMapper> shadowMapper_;  // null with ShadowSource::Tavs
    bool restoreShadowLayout_ = true;
    decltype(HostOptions::record) record_;
    Image depth_;
    VkImageLayout depthLayout_ = VK_IMAGE_LAYOUT_UNDEFINED;  // what the host knows its depth image is in
    VkCommandPool pool_ = VK_NULL_HANDLE;
    std::vector<VkCommandBuffer> cmds_;
    std::vector<VkFence> fences_;
    uint64_t frame_ = 0;
    std::vector<tavs::Instance> instances_;
    std::vector<tavs::Light> lights_;  // of the last inputs(): light 0 is FrameInputs::light, the rest additional
    std::vector<glm::mat4> world_;
    tavs::FrameOutputs last_;
};

// The tavs log callback the hosts use: prints to stderr.
void logToStderr(void* user, tavs::LogLevel level, const char* message);

}  // namespace host
