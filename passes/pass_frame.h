// What every pass's record function may use besides graph resources: the device, the scene's GPU
// buffers, this frame's node transforms, the frame's uniform block and shared samplers. Owned by the
// renderer; valid for the duration of one FrameGraph::execute().
#pragma once
#include <functional>
#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "core/frame_stage.h"
#include "frame/frame_setup.h"
#include "frame/gpu_scene.h"
#include "frame/settings.h"
#include "graph/backend.h"
#include "passes/face_culling.h"
#include "shaders/common/shared_types.h"
#include "vk/context.h"
#include "vk/pipeline.h"

namespace tavs::passes {

struct Samplers {
    vk::Sampler shadowCompare;           // linear + LESS_OR_EQUAL comparison: hardware 2x2 PCF per tap
    vk::Sampler shadowCompareReversedZ;  // the same for reversed-Z host shadow maps (GREATER_OR_EQUAL)
    vk::Sampler nearestClamp;
};

class KeptSilhouettes;

struct PassFrame {
    const vk::Context* ctx = nullptr;
    const frame::GpuScene* scene = nullptr;
    const std::vector<glm::mat4>* world = nullptr;  // per node, this frame
    VkBuffer uniforms = VK_NULL_HANDLE;             // FrameUniforms for this frame, one slice per light
    VkDeviceSize uniformOffset = 0;                 // this light's slice
    uint32_t width = 0, height = 0;
    float cameraFar = 100.0f;  // distance written where a ray hits nothing
    const frame::CameraState* camera = nullptr;
    const Samplers* samplers = nullptr;
    const frame::LightState* light = nullptr;
    // Appended to the names of the passes this light has to itself ("[light 1]"); empty in a one-light scene.
    std::string lightTag;
    uint32_t maskBit = 1;  // this light's bit in the motion mask's stencil (light i: 1 << i)
    // Further stencil bits a light test requires set (maskAlso) or clear (maskClear): the temporal method's
    // differential re-marching splits a light's masked pixels by kFootprintBit (setStencilLightTest).
    uint32_t maskAlso = 0, maskClear = 0;
    // Disjoint rectangles holding every pixel whose stencil has kFootprintBit set (the movers' footprints
    // and the refresh band); empty: not known. A draw whose test requires that bit is issued once per
    // rectangle under its scissor (drawPerFootprintRect), so the rasteriser skips the rest of the screen.
    std::vector<VkRect2D> footprintRects;
    // This light's kept static-caster silhouettes (passes/kept_silhouettes.h); null: extract every caster.
    KeptSilhouettes* keptSilhouettes = nullptr;
    // Moving casters with a mask proxy get their shadow-volume bounds from it (passes/bounds_proxy.h).
    bool boundsProxies = true;
    // The surface pass culls the back faces of closed meshes seen from outside (passes/face_culling.h).
    bool cullHiddenFaces = true;
    std::string passName(const char* name) const { return name + lightTag; }
    // The comparison sampler for this frame's shadow map (its depth convention).
    VkSampler shadowSampler() const {
        return light && light->shadowReversedZ ? samplers->shadowCompareReversedZ.handle()
                                               : samplers->shadowCompare.handle();
    }
};

// The view to sample one aspect of an image through: a depth/stencil image's depth- or stencil-only view,
// a single-aspect image's own view.
VkImageView aspectView(const graph::PhysicalImage& image, VkImageAspectFlagBits aspect);

// A memory barrier between two compute dispatches inside one pass (the graph orders passes, not the
// dispatches within one): `src` accesses of the first made visible to `dst` accesses of the next.
// indirect: the next one is an indirect dispatch whose arguments the first wrote or whose argument
// buffer it writes (the indirect read is ordered both ways too).
void computeBarrier(const vk::Context& ctx, VkCommandBuffer cmd, VkAccessFlags2 src, VkAccessFlags2 dst,
                    bool indirect = false);

// Viewport and scissor covering w x h (at x, y).
void setViewport(const vk::Context& ctx, VkCommandBuffer cmd, uint32_t w, uint32_t h, uint32_t x = 0, uint32_t y = 0);

// Pushes `push` and draws `mesh`: its triangle list, or its triangles-with-adjacency list (the
// shadow-volume and motion-mask geometry shaders). Meshes without that index data are skipped.
enum class MeshTopology { Triangles, Adjacency };
void drawMesh(const vk::Context& ctx, VkCommandBuffer cmd, const vk::Pipeline& pipeline, const frame::GpuMesh& mesh,
              const gpu::DrawPush& push, MeshTopology topology);
// The same with another push-constant block (its bytes).
void drawMesh(const vk::Context& ctx, VkCommandBuffer cmd, const vk::Pipeline& pipeline, const frame::GpuMesh& mesh,
              std::span<const std::byte> push, MeshTopology topology);

// Which draw items a mesh pass draws: all, or only those with (without) an alpha-masked material; and
// all, or only those that may move (scene::DrawItem::moving) or only those that may not.
enum class ItemFilter { All, Opaque, Masked };
enum class ItemMotion { Any, Static, Moving };

// The push constants of `item` at this frame's pose: model matrix, base colour, alpha cutoff, and the
// point light's cube face a shadow-map draw renders (flags.z).
gpu::DrawPush drawPush(const PassFrame& frame, const scene::DrawItem& item, uint32_t lightFace = 0);

// Draws the draw items' triangles at this frame's pose (push constants from drawPush()).
void drawItems(const PassFrame& frame, VkCommandBuffer cmd, const vk::Pipeline& pipeline,
               ItemFilter filter = ItemFilter::All, uint32_t lightFace = 0, ItemMotion motion = ItemMotion::Any);

// The same for pipelines that read the material: per item, `common` plus that mesh's texture
// coordinates (kBindingTexcoords) and base-colour texture (kBindingBaseColorTexture) are pushed.
// within: a draw scissored to this rectangle skips the items whose bounds cannot cover a pixel of it
// through frame.camera (screenRectOfBoxes). A pipeline with dynamic culling (vk::GraphicsPipelineDesc::
// dynamicCull) gets each item's hiddenFaceCulling through `view` (nothing culled without one, or with
// frame.cullHiddenFaces off).
void drawMaterialItems(const PassFrame& frame, VkCommandBuffer cmd, const vk::Pipeline& pipeline,
                       const vk::DescriptorWriter& common, ItemFilter filter = ItemFilter::All, uint32_t lightFace = 0,
                       ItemMotion motion = ItemMotion::Any, const VkRect2D* within = nullptr,
                       const DrawView* view = nullptr);

// The motion mask holds one stencil bit per light (PassFrame::maskBit): set where that light's value may
// change. stencilMaskedTest passes where any bit is set (the union: what the surface pass redraws),
// writing nothing. stencilLightTest is the state of pipelines that test one light's bit, with dynamic
// masks (GraphicsPipelineDesc::dynamicStencilMasks) that setStencilLightTest sets for `frame`'s light.
// With differential re-marching the motion mask also sets kFootprintBit where a mover's surface is drawn
// at either pose (and on the refresh band): there a pixel's ray may have changed and it is marched whole;
// the light's other masked pixels keep their ray and are corrected cell by cell (shaders/scatter_delta.frag).
// Light i's bit is 1 << i, so this bit is free while a scene has at most seven lights.
inline constexpr uint32_t kFootprintBit = 0x80;
// With the masked surface pass, kSurfaceBit marks the masked pixels whose surface can change (the movers'
// footprints, and the pixels whose visible point a light's changed texels can shade: passes/surface_mark_pass.h);
// the surface pass redraws only those. Free while a scene has at most six lights.
inline constexpr uint32_t kSurfaceBit = 0x40;
VkStencilOpState stencilMaskedTest();
VkStencilOpState stencilLightTest();
// The light's bit set, and frame.maskAlso's bits set and frame.maskClear's clear.
void setStencilLightTest(const PassFrame& frame, VkCommandBuffer cmd);
// Runs `draw` once per rectangle of frame.footprintRects with the scissor on it where its stencil test
// requires kFootprintBit (frame.maskAlso) and they are known, else once as the scissor is; the scissor
// covers the frame afterwards. The rectangles are disjoint, so each pixel is drawn once.
void drawPerFootprintRect(const PassFrame& frame, VkCommandBuffer cmd, const std::function<void()>& draw);
// Whether drawPerFootprintRect draws inside frame.footprintRects only.
bool drawsInFootprintRects(const PassFrame& frame);

// Passes that set this light's bit of a mask (motion mask, refine classify): the pipelines' stencil state
// (always pass, replace under a dynamic write mask), and the start of their rendering into `view` (of
// `format`): its stencil cleared to 0 unless loadStencil, a combined format's depth loaded when loadDepth
// (else cleared to 1), the viewport set and the write mask set to the light's bit. `att` must outlive the
// rendering.
VkStencilOpState stencilMarkLight();
// A full-screen pipeline (shaders/fullscreen.vert, `frag` with LowresPush constants and `bindings`, each a
// fragment-stage combined image sampler) that marks with stencilMarkLight: the pixels it does not discard
// get the bit.
vk::GraphicsPipelineDesc fullscreenMarkingPipeline(const char* name, std::span<const uint32_t> frag,
                                                   const std::vector<uint32_t>& bindings, VkFormat stencilFormat);
void beginMaskMarking(const PassFrame& frame, VkCommandBuffer cmd, VkImageView view, VkFormat format, bool loadStencil,
                      bool loadDepth, VkRenderingAttachmentInfo (&att)[2]);

// Attaches the motion mask (`view`, of `format`) to `ri` for a stencil test that reads it: `attachment`
// (which must outlive the rendering) becomes its stencil attachment, and its depth one too where the
// format has depth (a combined image must be attached as both).
void attachMaskStencil(VkRenderingInfo& ri, VkRenderingAttachmentInfo& attachment, VkImageView view, VkFormat format);

// A colour attachment of `view` in COLOR_ATTACHMENT_OPTIMAL, cleared to `clear` and stored.
VkRenderingAttachmentInfo clearedColorAttachment(VkImageView view, VkClearColorValue clear);

// A full-screen pass's pipeline that shades only where some light's bit of the motion mask (of
// `maskFormat`) is set, into one kHdrFormat attachment: the masked variants of the sums over images.
vk::GraphicsPipelineDesc maskedFullscreenDesc(const char* name, std::span<const uint32_t> frag, VkFormat maskFormat);

// Blend state that adds the fragment's RGB to the attachment's and keeps the attachment's alpha.
VkPipelineColorBlendAttachmentState additiveBlend();

// Rendering over the frame's whole image into `color` (loaded and stored: pixels not drawn keep their
// contents), behind the motion mask's stencil (`maskView` of `maskFormat`; `stencil` must outlive it).
VkRenderingInfo maskedRendering(const PassFrame& frame, VkRenderingAttachmentInfo& color, VkImageView colorView,
                                VkRenderingAttachmentInfo& stencil, VkImageView maskView, VkFormat maskFormat);

// Reduced-resolution marching: the reduced grid of a w x h image at `scale` (blocks clipped to the image),
// and the push constants of its passes.
glm::uvec2 lowresExtent(uint32_t w, uint32_t h, uint32_t scale);
gpu::LowresPush lowresPush(const PassFrame& frame, uint32_t scale, const frame::RefineRule& rule = {});

// Formats used across passes.
constexpr VkFormat kHdrFormat = VK_FORMAT_R32G32B32A32_SFLOAT;
constexpr VkFormat kDistanceFormat = VK_FORMAT_R32_SFLOAT;
constexpr VkFormat kDepthFormat = VK_FORMAT_D32_SFLOAT;
constexpr VkFormat kShadowMapFormat = VK_FORMAT_D32_SFLOAT;

}  // namespace tavs::passes
