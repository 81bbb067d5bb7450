// execute(): binds physical resources, records every kept pass between its barriers and its
// begin/end bracket, emits the final barriers, writes sync state back to persistent resources.
#include <string>
#include <vector>

#include "graph/graph_impl.h"

namespace tavs::graph {

namespace {

VkImageMemoryBarrier2 toVk(const ImageBarrier& b, const PhysicalImage& image) {
    VkImageMemoryBarrier2 v{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER_2};
    v.srcStageMask = b.srcStages;
    v.srcAccessMask = b.srcAccess;
    v.dstStageMask = b.dstStages;
    v.dstAccessMask = b.dstAccess;
    v.oldLayout = b.oldLayout;
    v.newLayout = b.newLayout;
    v.srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    v.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    v.image = image.image;
    v.subresourceRange = {aspectOf(image.desc.format), 0, 1, 0, 1};
    return v;
}

VkBufferMemoryBarrier2 toVk(const BufferBarrier& b, const PhysicalBuffer& buffer) {
    VkBufferMemoryBarrier2 v{VK_STRUCTURE_TYPE_BUFFER_MEMORY_BARRIER_2};
    v.srcStageMask = b.srcStages;
    v.srcAccessMask = b.srcAccess;
    v.dstStageMask = b.dstStages;
    v.dstAccessMask = b.dstAccess;
    v.srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    v.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    v.buffer = buffer.buffer;
    v.offset = 0;
    v.size = VK_WHOLE_SIZE;
    return v;
}

// Releases the frame's transient resources however execute() is left (a pass may throw).
struct TransientRelease {
    Backend& backend;
    std::vector<PhysicalImage> images;
    std::vector<PhysicalBuffer> buffers;
    ~TransientRelease() {
        for (const PhysicalImage& i : images) backend.releaseTransientImage(i);
        for (const PhysicalBuffer& b : buffers) backend.releaseTransientBuffer(b);
    }
};

}  // namespace

void FrameGraph::execute(Backend& backend, VkCommandBuffer cmd, uint64_t frameNumber) {
    Impl& g = *impl_;
    if (g.executed) throw GraphError("execute() called twice on one frame graph (build a new one per frame)");
    if (!g.compiled) g.compile();
    g.executed = true;

    const size_t count = g.resources.size();
    g.images.assign(count, PhysicalImage{});
    g.buffers.assign(count, PhysicalBuffer{});
    TransientRelease transients{backend, {}, {}};
    for (uint32_t id = 0; id < count; ++id) {
        const Resource& r = g.resources[id];
        if (r.isImage) {
            switch (r.kind) {
                case ResourceKind::Transient:
                    if (!g.used[id]) break;
                    g.images[id] = backend.acquireTransientImage(r.imageDesc, g.imageUsage[id], r.name);
                    transients.images.push_back(g.images[id]);
                    break;
                case ResourceKind::Imported: g.images[id] = r.importedImage; break;
                case ResourceKind::Persistent:
                    if (!r.persistentImage->exists() || !(r.persistentImage->physical().desc == r.imageDesc))
                        throw GraphError("execute: persistent image '" + r.name +
                                         "' was released or recreated after use");
                    g.images[id] = r.persistentImage->physical();
                    break;
            }
        } else {
            switch (r.kind) {
                case ResourceKind::Transient:
                    if (!g.used[id]) break;
                    g.buffers[id] = backend.acquireTransientBuffer(r.bufferDesc, g.bufferUsage[id], r.name);
                    transients.buffers.push_back(g.buffers[id]);
                    break;
                case ResourceKind::Imported: g.buffers[id] = r.importedBuffer; break;
                case ResourceKind::Persistent:
                    if (r.persistentBuffer->physical().buffer == VK_NULL_HANDLE)
                        throw GraphError("execute: persistent buffer '" + r.name + "' was released after use");
                    g.buffers[id] = r.persistentBuffer->physical();
                    break;
            }
        }
    }

    std::vector<VkImageMemoryBarrier2> imageBarriers;
    std::vector<VkBufferMemoryBarrier2> bufferBarriers;
    auto emit = [&](const std::vector<ImageBarrier>& ib, const std::vector<BufferBarrier>& bb) {
        imageBarriers.clear();
        bufferBarriers.clear();
        for (const ImageBarrier& b : ib) imageBarriers.push_back(toVk(b, g.images[b.resource]));
        for (const BufferBarrier& b : bb) bufferBarriers.push_back(toVk(b, g.buffers[b.resource]));
        if (!imageBarriers.empty() || !bufferBarriers.empty())
            backend.pipelineBarrier(cmd, imageBarriers, bufferBarriers);
    };

    // Labels: frame > stage > pass. A stage group spans consecutive passes of one stage and closes
    // before the barriers of the next stage's first pass, so each group holds only its own work.
    backend.beginGroup(cmd, "tavs frame " + std::to_string(frameNumber));
    for (uint32_t slot = 0; slot < g.plan.passes.size(); ++slot) {
        const CompiledPass& cp = g.plan.passes[slot];
        const bool newStage = slot == 0 || g.plan.passes[slot - 1].stage != cp.stage;
        if (newStage && slot > 0) backend.endGroup(cmd);
        emit(cp.imageBarriers, cp.bufferBarriers);
        if (newStage) backend.beginStageGroup(cmd, cp.stage);
        backend.beginPass(cmd, slot, cp.name, cp.stage);
        PassContext ctx(*this, cmd, frameNumber, cp.pass);
        if (g.passes[cp.pass].exec) g.passes[cp.pass].exec(ctx);
        backend.endPass(cmd, slot);
    }
    if (!g.plan.passes.empty()) backend.endGroup(cmd);
    emit(g.plan.finalImageBarriers, g.plan.finalBufferBarriers);
    backend.endGroup(cmd);

    // Only sync state is written back; whether the contents are meaningful is the caller's call
    // (PersistentImage::setValid).
    for (uint32_t id = 0; id < count; ++id) {
        const Resource& r = g.resources[id];
        if (r.kind != ResourceKind::Persistent || !g.used[id]) continue;
        const ImageState s = g.endState[id].toExternal();
        if (r.persistentImage) {
            r.persistentImage->state() = s;
        } else {
            r.persistentBuffer->stages() = s.stages;
            r.persistentBuffer->access() = s.access;
        }
    }
}

// ---- PassContext ----

const PhysicalImage& PassContext::image(ImageHandle h) const {
    const FrameGraph::Impl& g = *graph_.impl_;
    const Pass& pass = g.passes[pass_];
    if (h.id >= g.resources.size() || !g.resources[h.id].isImage)
        throw GraphError("pass '" + pass.name + "': image() with an invalid handle");
    if (!pass.find(h.id))
        throw GraphError("pass '" + pass.name + "': image() of " + g.describe(h.id) +
                         ", which the pass did not declare");
    return g.images[h.id];
}

const PhysicalBuffer& PassContext::buffer(BufferHandle h) const {
    const FrameGraph::Impl& g = *graph_.impl_;
    const Pass& pass = g.passes[pass_];
    if (h.id >= g.resources.size() || g.resources[h.id].isImage)
        throw GraphError("pass '" + pass.name + "': buffer() with an invalid handle");
    if (!pass.find(h.id))
        throw GraphError("pass '" + pass.name + "': buffer() of " + g.describe(h.id) +
                         ", which the pass did not declare");
    return g.buffers[h.id];
}

}  // namespace tavs::graph
