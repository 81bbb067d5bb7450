#include "passes/kept_silhouettes.h"

#include <algorithm>

#include "passes/shadow_volume_pass.h"

namespace tavs::passes {

namespace {
constexpr VkBufferUsageFlags kUsage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_INDIRECT_BUFFER_BIT;
// A kept buffer: the record buffers' header layout, then volume records as theirs or pieces of two vec4
// (shaders/shadow_silhouettes.comp).
constexpr VkDeviceSize kPieceBytes = 32;
}  // namespace

KeptSilhouettes::KeptSilhouettes(graph::PersistentAllocator& alloc, const std::string& tag)
    : alloc_(alloc),
      volumes_("kept_silhouette_volumes" + tag, kUsage, false),
      pieces_("kept_silhouette_pieces" + tag, kUsage, false) {}

KeptSilhouettes::Use KeptSilhouettes::plan(const Key& key, uint32_t volumeCapacity, uint32_t pieceCapacity) {
    const bool again = last_ && *last_ == key;
    last_ = key;
    if (kept_ && *kept_ == key) return Use::Replay;
    if (!again) return Use::None;
    // Build: the contents are being replaced, valid only once this frame is recorded.
    kept_.reset();
    volumeCapacity_ = std::max(volumeCapacity, 1u);
    pieceCapacity_ = std::max(pieceCapacity, 1u);
    volumes_.ensure(alloc_, {kRecordHeaderBytes + VkDeviceSize(volumeCapacity_) * kVolumeRecordBytes});
    pieces_.ensure(alloc_, {kRecordHeaderBytes + VkDeviceSize(pieceCapacity_) * kPieceBytes});
    building_ = key;
    return Use::Build;
}

void KeptSilhouettes::commit() {
    if (building_ && recorded_) kept_ = std::move(building_);
    building_.reset();
    recorded_ = false;
}

void KeptSilhouettes::invalidate() {
    last_.reset();
    kept_.reset();
}

void KeptSilhouettes::release() {
    invalidate();
    volumes_.release();
    pieces_.release();
}

}  // namespace tavs::passes
