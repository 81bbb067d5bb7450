// Surface pass: every mesh shaded by the lights through their shadow maps, attenuated towards the camera
// (the first term of the paper's Eq. 1), into a linear HDR target; also the camera's depth buffer and
// the distance from the camera to the hit (t_hit of the scatter integral; camera far where nothing is hit).
// The first light draws the meshes with the depth test (its slice carries the ambient term); every further
// light draws them again with depth EQUAL and adds its direct term (additive blending), so the radiance is
// the sum over lights and the depth and distance are the first draw's.
//
// The temporal method keeps the three images from frame to frame (persistent targets) and, on masked
// frames, redraws only the pixels of the motion mask: the mask lives in the stencil aspect of the
// camera's depth/stencil image, the masked pixels are reset to the clear values and every mesh is drawn
// with the stencil test, so each masked pixel gets exactly what the unmasked pass computes (the same
// pipeline state, shader, draw order and depth format) and the others keep the previous frame's values,
// which the conservative mask guarantees are this frame's (docs/temporal.md).
#pragma once
#include <optional>

#include "graph/frame_graph.h"
#include "passes/light_kind_pipelines.h"
#include "passes/pass_frame.h"

namespace tavs::passes {

struct SurfaceOutputs {
    graph::ImageHandle radiance;  // kHdrFormat
    graph::ImageHandle distance;  // kDistanceFormat
    graph::ImageHandle depth;     // the depth format given to the pass
};

// One light the surface is shaded by: its frame (uniform slice, shadow sampler) and its shadow map.
struct SurfaceLight {
    PassFrame frame;
    graph::ImageHandle shadowMap;
};

// Persistent images to render into (all three valid), and whether only stencil-masked pixels are drawn.
// bounds (masked): a rectangle holding every masked pixel whose values can differ from the kept ones; the
// draws are scissored to it and the masked pixels outside keep their values.
struct SurfaceTargets {
    SurfaceOutputs images;
    bool masked = false;
    std::optional<VkRect2D> bounds;
    uint32_t stencilBits = 0xff;  // masked: the pixels with one of these stencil bits set are redrawn
};

class SurfacePass {
public:
    // depthFormat: the camera depth image's format; with a stencil aspect the pass can also run masked.
    SurfacePass(const vk::Context& ctx, VkFormat depthFormat);
    // lights: at least one (the first's slice holds the ambient term). Without a light the renderer passes a
    // 1x1 placeholder depth image the shader never samples.
    SurfaceOutputs add(graph::FrameGraph& graph, const PassFrame& frame, const std::vector<SurfaceLight>& lights,
                       const SurfaceTargets* targets = nullptr) const;
    VkFormat depthFormat() const { return depthFormat_; }
    bool canMask() const { return maskedPipeline_.valid(); }

private:
    VkFormat depthFormat_;
    // Per light kind (surface.frag's specialization): each light's draw shades only its own kind's light.
    LightKindPipelines pipeline_;           // every pixel (depth attachment only)
    LightKindPipelines maskedPipeline_;     // stencil == 1 only (depth + stencil attachments of the same image)
    LightKindPipelines addPipeline_;        // a further light: depth EQUAL, its direct term added to the radiance
    LightKindPipelines maskedAddPipeline_;  // the same under the stencil mask
    vk::Pipeline clearPipeline_;            // resets stencil == 1 pixels to the clear values
};

}  // namespace tavs::passes
