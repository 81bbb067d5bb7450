// Surface pass: every mesh shaded by the light through the shadow map, attenuated towards the camera
// (the first term of the paper's Eq. 1), into a linear HDR target; also the camera's depth buffer and
// the distance from the camera to the hit (t_hit of the scatter integral; camera far where nothing is hit).
//
// The temporal method keeps the three images from frame to frame (persistent targets) and, on masked
// frames, redraws only the pixels of the motion mask: the mask lives in the stencil aspect of the
// camera's depth/stencil image, the masked pixels are reset to the clear values and every mesh is drawn
// with the stencil test, so each masked pixel gets exactly what the unmasked pass computes (the same
// pipeline state, shader, draw order and depth format) and the others keep the previous frame's values,
// which the conservative mask guarantees are this frame's (docs/temporal.md).
#pragma once
#include "graph/frame_graph.h"
#include "passes/pass_frame.h"

namespace tavs::passes {

struct SurfaceOutputs {
    graph::ImageHandle radiance;  // kHdrFormat
    graph::ImageHandle distance;  // kDistanceFormat
    graph::ImageHandle depth;     // the depth format given to the pass
};

// Persistent images to render into (all three valid), and whether only stencil-masked pixels are drawn.
struct SurfaceTargets {
    SurfaceOutputs images;
    bool masked = false;
};

class SurfacePass {
public:
    // depthFormat: the camera depth image's format; with a stencil aspect the pass can also run masked.
    SurfacePass(const vk::Context& ctx, VkFormat depthFormat);
    // Without a light the renderer passes a 1x1 placeholder depth image the shader never samples.
    SurfaceOutputs add(graph::FrameGraph& graph, const PassFrame& frame, graph::ImageHandle shadowMap,
                       const SurfaceTargets* targets = nullptr) const;
    VkFormat depthFormat() const { return depthFormat_; }
    bool canMask() const { return maskedPipeline_.handle() != VK_NULL_HANDLE; }

private:
    VkFormat depthFormat_;
    vk::Pipeline pipeline_;        // every pixel (depth attachment only)
    vk::Pipeline maskedPipeline_;  // stencil == 1 only (depth + stencil attachments of the same image)
    vk::Pipeline clearPipeline_;   // resets stencil == 1 pixels to the clear values
};

}  // namespace tavs::passes
