// The renderer: owns the GPU scene, the pass pipelines and the persistent resources, and builds the
// frame graph for one frame (shadow map -> surface -> [scatter] -> combine -> [readbacks]) into a
// command buffer it is handed. It never submits; the owned-device tools use vk::CommandRunner for that.
#pragma once
#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "graph/frame_graph.h"
#include "graph/persistent.h"
#include "passes/combine_pass.h"
#include "passes/depth_to_distance_pass.h"
#include "passes/mask_view_pass.h"
#include "passes/motion_mask_pass.h"
#include "passes/pass_frame.h"
#include "passes/scatter_pass.h"
#include "passes/shadow_volume_pass.h"
#include "passes/shadow_map_pass.h"
#include "passes/surface_pass.h"
#include "render/casters.h"
#include "render/frame_setup.h"
#include "render/gpu_scene.h"
#include "render/host_shadow_map.h"
#include "render/temporal_state.h"
#include "scene/scene.h"
#include "vk/context.h"
#include "vk/memory.h"
#include "vk/occlusion_counter.h"
#include "vk/resources.h"
#include "vk/vulkan_backend.h"

namespace tavs::render {

enum class Aov { Beauty, Surface, Depth, Scatter, Mask, Count };
const char* aovName(Aov a);
std::optional<Aov> aovFromName(const std::string& name);

struct RendererSettings {
    uint32_t width = 512, height = 512;
    passes::ShadowMapSettings shadow;
    SurfaceSettings surface;
    passes::ScatterMethod method = passes::ScatterMethod::Hybrid;
    uint32_t steps = 64;  // marching steps per marched interval (full: the whole lit ray; hybrid: [front, back])
    TemporalSettings temporal;
    float maskDilationTexels = 2.5f;  // motion-mask slab half-width in shadow-map texels (>= sqrt(2): bilinear taps)
    bool exportMask = false;          // host path: also publish the mask view (maskResult())
    uint32_t framesInFlight = 1;
};

// A frame recorded for a host engine (the public API): the host's depth buffer replaces the surface
// pass, the host's camera, light and instance transforms replace the scene's, and the scatter image is
// the output (left readable by shaders).
struct HostFrame {
    CameraState camera;
    scene::Light light;
    graph::PhysicalImage depth;      // the host's depth image (view: depth aspect)
    graph::ImageState depthState;    // as it arrives
    graph::ImageState depthFinal;    // as it must be left (layout UNDEFINED: leave it sampled)
    float clearDepth = 1.0f;
    const std::vector<glm::mat4>* world = nullptr;  // one per draw item node
    const HostShadowMap* shadowMap = nullptr;       // the host's own shadow map, else tavs renders one
};

struct FrameRequest {
    double time = 0.0;
    double previousTime = 0.0;
    bool reset = false;            // forget all history
    std::vector<Aov> readback;     // AOVs to copy to host buffers (owned-device tools)
    const HostFrame* host = nullptr;
};

class Renderer {
public:
    Renderer(const vk::Context& ctx, const RendererSettings& settings);
    ~Renderer();
    Renderer(const Renderer&) = delete;
    Renderer& operator=(const Renderer&) = delete;

    void setScene(const scene::Scene& scene);  // new geometry: the temporal history is dropped
    // Change one part of the scene; the temporal method notices the change and recomputes the frame.
    void setCamera(const scene::Camera& camera) { scene_.camera = camera; }
    void setLight(const scene::Light& light) { scene_.light = light; }
    void setMedium(const scene::Medium& medium) { scene_.medium = medium; }
    // Host path: the instances to draw (mesh, node = index into HostFrame::world). A different list drops
    // the temporal history.
    void setInstances(std::vector<scene::DrawItem> items);
    // Host path: the image the last frame's scatter is in (RGBA32F, left SHADER_READ_ONLY_OPTIMAL).
    const graph::PhysicalImage& scatterResult() const;
    // Host path with exportMask: R8, 1 where this frame marched the pixel (SHADER_READ_ONLY_OPTIMAL).
    const graph::PhysicalImage& maskResult() const { return maskOutput_.physical(); }
    const scene::Scene& scene() const { return scene_; }
    const RendererSettings& settings() const { return settings_; }
    void resize(uint32_t width, uint32_t height);

    // Records frame `frameNumber` into cmd. Frames in flight: the caller must have waited for frame
    // frameNumber - framesInFlight before calling.
    void record(VkCommandBuffer cmd, uint64_t frameNumber, const FrameRequest& request);

    // After the frame's fence: the AOV as RGBA float, row 0 at the top (width*height*4 values).
    std::vector<float> readAov(Aov aov, uint64_t frameNumber) const;
    // Per-pass GPU times of the newest frame whose timestamps are available (never waits).
    std::optional<vk::FrameTimings> lastTimings();
    const graph::CompiledPlan& lastPlan() const { return lastPlan_; }
    const vk::Context& context() const { return ctx_; }
    const LightState& light() const { return light_; }
    const CameraState& camera() const { return camera_; }
    const CasterAnalysis& casters() const { return casters_; }
    // Whether this frame computed in-scatter (false: no light or sigma_s = 0, the scatter passes are culled).
    bool scatterActive() const { return scatterActive_; }
    // Whether the last frame read the host's shadow map (false when it needed no shadow map).
    bool hostShadowMapUsed() const { return hostShadowMapUsed_; }
    // The temporal method's decision for the last recorded frame (mode Full for the other methods).
    const TemporalDecision& lastTemporal() const { return lastTemporal_; }
    // Mask coverage (fraction of pixels marched again) of the newest completed masked frame.
    std::optional<double> lastMaskCoverage();

private:
    // The temporal method: the frame's decision (lastTemporal_, movers_), then its surface (maskSurface_:
    // persistent images, redrawn under the mask on masked frames; *mask = the mask it drew) and scatter.
    void decideTemporal(bool reset);
    passes::SurfaceOutputs addTemporalSurface(graph::FrameGraph& g, const passes::PassFrame& pf, graph::ImageHandle shadow,
                                              graph::ImageHandle* mask);
    graph::ImageHandle addTemporalScatter(graph::FrameGraph& g, const passes::PassFrame& pf, passes::ScatterInputs in,
                                          graph::ImageHandle mask);
    bool cameraNearMovers(const std::vector<uint32_t>& movers) const;
    float maskDilation() const;
    // The shadow map's projection quantities in light_ (texel size, depth convention), for tavs's own
    // map or the host's (whose projection replaces light_.viewProj).
    void setShadowProjection(const HostShadowMap* hostMap);

    const vk::Context& ctx_;
    RendererSettings settings_;
    vk::MemoryAllocator memory_;
    vk::ResourceAllocator resources_;
    vk::VulkanBackend backend_;
    passes::Samplers samplers_;
    VkFormat stencilFormat_;
    passes::ShadowMapPass shadowMapPass_;
    passes::SurfacePass surfacePass_;
    passes::CombinePass combinePass_;
    passes::DepthToDistancePass depthToDistancePass_;
    passes::ShadowVolumePass shadowVolumePass_;
    passes::ScatterPass scatterPass_;
    passes::MotionMaskPass maskPass_;
    passes::MaskViewPass maskViewPass_;
    vk::OcclusionCounter coverage_;

    scene::Scene scene_;
    std::unique_ptr<GpuScene> gpuScene_;
    glm::vec3 motionBoundsMin_{0.0f}, motionBoundsMax_{0.0f};
    std::vector<vk::Buffer> uniforms_;  // one per frame in flight
    graph::PersistentImage noShadow_{"no_shadow", VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT};
    // Readback targets per AOV and frame-in-flight slot.
    std::vector<std::array<std::unique_ptr<graph::PersistentBuffer>, size_t(Aov::Count)>> readback_;
    std::vector<glm::mat4> world_, previousWorld_;
    CameraState camera_;
    LightState light_;
    CasterAnalysis casters_;
    bool scatterActive_ = false;
    bool hostShadowMapUsed_ = false;
    // Temporal method: the persistent scatter image updated in place, the stencil mask, and the node
    // transforms the history was computed with.
    graph::PersistentImage scatterHistory_{"scatter_history", VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_STORAGE_BIT |
                                                                  VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT};
    graph::PersistentImage motionMask_{"motion_mask", VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT};
    std::vector<glm::mat4> historyWorld_;
    std::vector<uint32_t> movers_;  // this frame's moving draw items (temporal)
    bool maskSurface_ = false;      // this frame keeps the surface images and redraws them under the mask
    graph::PersistentImage surfaceHistory_{"surface_history", VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_STORAGE_BIT |
                                                                  VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT};
    graph::PersistentImage distanceHistory_{"distance_history", VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_STORAGE_BIT |
                                                                    VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT};
    graph::PersistentImage scatterOutput_{"scatter_output", VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_STORAGE_BIT |
                                                                VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT |
                                                                VK_IMAGE_USAGE_TRANSFER_DST_BIT};
    const graph::PersistentImage* lastScatter_ = nullptr;
    graph::PersistentImage maskOutput_{"mask_view", VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT |
                                                        VK_IMAGE_USAGE_TRANSFER_SRC_BIT};
    void growHostBounds();
    bool hostBoundsSet_ = false;
    void finishTemporalFrame();
    // Compiles and records the frame's graph, then commits the temporal history.
    void executeFrame(graph::FrameGraph& g, VkCommandBuffer cmd, uint64_t frameNumber);
    TemporalState temporal_;
    TemporalDecision lastTemporal_;
    HistoryKey pendingKey_;
    bool commitHistory_ = false;
    graph::CompiledPlan lastPlan_;
};

}  // namespace tavs::render
