#include "graph/persistent.h"

namespace tavs::graph {

// ---- PersistentImage ----

PersistentImage::~PersistentImage() { release(); }

void PersistentImage::ensure(PersistentAllocator& alloc, const ImageDesc& desc) {
    if (exists() && alloc_ == &alloc && image_.desc == desc) return;
    release();
    image_ = alloc.createImage(desc, usage_, name_);
    if (image_.image == VK_NULL_HANDLE) throw GraphError("persistent image '" + name_ + "': allocator returned no image");
    alloc_ = &alloc;
    // The graph relies on desc/usage to derive aspects and check accesses; do not trust the allocator to fill them.
    image_.desc = desc;
    image_.usage |= usage_;
}

void PersistentImage::release() {
    if (alloc_ && exists()) alloc_->destroyImage(image_);
    image_ = PhysicalImage{};
    alloc_ = nullptr;
    state_ = ImageState{};
    valid_ = false;
}

// ---- PersistentBuffer ----

PersistentBuffer::~PersistentBuffer() { release(); }

void PersistentBuffer::ensure(PersistentAllocator& alloc, const BufferDesc& desc) {
    if (buffer_.buffer != VK_NULL_HANDLE && alloc_ == &alloc && buffer_.size == desc.size) return;
    release();
    buffer_ = alloc.createBuffer(desc, usage_, hostVisible_, name_);
    if (buffer_.buffer == VK_NULL_HANDLE)
        throw GraphError("persistent buffer '" + name_ + "': allocator returned no buffer");
    alloc_ = &alloc;
    buffer_.size = desc.size;
    buffer_.usage |= usage_;
}

void PersistentBuffer::release() {
    if (alloc_ && buffer_.buffer != VK_NULL_HANDLE) alloc_->destroyBuffer(buffer_);
    buffer_ = PhysicalBuffer{};
    alloc_ = nullptr;
    stages_ = VK_PIPELINE_STAGE_2_NONE;
    access_ = VK_ACCESS_2_NONE;
    valid_ = false;
}

// ---- HistoryImage ----

HistoryImage::HistoryImage(const std::string& name, VkImageUsageFlags usage)
    : images_{{name + ".0", usage}, {name + ".1", usage}} {}

void HistoryImage::ensure(PersistentAllocator& alloc, const ImageDesc& desc) {
    // PersistentImage::ensure invalidates a recreated image; a history is only as good as both halves.
    const bool recreate = !(images_[0].exists() && images_[0].physical().desc == desc && images_[1].exists() &&
                            images_[1].physical().desc == desc);
    images_[0].ensure(alloc, desc);
    images_[1].ensure(alloc, desc);
    if (recreate) reset();
}

bool HistoryImage::hasHistory() const { return images_[1 - current_].valid(); }
PersistentImage& HistoryImage::previous() { return images_[1 - current_]; }
PersistentImage& HistoryImage::current() { return images_[current_]; }

void HistoryImage::commit() {
    images_[current_].setValid(true);
    current_ = 1 - current_;
    // The new write target holds two-frame-old data; it becomes valid again when it is committed.
    images_[current_].setValid(false);
}

void HistoryImage::reset() {
    images_[0].setValid(false);
    images_[1].setValid(false);
}

void HistoryImage::release() {
    images_[0].release();
    images_[1].release();
}

}  // namespace tavs::graph
