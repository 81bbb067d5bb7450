// The renderer: owns the GPU scene, the passes and the persistent resources, and builds the frame
// graph for one frame into a command buffer it is handed. Tool path: shadow map -> surface ->
// [shadow volumes -> scatter] -> combine -> [readbacks]; host path: the host's depth -> distance ->
// [shadow volumes -> scatter] -> published scatter image. The temporal method's state lives in
// TemporalFrame. It never submits; the owned-device tools use vk::CommandRunner for that.
//
// Several lights (tool path): every light has its own uniform slice, shadow map, shadow volumes and march
// (passes named "<pass>[light i]", i from 0, when the scene has more than one light); the surface pass sums
// the lights' direct terms and scatter_sum adds their scatter images. The host path has the same per-light
// passes (the host's shadow map, if any, is light 0's) and publishes the sum.
#pragma once
#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "frame/casters.h"
#include "frame/frame_setup.h"
#include "frame/gpu_scene.h"
#include "frame/host_shadow_map.h"
#include "frame/light_bounds.h"
#include "frame/settings.h"
#include "graph/frame_graph.h"
#include "graph/persistent.h"
#include "passes/kept_silhouettes.h"
#include "passes/pass_frame.h"
#include "passes/scatter_pass.h"
#include "passes/surface_pass.h"
#include "render/pass_set.h"
#include "render/shadow_map_cache.h"
#include "render/temporal_frame.h"
#include "render/temporal_state.h"
#include "scene/scene.h"
#include "vk/context.h"
#include "vk/memory.h"
#include "vk/resources.h"
#include "vk/vulkan_backend.h"

namespace tavs::render {

enum class Aov { Beauty, Surface, Depth, Scatter, Mask, Count };
const char* aovName(Aov a);
std::optional<Aov> aovFromName(const std::string& name);

struct RendererSettings {
    uint32_t width = 512, height = 512;
    frame::ShadowMapSettings shadow;
    frame::SurfaceSettings surface;
    frame::ScatterMethod method = frame::ScatterMethod::Hybrid;
    uint32_t steps = 64;  // marching steps per marched interval (full: the whole lit ray; hybrid: [front, back])
    frame::MarchMode march = frame::MarchMode::Plain;
    // 1, 2 or 4: march one pixel per marchScale x marchScale block, upsample by depth and re-march at full
    // resolution the pixels `refine` marks (docs/scattering.md, "Reduced-resolution marching"); 1 marches
    // every pixel. The temporal method keeps the samples and refined values too (temporal_lowres.cpp).
    uint32_t marchScale = 1;
    frame::RefineRule refine;
    TemporalSettings temporal;
    float maskDilationTexels = 2.5f;  // motion-mask slab half-width in shadow-map texels (>= sqrt(2): bilinear taps)
    bool exportMask = false;          // host path: also publish the mask view (maskResult())
    uint32_t framesInFlight = 1;
    // Records in the shadow volumes' slab buffer per light (passes/shadow_volume_pass.h); tests lower it
    // to make the buffer overflow.
    uint32_t slabCapacity = passes::kMaxSlabRecords;
    // Keep the static casters' silhouettes while the light holds still (passes/kept_silhouettes.h); tests
    // compare with extracting every caster every frame.
    bool keepSilhouettes = true;
    // Bound moving casters' shadow volumes by their mask proxies (passes/bounds_proxy.h); tests and the
    // benchmark compare with their own triangles.
    bool boundsProxies = true;
    // Draw closed meshes seen from outside without their back faces in the surface pass
    // (passes/face_culling.h: the same image); tests and the benchmark compare with drawing every face.
    bool cullHiddenFaces = true;
};

// A frame recorded for a host engine (the public API): the host's depth buffer replaces the surface
// pass, the host's camera, lights and instance transforms replace the scene's, and the scatter image is
// the output (left readable by shaders).
struct HostFrame {
    frame::CameraState camera;
    std::vector<scene::Light> lights;  // 1..scene::kMaxLights
    graph::PhysicalImage depth;        // the host's depth image (view: depth aspect)
    graph::ImageState depthState;      // as it arrives
    graph::ImageState depthFinal;      // as it must be left (layout UNDEFINED: leave it sampled)
    float clearDepth = 1.0f;
    const std::vector<glm::mat4>* world = nullptr;    // one per draw item node
    const frame::HostShadowMap* shadowMap = nullptr;  // light 0's map from the host, else tavs renders one
};

struct FrameRequest {
    double time = 0.0;            // scene time (seconds) the tool path evaluates the animation at
    bool reset = false;           // forget all history
    std::vector<Aov> readback;    // AOVs to copy to host buffers (owned-device tools)
    bool readShadowMaps = false;  // also copy every light's shadow map that this frame has (tests, debugging)
    const HostFrame* host = nullptr;
};

class Renderer {
public:
    Renderer(const vk::Context& ctx, const RendererSettings& settings);
    ~Renderer();
    Renderer(const Renderer&) = delete;
    Renderer& operator=(const Renderer&) = delete;

    void setScene(const scene::Scene& scene);  // new geometry: the temporal history is dropped
    // One more mesh (index scene().meshes.size() - 1), uploaded alone; nothing draws it until an
    // instance list names it, so the history stays.
    void addMesh(scene::Mesh mesh);
    // Change one part of the scene; the temporal method notices the change and recomputes the frame.
    // An explicit camera or light wins over the file's animation: it is used as given at every time,
    // detached from any node (Camera::node / Light::node are ignored). setLight replaces every light of
    // the scene with this one.
    void setCamera(const scene::Camera& camera);
    void setLight(const scene::Light& light);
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
    // After the frame's fence, with FrameRequest::readShadowMaps: light `light`'s shadow-map depth (its
    // extent in `extent`, row 0 first), or nothing where that light had no map of tavs's own this frame.
    std::vector<float> readShadowMap(uint32_t light, uint64_t frameNumber, glm::uvec2* extent = nullptr) const;
    // The same for the map's min/max pyramid, where this frame had one: its levels' (min, max) pairs, level 0
    // first, row by row (the map's extent in `mapExtent`; passes::minmaxLevelExtent gives each level's size).
    std::vector<float> readPyramid(uint32_t light, uint64_t frameNumber, glm::uvec2* mapExtent = nullptr) const;
    // Per-pass GPU times of the newest frame whose timestamps are available (never waits).
    std::optional<vk::FrameTimings> lastTimings();
    const graph::CompiledPlan& lastPlan() const { return lastPlan_; }
    const vk::Context& context() const { return ctx_; }
    // This frame's lights (one absent light when the scene has none) and the casters of each; light() and
    // casters() are the first light's.
    const frame::LightState& light() const { return lights_.at(0); }
    const std::vector<frame::LightState>& lights() const { return lights_; }
    const frame::CameraState& camera() const { return camera_; }
    const frame::CasterAnalysis& casters() const { return casters_.at(0); }
    const std::vector<frame::CasterAnalysis>& castersPerLight() const { return casters_; }
    // Whether this frame computed in-scatter (false: no light or sigma_s = 0, the scatter passes are culled).
    bool scatterActive() const { return scatterActive_; }
    // Whether the last frame read the host's shadow map (false when it needed no shadow map).
    bool hostShadowMapUsed() const { return hostShadowMapUsed_; }
    // The temporal method's decision for the last recorded frame (mode Full for the other methods).
    const TemporalDecision& lastTemporal() const { return temporal_.decision(); }
    // Mask coverage (fraction of pixels marched again) of the newest completed masked frame.
    std::optional<double> lastMaskCoverage() { return temporal_.lastMaskCoverage(); }
    // The mask coverage of masked frame `frameNumber`, after its fence (nullopt for other frames).
    std::optional<double> maskCoverageOf(uint64_t frameNumber) { return temporal_.maskCoverageOf(frameNumber); }

private:
    // This frame's decisions, made by prepareFrame() before any pass is added.
    struct FramePlan {
        const HostFrame* host = nullptr;
        uint32_t slot = 0;                // frame-in-flight slot: uniforms and readback buffers
        bool hybrid = false;              // bounded by shadow volumes (hybrid and temporal)
        bool temporal = false;            // the temporal method runs (it needs something to scatter)
        bool maskSurface = false;         // temporal tool path: surface images kept and redrawn under the mask
        bool cacheShadows = false;        // temporal, not reused: shadow maps kept across frames (ShadowMapCache)
        std::vector<bool> needShadowMap;  // per light
        bool readShadowMaps = false;      // FrameRequest::readShadowMaps
        passes::PassFrame pf;             // the frame's passes (light 0's uniform slice)
        std::vector<passes::PassFrame> lightFrames;  // per light: its uniform slice, light and pass-name tag
    };
    FramePlan prepareFrame(uint64_t frameNumber, const FrameRequest& request);
    // This frame's lights (the host's, or the scene's at this frame's transforms; one absent light when
    // there is none): their states, shadow projections, casters, and whether anything scatters.
    void prepareLights(const HostFrame* host, float rayReach);
    // Every light's shadow map (with its frame), in light order.
    std::vector<passes::SurfaceLight> addShadowMaps(graph::FrameGraph& g, const FramePlan& plan);
    passes::SurfaceOutputs addSurface(graph::FrameGraph& g, const FramePlan& plan,
                                      const std::vector<passes::SurfaceLight>& lights);
    // The scatter image (invalid when nothing scatters and there is no host output to fill): the one
    // light's, or the sum of every light's.
    graph::ImageHandle addScatter(graph::FrameGraph& g, const FramePlan& plan,
                                  const std::vector<passes::SurfaceLight>& lights, const passes::SurfaceOutputs& surf);
    // Light `index`'s scatter image.
    graph::ImageHandle addLightScatter(graph::FrameGraph& g, const FramePlan& plan,
                                       const std::vector<passes::SurfaceLight>& lights, uint32_t index,
                                       const passes::SurfaceOutputs& surf);
    // The shadow map's min/max pyramid when the marcher or the shadow volumes read it (invalid otherwise).
    // Light `index`'s shadow map size this frame (the host's map, or tavs's own).
    glm::uvec2 mapExtent(const FramePlan& plan, uint32_t index) const;
    graph::ImageHandle addPyramid(graph::FrameGraph& g, const FramePlan& plan, uint32_t index,
                                  graph::ImageHandle shadow);
    // Reduced-resolution marching of one light: march_lowres, the refine cells and refine_classify,
    // march_refine, then upsample (into in.target when valid); returns the full-resolution scatter image.
    graph::ImageHandle addLowresScatter(graph::FrameGraph& g, const passes::PassFrame& pf,
                                        const passes::ScatterInputs& in, graph::ImageHandle distance);
    bool lightScatters(uint32_t index) const;
    // Host path: the scatter output (zero when nothing scatters) and the mask view, left for the host's shaders.
    void addHostOutputs(graph::FrameGraph& g, const FramePlan& plan, graph::ImageHandle scatter);
    void addShadowReadbacks(graph::FrameGraph& g, const FramePlan& plan, const std::vector<passes::SurfaceLight>& maps);
    void addPyramidReadback(graph::FrameGraph& g, const FramePlan& plan, uint32_t index, graph::ImageHandle pyramid);
    void addReadbacks(graph::FrameGraph& g, const FramePlan& plan, const std::vector<Aov>& aovs,
                      const passes::SurfaceOutputs& surf, graph::ImageHandle scatter, graph::ImageHandle beauty);
    // The shadow map's projection quantities in light_ (texel size, depth convention), for tavs's own
    // map or the host's (whose projection replaces light_.viewProj).
    void setShadowProjection(frame::LightState& light, const frame::HostShadowMap* hostMap) const;
    // Compiles and records the frame's graph, then commits the temporal history.
    void executeFrame(graph::FrameGraph& g, VkCommandBuffer cmd, uint64_t frameNumber);

    const vk::Context& ctx_;
    RendererSettings settings_;
    vk::MemoryAllocator memory_;
    vk::ResourceAllocator resources_;
    vk::VulkanBackend backend_;
    passes::Samplers samplers_;
    VkFormat stencilFormat_;
    PassSet passes_;
    TemporalFrame temporal_;
    ShadowMapCache shadowCache_;
    std::vector<std::unique_ptr<passes::KeptSilhouettes>> keptSilhouettes_;  // per light

    scene::Scene scene_;
    std::unique_ptr<frame::GpuScene> gpuScene_;
    frame::LightBounds lightBounds_;
    std::vector<vk::Buffer> uniforms_;  // one per frame in flight, kMaxLights slices of uniformStride_ bytes
    VkDeviceSize uniformStride_ = 0;
    graph::PersistentImage noShadow_{"no_shadow",
                                     VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT};
    // Readback targets per AOV and frame-in-flight slot.
    std::vector<std::array<std::unique_ptr<graph::PersistentBuffer>, size_t(Aov::Count)>> readback_;
    // Shadow-map readbacks per frame-in-flight slot and light, with the extent each holds (0: none).
    struct ShadowReadback {
        std::unique_ptr<graph::PersistentBuffer> buffer, pyramid;
        glm::uvec2 extent{0, 0};
        glm::uvec2 pyramidMap{0, 0};  // the extent of the map the pyramid read back belongs to (0: none)
    };
    std::vector<std::array<ShadowReadback, gpu::kMaxLights>> shadowReadback_;
    // This frame's inputs (they must outlive the graph's execution).
    std::vector<glm::mat4> world_;
    frame::CameraState camera_;
    std::vector<frame::LightState> lights_;
    std::vector<frame::CasterAnalysis> casters_;  // per light
    bool scatterActive_ = false;
    bool hostShadowMapUsed_ = false;
    // This frame's reduced-resolution images shared by the lights: the distance min/max and the refine
    // stencil (one bit per light); invalid at scale 1.
    graph::ImageHandle distanceMinMax_, refineMask_;
    // Host path outputs: the scatter image of non-temporal frames (temporal frames publish the history)
    // and the mask view.
    graph::PersistentImage scatterOutput_{"scatter_output",
                                          VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_STORAGE_BIT |
                                              VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT |
                                              VK_IMAGE_USAGE_TRANSFER_DST_BIT};
    bool hostOutputIsHistory_ = false;
    bool hostFrameRecorded_ = false;
    graph::PersistentImage maskOutput_{"mask_view", VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT |
                                                        VK_IMAGE_USAGE_TRANSFER_SRC_BIT};
    graph::CompiledPlan lastPlan_;
};

}  // namespace tavs::render
