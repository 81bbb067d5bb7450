#include "vk/occlusion_counter.h"

#include <algorithm>

#include "vk/check.h"
#include "vk/context.h"

namespace tavs::vk {

OcclusionCounter::OcclusionCounter(const Context& ctx, uint32_t framesInFlight) : ctx_(ctx) {
    ring_.resize(std::max(1u, framesInFlight) + 1);
    try {
        for (auto& s : ring_) {
            VkQueryPoolCreateInfo qi{VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
            qi.queryType = VK_QUERY_TYPE_OCCLUSION;
            qi.queryCount = kRanges;
            TAVS_VK(ctx.fn().vkCreateQueryPool(ctx.device(), &qi, ctx.allocator(), &s.pool));
            ctx.fn().vkResetQueryPool(ctx.device(), s.pool, 0, kRanges);
        }
    } catch (...) {
        release();  // the destructor does not run for a constructor that throws
        throw;
    }
}

OcclusionCounter::~OcclusionCounter() { release(); }

void OcclusionCounter::release() {
    for (auto& s : ring_) ctx_.fn().vkDestroyQueryPool(ctx_.device(), s.pool, ctx_.allocator());
    ring_.clear();
}

void OcclusionCounter::collect() {
    for (auto& s : ring_) {
        if (!s.pending) continue;
        uint64_t data[kRanges][2] = {};  // per query: samples, availability
        VkResult r =
            ctx_.fn().vkGetQueryPoolResults(ctx_.device(), s.pool, 0, s.used, sizeof data, data, sizeof data[0],
                                            VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WITH_AVAILABILITY_BIT);
        if (r != VK_SUCCESS && r != VK_NOT_READY) throwVulkan("vkGetQueryPoolResults", r);
        uint64_t samples = 0;
        bool available = true;
        for (uint32_t q = 0; q < s.used; ++q) {
            samples += data[q][0];
            available = available && data[q][1] != 0;
        }
        if (!available) continue;
        s.pending = false;
        if (!last_ || last_->frame <= s.frame) last_ = OcclusionResult{s.frame, samples, s.pixels};
    }
}

void OcclusionCounter::beginFrame(uint64_t frame, uint64_t pixels) {
    collect();
    Slot& s = ring_[frame % ring_.size()];
    s.pending = false;
    s.used = 0;
    ctx_.fn().vkResetQueryPool(ctx_.device(), s.pool, 0, kRanges);
    s.frame = frame;
    s.pixels = pixels;
    current_ = &s;
}

void OcclusionCounter::begin(VkCommandBuffer cmd) {
    if (!current_) return;
    if (current_->used >= kRanges)
        throw Error(ErrorKind::Runtime, "occlusion counter: more draws than queries in a frame");
    ctx_.fn().vkCmdBeginQuery(cmd, current_->pool, current_->used,
                              ctx_.info().preciseOcclusion ? VK_QUERY_CONTROL_PRECISE_BIT : 0);
}

void OcclusionCounter::end(VkCommandBuffer cmd) {
    if (!current_) return;
    ctx_.fn().vkCmdEndQuery(cmd, current_->pool, current_->used++);
    current_->pending = true;
}

}  // namespace tavs::vk
