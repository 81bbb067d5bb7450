#include "passes/pass_frame.h"

namespace tavs::passes {

void setViewport(const vk::Context& ctx, VkCommandBuffer cmd, uint32_t w, uint32_t h) {
    VkViewport vp{0.0f, 0.0f, float(w), float(h), 0.0f, 1.0f};
    VkRect2D sc{{0, 0}, {w, h}};
    ctx.fn().vkCmdSetViewport(cmd, 0, 1, &vp);
    ctx.fn().vkCmdSetScissor(cmd, 0, 1, &sc);
}

}  // namespace tavs::passes
