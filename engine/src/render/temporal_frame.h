// The temporal method for one renderer (Lin et al. 2013, Sec. 3, made exact): the one owner of the
// history. Per frame it decides full / masked / reused (decide()), adds the masked or kept surface and
// scatter work to the frame's graph, and, once the graph is recorded, makes this frame's images the
// history for its poses (finishFrame()). The history images persist across frames; everything else
// about the frame comes in through TemporalInputs.
//
// Several lights: each light keeps its own scatter history (the scatter AOV is their sum, so one light's
// part cannot be re-marched inside a summed image). One decision serves all of them, and one stencil
// image holds every light's mask, a bit each (the movers that changed where the camera or that light
// sees them, with their slabs from that light): each light re-marches only its bit's pixels, a light
// whose movers did not change re-marches nothing, and the surface pass redraws the union.
//
//   where the mask is decided:     decide() -> TemporalState::decide (temporal_state.*)
//   where the history is swapped:  finishFrame()
#pragma once
#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include <glm/glm.hpp>

#include "frame/casters.h"
#include "frame/frame_setup.h"
#include "frame/gpu_scene.h"
#include "graph/frame_graph.h"
#include "graph/persistent.h"
#include "passes/mask_pyramid.h"
#include "passes/pass_frame.h"
#include "passes/scatter_pass.h"
#include "passes/surface_pass.h"
#include "render/pass_set.h"
#include "render/temporal_state.h"
#include "scene/scene.h"
#include "vk/occlusion_counter.h"

namespace tavs::render {

struct TemporalFrameSettings {
    TemporalSettings decisions;
    float maskDilationTexels = 2.5f;  // slab half-width in shadow-map texels
    int surfacePcfRadius = 1;         // the surface pass's PCF kernel, which a masked surface pass must cover
    uint32_t steps = 64;
    frame::ShadowMapSettings shadow;
    // Reduced-resolution marching (RendererSettings::marchScale): each light keeps its samples and refine
    // cells too, and re-marches the samples and refined pixels the mask holds (addLowresScatter).
    uint32_t marchScale = 1;
    frame::RefineRule refine;
};

// This frame, as the renderer computed it.
struct TemporalInputs {
    const scene::Scene* scene = nullptr;  // meshes (bounds) and medium
    const frame::GpuScene* gpuScene = nullptr;
    const std::vector<glm::mat4>* world = nullptr;  // this frame's node transforms
    const frame::CameraState* camera = nullptr;
    const std::vector<frame::LightState>* lights = nullptr;       // every light (absent ones too)
    const std::vector<frame::CasterAnalysis>* casters = nullptr;  // per light
    float rayReach = 0.0f;                     // how far a camera or light ray can run through the scene
    glm::vec3 sceneMin{0.0f}, sceneMax{0.0f};  // world bounds holding every surface (the lights' fitted bounds)
    uint32_t width = 0, height = 0;
    bool maskSurface = false;  // keep the surface images too and redraw them under the mask
    bool reset = false;        // the caller asks to forget the history
};

// A light's shadow maps as differential re-marching sees them (TemporalFrame::addScatter): the version of
// this frame's map (ShadowMapCache::version; 0 when it is not one tavs keeps, e.g. the host's) and the kept
// image holding the map the light's history was marched with (invalid where none does).
struct TemporalShadowMaps {
    uint64_t currentVersion = 0;
    graph::ImageHandle previous;
};

class TemporalFrame {
public:
    TemporalFrame(const vk::Context& ctx, vk::ResourceAllocator& resources, const PassSet& passes,
                  VkFormat stencilFormat, const TemporalFrameSettings& settings, uint32_t framesInFlight);
    ~TemporalFrame();
    TemporalFrame(const TemporalFrame&) = delete;
    TemporalFrame& operator=(const TemporalFrame&) = delete;

    // Decides this frame from `in` (which must outlive the frame's recording).
    const TemporalDecision& decide(const TemporalInputs& in);
    // A frame the temporal method does not run (another method, or nothing scatters): nothing is
    // committed and the history stays as it was.
    void idle(const char* reason);
    const TemporalDecision& decision() const { return decision_; }
    // Whether this frame draws the motion mask (a temporal frame decided masked).
    bool masked() const { return active_ && decision_.mode == TemporalMode::Masked; }
    // Whether this frame marches every pixel (idle frames march everything when something scatters).
    bool marchesAll() const { return !active_ || decision_.mode == TemporalMode::Full; }

    // The motion mask's slab half-width for this frame's light (radians for spot, scene units for
    // directional), including a masked surface pass's PCF reach.
    float maskDilation(const frame::LightState& light, bool maskSurface) const;

    // Graph building, after decide(): the surface images (kept, masked or redrawn whole) and light
    // `index`'s scatter image (kept, masked or marched whole; `in` carries its shadow map and the
    // distance, `pyramid` that map's min/max pyramid for the shadow volumes' slabs). `lights`: every
    // light's frame (uniform slice) and shadow map, in light order.
    passes::SurfaceOutputs addSurface(graph::FrameGraph& g, const passes::PassFrame& pf,
                                      const std::vector<passes::SurfaceLight>& lights);
    graph::ImageHandle addScatter(graph::FrameGraph& g, const std::vector<passes::SurfaceLight>& lights, uint32_t index,
                                  passes::ScatterInputs in, graph::ImageHandle pyramid,
                                  const TemporalShadowMaps& maps = {});
    // The version of the shadow map light `index`'s history was marched with (0: none known), and whether
    // this frame corrects that light differentially if the map is still kept (decided in decide()).
    uint64_t historyMapVersion(uint32_t index) const { return historyMapVersion_[index]; }
    bool plansDelta(uint32_t index) const { return deltaPlanned_.size() > index && deltaPlanned_[index]; }
    // The sum of several lights' scatter images on the masked surface path (after addScatter): kept across
    // frames, summed again only under the mask on masked frames, not at all on reused ones.
    graph::ImageHandle addScatterSum(graph::FrameGraph& g, const passes::PassFrame& pf,
                                     const std::vector<graph::ImageHandle>& images);
    // The beauty image on the masked surface path (after addSurface and addScatter): kept across frames,
    // summed again only under the mask on masked frames, not at all on reused ones.
    graph::ImageHandle addCombine(graph::FrameGraph& g, const passes::PassFrame& pf, graph::ImageHandle surface,
                                  graph::ImageHandle scatter);
    // The motion mask of a masked frame, for readback and the mask view.
    graph::PersistentImage& maskImage() { return motionMask_; }
    // Light `index`'s scatter history (with one light, the host path's output on temporal frames).
    const graph::PersistentImage& scatterHistory(uint32_t index = 0) const { return *scatterHistory_[index]; }

    // Frame boundaries: before the graph executes (selects this frame's coverage query) and after it was
    // recorded (the frame's images become the history for its poses).
    void beginFrame(uint64_t frameNumber, uint64_t pixels);
    void finishFrame();
    // New geometry or instances: the history is dropped.
    void invalidate();
    // Mask coverage (fraction of pixels marched again) of the newest completed masked frame.
    std::optional<double> lastMaskCoverage();
    // The mask coverage of masked frame `frameNumber`, once its count has completed (else nullopt).
    std::optional<double> maskCoverageOf(uint64_t frameNumber);

private:
    bool cameraNearMovers() const;
    // lightPyramids_ for this frame's movers.
    void planPyramids();
    // Which lights may correct differentially this frame, and the regions their movers can have changed.
    void planDelta();
    // The world bounds, at both poses, of light `light`'s movers that cast for it (poseBoxes_).
    std::vector<std::pair<glm::vec3, glm::vec3>> castingBoxes(uint32_t light) const;
    // The rectangles holding the pixels marched whole this frame (footprintRects_), after planDelta().
    void planFootprintRects();
    // The movers' footprints' rectangle at both poses (moversRect_).
    std::optional<VkRect2D> moversScreenRect(const glm::mat4& cameraClip) const;
    // A rectangle holding every pixel whose surface (radiance, distance, depth) can differ from the kept
    // one on this masked frame (surfaceRect_; none: anywhere).
    void planSurfaceRect();
    passes::MaskDeltaMarks deltaMarks(uint32_t light) const;
    // addScatter at a march scale above 1 (temporal_lowres.cpp), after the mask is set up in `in`.
    graph::ImageHandle addLowresScatter(graph::FrameGraph& g, const passes::PassFrame& pf, uint32_t index,
                                        passes::ScatterInputs in, graph::ImageHandle pyramid);
    // The lights' bits of this frame's motion mask (those with movers).
    uint32_t maskedBits() const;
    bool scatters(uint32_t light) const;
    // The union of every present light's mask into `stencil` (keepDepth: the camera's depth image's stencil).
    graph::ImageHandle addMask(graph::FrameGraph& g, const std::vector<passes::SurfaceLight>& lights,
                               graph::ImageHandle stencil, bool keepDepth);

    vk::ResourceAllocator& resources_;
    const PassSet& passes_;
    VkFormat stencilFormat_;
    TemporalFrameSettings settings_;
    TemporalState state_;
    vk::OcclusionCounter coverage_;

    // The history: scatter per light (updated in place), the surface pass's images (tool path), the
    // stencil mask, and the node transforms it was computed with.
    std::vector<std::unique_ptr<graph::PersistentImage>> scatterHistory_;  // kMaxLights, made on first use
    graph::PersistentImage surfaceHistory_{"surface_history",
                                           VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_STORAGE_BIT |
                                               VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT};
    graph::PersistentImage distanceHistory_{"distance_history",
                                            VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_STORAGE_BIT |
                                                VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT};
    graph::PersistentImage beautyHistory_{"beauty_history",
                                          VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_STORAGE_BIT |
                                              VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT};
    graph::PersistentImage sumHistory_{"scatter_sum_history",
                                       VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_STORAGE_BIT |
                                           VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT};
    graph::PersistentImage motionMask_{"motion_mask", VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT |
                                                          VK_IMAGE_USAGE_TRANSFER_SRC_BIT | VK_IMAGE_USAGE_SAMPLED_BIT};
    // Reduced march scale, per light (made on first use): the reduced grid's samples, the refine cells whose
    // pixels hold marches in refinedHistory_, and those marches.
    std::vector<std::unique_ptr<graph::PersistentImage>> sampleHistory_, cellsHistory_, refinedHistory_;
    std::vector<bool> cellsWritten_ = std::vector<bool>(scene::kMaxLights, false);  // this frame
    std::vector<glm::mat4> historyWorld_;
    // Differential re-marching, per light: the version of the shadow map the history was marched with, and
    // how many frames the light has corrected differentially (which rows it marches whole next).
    std::vector<uint64_t> historyMapVersion_ = std::vector<uint64_t>(scene::kMaxLights, 0);
    std::vector<uint32_t> deltaFrames_ = std::vector<uint32_t>(scene::kMaxLights, 0);

    // This frame.
    TemporalInputs in_;
    TemporalDecision decision_;
    HistoryKey key_;
    std::vector<uint32_t> movers_;  // movers that changed this frame where the camera or a light sees them
    std::vector<std::vector<uint32_t>> lightMovers_;     // per light: those where the camera or that light sees them
    std::vector<std::vector<bool>> lightFootprintOnly_;  // per light and mover: seen by the camera, casting nothing
    // Per light, for mover m at pose p (0: the history's, 1: this frame's) at [p * movers + m]: the
    // pyramid the mask draws for it instead of its slabs (passes/mask_pyramid.h), where it has one.
    std::vector<std::vector<std::optional<passes::MaskPyramid>>> lightPyramids_;
    // Per draw item that is in movers_: its world bounds at the history's pose and at this frame's.
    std::vector<std::array<std::pair<glm::vec3, glm::vec3>, 2>> poseBoxes_;
    std::optional<VkRect2D> moversRect_;  // the movers at both poses on screen (nullopt: unbounded)
    bool active_ = false;                 // decide() ran: finishFrame() commits
    // Per light: whether this frame may correct differentially (its mask then carries kFootprintBit and the
    // refresh band), the region the movers can have changed in its map, and the version
    // of the map it marched this frame.
    std::vector<bool> deltaPlanned_;
    std::vector<passes::ShadowChangeRegion> changeRegion_;
    std::vector<VkRect2D> footprintRects_;  // this frame's, for the pixels marched whole (PassFrame::footprintRects)
    // Masked frame, masked surface: each light's region where its changed texels can shade a surface point
    // (none: nothing it casts moved), and whether the surface pass redraws only kSurfaceBit's pixels.
    std::vector<std::optional<passes::ShadowChangeRegion>> surfaceRegions_;
    bool surfaceMarked_ = false;
    std::optional<VkRect2D> surfaceRect_;  // masked frame: holds every pixel whose surface can change (planSurfaceRect)
    std::vector<uint64_t> frameMapVersion_;
    graph::ImageHandle surfaceMask_;  // masked frame: the mask (in the camera's depth image on the masked surface path)
    // Reduced march scale, this frame: the mask on the reduced grid, the refine stencils (the moved refined
    // pixels, and the ones whose cells are new) and the distance's per-block min/max, shared by the lights.
    graph::ImageHandle lowresMask_, movedRefine_, newRefine_, distanceMinMax_;
    bool coverageCounted_ = false;  // the first masked scatter pass of the frame counts the mask's pixels
    bool beautyWritten_ = false;    // this frame's combine leaves the whole beauty image in beautyHistory_
    bool sumWritten_ = false;       // this frame's scatter sum leaves the whole sum in sumHistory_
};

}  // namespace tavs::render
