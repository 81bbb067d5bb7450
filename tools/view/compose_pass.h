// tavs-view's last pass, a compute pass that makes of the forward pass's surface radiance and tavs's
// scatter image what tavs-render makes of its AOVs (shaders/view_compose.comp): the linear picture in
// place (tavs-render's beauty, or its surface / scatter AOV per view mode) and the tonemapped RGBA8
// display image (tavs-render's PNG), both left in TRANSFER_SRC_OPTIMAL for the blit and the screenshot.
#pragma once
#include "host_renderer.h"
#include "push_layout.h"

namespace view {

enum class ViewMode : uint32_t { Beauty = 0, Scatter = 1, Surface = 2 };

struct ComposeParams {
    ViewMode mode = ViewMode::Beauty;
    float exposure = 1.0f;
    bool showMask = false;  // tint the pixels tavs marched this frame (needs the mask view)
};

class ComposePass {
public:
    explicit ComposePass(const host::Device& device);
    ~ComposePass();
    ComposePass(const ComposePass&) = delete;
    ComposePass& operator=(const ComposePass&) = delete;
    // radiance: RGBA32F in COLOR_ATTACHMENT_OPTIMAL (the forward pass's output); display: RGBA8, any
    // prior contents discarded. scatter / mask: tavs's views (SHADER_READ_ONLY_OPTIMAL); mask may be null.
    void record(VkCommandBuffer cmd, const host::Image& radiance, const host::Image& display, VkImageView scatter,
                VkImageView mask, const ComposeParams& p) const;

private:
    const host::Device& device_;
    VkSampler sampler_ = VK_NULL_HANDLE;
    PushLayout layout_;
    VkPipeline pipeline_ = VK_NULL_HANDLE;
};

}  // namespace view
