// Uploads into device-local buffers and images through host-visible staging buffers, recorded by the next frame
// (passes/upload_pass.h) so the owned-device tools and a host engine, which owns the queue, take the
// same path: on a discrete GPU the meshes the passes read every frame then live in video memory.
// A staging buffer lives until the frame that copied from it can no longer be in flight.
#pragma once
#include <algorithm>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "vk/resources.h"

namespace tavs::frame {

struct BufferCopy {
    VkBuffer src = VK_NULL_HANDLE;
    VkBuffer dst = VK_NULL_HANDLE;
    VkDeviceSize size = 0;
};

// A staged image upload: every mip level's texels, packed one after another in `src`.
struct ImageCopy {
    VkBuffer src = VK_NULL_HANDLE;
    VkImage dst = VK_NULL_HANDLE;
    uint32_t mipLevels = 1;
    std::vector<VkBufferImageCopy> regions;  // one per level
};

// What one frame's upload pass records.
struct UploadBatch {
    std::vector<BufferCopy> buffers;
    std::vector<ImageCopy> images;  // left SHADER_READ_ONLY_OPTIMAL for fragment and vertex shaders
};

class StagedUploads {
public:
    explicit StagedUploads(vk::ResourceAllocator& alloc) : alloc_(alloc) {}
    // A device-local buffer of `usage` that will hold `data` once the next frame's upload pass ran.
    vk::Buffer upload(const void* data, VkDeviceSize size, VkBufferUsageFlags usage, const std::string& name);
    // `data` (all mip levels, `regions` saying where each one is) into the colour image `dst`, which is
    // in UNDEFINED layout until the next frame's upload pass.
    void uploadImage(const void* data, VkDeviceSize size, VkImage dst, uint32_t mipLevels,
                     std::vector<VkBufferImageCopy> regions, const std::string& name);
    bool pending() const { return !pending_.empty(); }
    size_t pendingCount() const { return pending_.size(); }
    // Drops the pending copies after the first `count` (their destinations failed to be made).
    void dropPending(size_t count) { pending_.resize(std::min(count, pending_.size())); }
    // The copies the next frame records. They stay pending until recorded() says a frame recorded them,
    // so a frame that fails while it is recorded leaves them to the next one.
    UploadBatch copies() const;
    // Frame `frameNumber` recorded the pending copies: their staging buffers stay alive until retire()
    // learns that frame is done.
    void recorded(uint64_t frameNumber);
    // Frame `frameNumber` is about to be recorded, so (frames-in-flight discipline) every frame up to
    // frameNumber - framesInFlight has finished: their staging buffers are freed.
    void retire(uint64_t frameNumber, uint32_t framesInFlight);
    size_t stagingBuffers() const { return pending_.size() + inFlight_.size(); }

private:
    struct Staged {
        vk::Buffer staging;
        VkBuffer dst = VK_NULL_HANDLE;
        VkImage image = VK_NULL_HANDLE;  // an image upload instead of a buffer copy
        uint32_t mipLevels = 1;
        std::vector<VkBufferImageCopy> regions;
        uint64_t frame = 0;  // the frame that copies it (in flight)
    };
    vk::ResourceAllocator& alloc_;
    std::vector<Staged> pending_;
    std::vector<Staged> inFlight_;
};

}  // namespace tavs::frame
