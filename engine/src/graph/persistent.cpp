#include "graph/persistent.h"

namespace tavs::graph {

// ---- PersistentImage ----

PersistentImage::~PersistentImage() { release(); }

void PersistentImage::ensure(PersistentAllocator& alloc, const ImageDesc& desc) {
    if (exists() && alloc_ == &alloc && image_.desc == desc) return;
    release();
    image_ = alloc.createImage(desc, usage_, name_);
    if (image_.image == VK_NULL_HANDLE)
        throw GraphError("persistent image '" + name_ + "': allocator returned no image");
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

}  // namespace tavs::graph
