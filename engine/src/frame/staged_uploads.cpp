#include "frame/staged_uploads.h"

#include <algorithm>

namespace tavs::frame {

vk::Buffer StagedUploads::upload(const void* data, VkDeviceSize size, VkBufferUsageFlags usage,
                                 const std::string& name) {
    vk::Buffer dst(alloc_, size, usage | VK_BUFFER_USAGE_TRANSFER_DST_BIT, false, name);
    Staged s;
    s.staging = vk::Buffer(alloc_, size, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, true, name + ".staging");
    s.staging.upload(data, size);
    s.dst = dst.handle();
    pending_.push_back(std::move(s));
    return dst;
}

void StagedUploads::uploadImage(const void* data, VkDeviceSize size, VkImage dst, uint32_t mipLevels,
                                std::vector<VkBufferImageCopy> regions, const std::string& name) {
    Staged s;
    s.staging = vk::Buffer(alloc_, size, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, true, name + ".staging");
    s.staging.upload(data, size);
    s.image = dst;
    s.mipLevels = mipLevels;
    s.regions = std::move(regions);
    pending_.push_back(std::move(s));
}

UploadBatch StagedUploads::copies() const {
    UploadBatch out;
    for (const auto& s : pending_) {
        if (s.image)
            out.images.push_back({s.staging.handle(), s.image, s.mipLevels, s.regions});
        else
            out.buffers.push_back({s.staging.handle(), s.dst, s.staging.size()});
    }
    return out;
}

void StagedUploads::recorded(uint64_t frameNumber) {
    for (auto& s : pending_) {
        s.frame = frameNumber;
        inFlight_.push_back(std::move(s));
    }
    pending_.clear();
}

void StagedUploads::retire(uint64_t frameNumber, uint32_t framesInFlight) {
    std::erase_if(inFlight_, [&](const Staged& s) { return s.frame + framesInFlight <= frameNumber; });
}

}  // namespace tavs::frame
