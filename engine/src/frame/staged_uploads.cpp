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

std::vector<BufferCopy> StagedUploads::copies() const {
    std::vector<BufferCopy> out;
    out.reserve(pending_.size());
    for (const auto& s : pending_) out.push_back({s.staging.handle(), s.dst, s.staging.size()});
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
