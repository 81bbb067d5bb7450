// The stages of a tavs frame. Every frame-graph pass declares one (as its graph::StageId), so that the
// GPU timings can be summed per stage; the graph itself only carries the id. Ids are the enum values,
// in the order a frame runs them.
#pragma once
#include <cstdint>
#include <optional>
#include <string_view>

namespace tavs {

enum class FrameStage : uint8_t {
    Upload,    // mesh uploads
    Shadow,    // shadow map
    Surface,   // surface pass, depth to distance
    Volumes,   // shadow volumes
    Mask,      // motion mask, mask view
    March,     // scatter passes
    Combine,   // combine, clear and publish of the outputs
    Readback,  // AOV readbacks
    Count
};

inline constexpr uint8_t kFrameStageCount = static_cast<uint8_t>(FrameStage::Count);

constexpr uint8_t stageId(FrameStage s) { return static_cast<uint8_t>(s); }

constexpr std::string_view frameStageName(FrameStage s) {
    switch (s) {
        case FrameStage::Upload: return "upload";
        case FrameStage::Shadow: return "shadow";
        case FrameStage::Surface: return "surface";
        case FrameStage::Volumes: return "volumes";
        case FrameStage::Mask: return "mask";
        case FrameStage::March: return "march";
        case FrameStage::Combine: return "combine";
        case FrameStage::Readback: return "readback";
        case FrameStage::Count: break;
    }
    return "?";
}

// The stage behind a timing's id; nullopt for an id that names none (e.g. an unstaged pass).
constexpr std::optional<FrameStage> frameStageFromId(uint8_t id) {
    if (id >= kFrameStageCount) return std::nullopt;
    return static_cast<FrameStage>(id);
}

}  // namespace tavs
