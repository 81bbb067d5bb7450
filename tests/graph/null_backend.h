// A backend without a device: hands out fake, unique, non-null handles and records every call so the
// frame graph's behaviour can be asserted on. Also a PersistentAllocator.
#pragma once
#include <algorithm>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "graph/backend.h"
#include "graph/persistent.h"

namespace tavs::graph::test {

template <class T>
T fakeHandle(uint64_t n) {
    return reinterpret_cast<T>(static_cast<uintptr_t>(n));
}

class NullBackend : public Backend, public PersistentAllocator {
public:
    struct Call {
        enum Kind { Barrier, BeginPass, EndPass } kind;
        uint32_t slot = 0;
        std::string name;                           // BeginPass
        StageId stage = kNoStage;                   // BeginPass
        std::vector<VkImageMemoryBarrier2> images;  // Barrier
        std::vector<VkBufferMemoryBarrier2> buffers;
    };
    struct Acquire {
        std::string name;
        bool image;
        ImageDesc imageDesc;
        BufferDesc bufferDesc;
        uint64_t usage;
    };

    std::vector<Call> calls;
    // The label nesting execute() asks for: "+name" opens a group or a pass, "-" closes the innermost.
    std::vector<std::string> labels;
    std::vector<Acquire> acquired;
    std::vector<VkImage> liveTransientImages;
    std::vector<VkBuffer> liveTransientBuffers;
    int imagesCreated = 0, imagesDestroyed = 0, buffersCreated = 0, buffersDestroyed = 0;
    std::vector<std::string> createdNames;

    ~NullBackend() override {
        EXPECT_TRUE(liveTransientImages.empty()) << "transient images not released";
        EXPECT_TRUE(liveTransientBuffers.empty()) << "transient buffers not released";
        EXPECT_EQ(imagesCreated, imagesDestroyed) << "persistent images leaked";
        EXPECT_EQ(buffersCreated, buffersDestroyed) << "persistent buffers leaked";
    }

    // ---- Backend ----
    PhysicalImage acquireTransientImage(const ImageDesc& desc, VkImageUsageFlags usage,
                                        const std::string& name) override {
        PhysicalImage p = makeImage(desc, usage);
        liveTransientImages.push_back(p.image);
        acquired.push_back({name, true, desc, {}, usage});
        return p;
    }
    void releaseTransientImage(const PhysicalImage& image) override {
        auto it = std::find(liveTransientImages.begin(), liveTransientImages.end(), image.image);
        ASSERT_NE(it, liveTransientImages.end()) << "release of an image that was not acquired";
        liveTransientImages.erase(it);
    }
    PhysicalBuffer acquireTransientBuffer(const BufferDesc& desc, VkBufferUsageFlags usage,
                                          const std::string& name) override {
        PhysicalBuffer p = makeBuffer(desc, usage);
        liveTransientBuffers.push_back(p.buffer);
        acquired.push_back({name, false, {}, desc, usage});
        return p;
    }
    void releaseTransientBuffer(const PhysicalBuffer& buffer) override {
        auto it = std::find(liveTransientBuffers.begin(), liveTransientBuffers.end(), buffer.buffer);
        ASSERT_NE(it, liveTransientBuffers.end()) << "release of a buffer that was not acquired";
        liveTransientBuffers.erase(it);
    }
    void pipelineBarrier(VkCommandBuffer, std::span<const VkImageMemoryBarrier2> images,
                         std::span<const VkBufferMemoryBarrier2> buffers) override {
        EXPECT_FALSE(images.empty() && buffers.empty()) << "empty pipelineBarrier";
        Call c{Call::Barrier};
        c.images.assign(images.begin(), images.end());
        c.buffers.assign(buffers.begin(), buffers.end());
        calls.push_back(std::move(c));
    }
    void beginPass(VkCommandBuffer, uint32_t slot, const std::string& name, StageId stage) override {
        Call c{Call::BeginPass};
        c.slot = slot;
        c.name = name;
        c.stage = stage;
        calls.push_back(std::move(c));
        labels.push_back("+" + name);
    }
    void endPass(VkCommandBuffer, uint32_t slot) override {
        Call c{Call::EndPass};
        c.slot = slot;
        calls.push_back(std::move(c));
        labels.push_back("-");
    }
    void beginGroup(VkCommandBuffer, const std::string& name) override { labels.push_back("+" + name); }
    void beginStageGroup(VkCommandBuffer, StageId stage) override {
        labels.push_back("+stage " + std::to_string(stage));
    }
    void endGroup(VkCommandBuffer) override { labels.push_back("-"); }

    // ---- PersistentAllocator ----
    PhysicalImage createImage(const ImageDesc& desc, VkImageUsageFlags usage, const std::string& name) override {
        ++imagesCreated;
        createdNames.push_back(name);
        return makeImage(desc, usage);
    }
    void destroyImage(PhysicalImage& image) override {
        EXPECT_NE(image.image, VK_NULL_HANDLE);
        ++imagesDestroyed;
        image = {};
    }
    PhysicalBuffer createBuffer(const BufferDesc& desc, VkBufferUsageFlags usage, bool,
                                const std::string& name) override {
        ++buffersCreated;
        createdNames.push_back(name);
        return makeBuffer(desc, usage);
    }
    void destroyBuffer(PhysicalBuffer& buffer) override {
        EXPECT_NE(buffer.buffer, VK_NULL_HANDLE);
        ++buffersDestroyed;
        buffer = {};
    }

    // ---- helpers for assertions ----
    std::vector<std::string> passNames() const {
        std::vector<std::string> names;
        for (const Call& c : calls)
            if (c.kind == Call::BeginPass) names.push_back(c.name);
        return names;
    }
    std::vector<const Call*> barriers() const {
        std::vector<const Call*> out;
        for (const Call& c : calls)
            if (c.kind == Call::Barrier) out.push_back(&c);
        return out;
    }
    PhysicalImage makeImage(const ImageDesc& desc, VkImageUsageFlags usage = 0) {
        PhysicalImage p;
        p.image = fakeHandle<VkImage>(++next_);
        p.view = fakeHandle<VkImageView>(++next_);
        p.desc = desc;
        p.usage = usage;
        return p;
    }
    PhysicalBuffer makeBuffer(const BufferDesc& desc, VkBufferUsageFlags usage = 0) {
        PhysicalBuffer p;
        p.buffer = fakeHandle<VkBuffer>(++next_);
        p.size = desc.size;
        p.usage = usage;
        return p;
    }

private:
    uint64_t next_ = 0x1000;
};

}  // namespace tavs::graph::test
