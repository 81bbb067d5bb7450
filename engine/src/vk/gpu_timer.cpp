#include "vk/gpu_timer.h"

#include <algorithm>

#include "vk/check.h"
#include "vk/context.h"

namespace tavs::vk {

GpuTimer::GpuTimer(const Context& ctx, uint32_t framesInFlight, uint32_t maxPasses) : ctx_(ctx), maxPasses_(maxPasses) {
    uint32_t bits = ctx.info().timestampValidBits;
    mask_ = bits >= 64 ? ~0ull : ((1ull << bits) - 1ull);
    ring_.resize(std::max(1u, framesInFlight) + 1);
    try {
        for (auto& s : ring_) {
            VkQueryPoolCreateInfo qi{VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
            qi.queryType = VK_QUERY_TYPE_TIMESTAMP;
            qi.queryCount = 2 * maxPasses_;
            TAVS_VK(ctx.fn().vkCreateQueryPool(ctx.device(), &qi, ctx.allocator(), &s.pool));
            // Host reset (Vulkan 1.2 hostQueryReset): no command needed before the first use.
            ctx.fn().vkResetQueryPool(ctx.device(), s.pool, 0, 2 * maxPasses_);
            s.names.resize(maxPasses_);
            s.stages.assign(maxPasses_, graph::kNoStage);
            s.used.assign(maxPasses_, false);
        }
    } catch (...) {
        release();  // the destructor does not run for a constructor that throws
        throw;
    }
}

GpuTimer::~GpuTimer() { release(); }

void GpuTimer::release() {
    for (auto& s : ring_) ctx_.fn().vkDestroyQueryPool(ctx_.device(), s.pool, ctx_.allocator());
    ring_.clear();
}

bool GpuTimer::tryRead(Slot& s) {
    if (!s.pending) return false;
    uint32_t n = 0;
    for (uint32_t i = 0; i < maxPasses_; ++i)
        if (s.used[i]) n = i + 1;
    if (n == 0) {
        s.pending = false;
        return false;
    }
    // Pairs of (value, availability) per query.
    std::vector<uint64_t> data(size_t(n) * 2 * 2, 0);
    VkResult r = ctx_.fn().vkGetQueryPoolResults(ctx_.device(), s.pool, 0, 2 * n, data.size() * sizeof(uint64_t),
                                                 data.data(), 2 * sizeof(uint64_t),
                                                 VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WITH_AVAILABILITY_BIT);
    // VK_NOT_READY only says some query in the range is unavailable: check the ones we wrote.
    if (r != VK_SUCCESS && r != VK_NOT_READY) throwVulkan("vkGetQueryPoolResults", r);
    for (uint32_t i = 0; i < n; ++i)
        if (s.used[i] && (data[4 * i + 1] == 0 || data[4 * i + 3] == 0)) return false;  // not all available yet
    FrameTimings ft;
    ft.frame = s.frame;
    const double toMs = double(ctx_.info().timestampPeriod) * 1e-6;
    uint64_t first = UINT64_MAX, lastEnd = 0;
    for (uint32_t i = 0; i < n; ++i)
        if (s.used[i]) first = std::min(first, data[4 * i] & mask_);
    for (uint32_t i = 0; i < n; ++i) {
        if (!s.used[i]) continue;
        uint64_t b = data[4 * i] & mask_, e = data[4 * i + 2] & mask_;
        if (e < b) e = b;  // never report negative durations (wrap within validBits is not expected per frame)
        lastEnd = std::max(lastEnd, e);
        ft.passes.push_back({s.names[i], s.stages[i], double(b - first) * toMs, double(e - first) * toMs});
    }
    ft.gpuMs = double(lastEnd - first) * toMs;
    s.pending = false;
    if (!last_ || last_->frame <= ft.frame) last_ = std::move(ft);
    return true;
}

void GpuTimer::collect() {
    for (auto& s : ring_) tryRead(s);
}

void GpuTimer::beginFrame(uint64_t frame) {
    collect();
    Slot& s = ring_[frame % ring_.size()];
    s.pending = false;  // its frame is past the frames in flight: reuse it
    ctx_.fn().vkResetQueryPool(ctx_.device(), s.pool, 0, 2 * maxPasses_);
    s.frame = frame;
    std::fill(s.used.begin(), s.used.end(), false);
    current_ = &s;
}

void GpuTimer::writeBegin(VkCommandBuffer cmd, uint32_t slot, const std::string& name, graph::StageId stage) {
    if (!current_ || slot >= maxPasses_) return;  // more passes than queries: that pass is untimed
    current_->names[slot] = name;
    current_->stages[slot] = stage;
    current_->used[slot] = true;
    current_->pending = true;
    ctx_.fn().vkCmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_TOP_OF_PIPE_BIT, current_->pool, 2 * slot);
}

void GpuTimer::writeEnd(VkCommandBuffer cmd, uint32_t slot) {
    if (!current_ || slot >= maxPasses_ || !current_->used[slot]) return;
    ctx_.fn().vkCmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_BOTTOM_OF_PIPE_BIT, current_->pool, 2 * slot + 1);
}

}  // namespace tavs::vk
