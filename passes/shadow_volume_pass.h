// Shadow volumes (Wyman & Ramsey 2008, hybrid ray marching): the casters' silhouettes, extruded from the
// light, rasterised from the camera. Per pixel: the nearest and farthest crossing in front of the visible
// surface and the count of volumes entered minus left (shaders/shadow_volume.*). The bounds are widened by
// the slabs around the silhouette quads, so that every point outside [front, back] is lit in the
// shadow-map comparison too, not only geometrically (shaders/shadow_volume_slab.*). A compute pass
// (`shadow_silhouettes`, shaders/shadow_silhouettes.comp) extracts both, the volumes' polygons and the
// slabs, into buffers of records, and the volume pass (`shadow_volumes`) draws each buffer in one indirect
// draw.
#pragma once
#include <vector>

#include "graph/frame_graph.h"
#include "passes/pass_frame.h"

namespace tavs::passes {

struct ShadowVolumeOutputs {
    graph::ImageHandle bounds;  // RG32F: (-front, back)
    graph::ImageHandle count;   // R32F: entries - exits before t_hit
};

// Slab pieces per long edge: gpu::kSlabPieceTexels, gpu::kSlabPiecesPerEdge (shared_types.h).
// The buffers hold at most this many records: slabs 240 bytes each (30 MiB), volume polygons 96 bytes each
// (24 MiB). A frame with more than that marks every pixel's whole ray instead: exact, only slower
// (shaders/common/silhouette_records.glsl).
constexpr uint32_t kMaxSlabRecords = 1u << 17;
constexpr uint32_t kMaxVolumeRecords = 1u << 18;
constexpr uint32_t kSlabRecordBytes = 240;
constexpr uint32_t kVolumeRecordBytes = 96;
constexpr uint32_t kRecordHeaderBytes = 32;
constexpr uint32_t kEdgeRecordBytes = 32;  // a silhouette edge between extraction and its quad and slabs

constexpr VkFormat kVolumeBoundsFormat = VK_FORMAT_R32G32_SFLOAT;
constexpr VkFormat kVolumeCountFormat = VK_FORMAT_R32_SFLOAT;

class ShadowVolumePass {
public:
    // stencilFormat: the motion mask's format (the masked variant tests it); depthFormat: the camera depth
    // image's (the unmasked variant can test it). slabCapacity: records the slab buffer holds at most (at
    // least 1: the overflow's); the volume buffer holds twice as many.
    ShadowVolumePass(const vk::Context& ctx, VkFormat stencilFormat, VkFormat depthFormat,
                     uint32_t slabCapacity = kMaxSlabRecords);
    // casters: indices into frame.scene->items() whose volumes can reach the view. `shadowMap` and its
    // min/max `pyramid` place where the slabs start (passes/shadow_minmax_pass.h). With a valid `mask`
    // (a temporal frame's motion mask, as the masked scatter pass tests it) only the masked pixels are
    // rasterised; the bounds and count of the others are left cleared, and nothing reads them.
    // `cameraDepth`: the camera's depth image where tavs drew every caster's surface into it (the tool
    // path; invalid on the host path, whose depth may lack shadow-only casters). Then casters the camera's
    // near plane cannot cut get no near caps, and without a mask the polygons are depth-tested
    // (LESS_OR_EQUAL, read-only) against it, so nothing behind the visible surface is shaded; a masked
    // frame tests the mask's depth aspect instead (the camera's on the masked surface path, else cleared to
    // the far plane). A crossing behind the surface adds nothing to the bounds or the count, and one the
    // test drops by rounding lies within depth precision of the surface, closer to it than any cell
    // midpoint (docs/scattering.md).
    ShadowVolumeOutputs add(graph::FrameGraph& graph, const PassFrame& frame, graph::ImageHandle distance,
                            const std::vector<uint32_t>& casters, graph::ImageHandle shadowMap,
                            graph::ImageHandle pyramid, graph::ImageHandle mask = {},
                            graph::ImageHandle cameraDepth = {}) const;

private:
    struct Silhouettes {
        graph::BufferHandle volumes, slabs;
    };
    // The `shadow_silhouettes` pass: the casters' volume polygons and slabs into the buffers the volume
    // pass draws indirectly.
    // surfacesInDepth: every caster's surface is in the camera's depth (caps only where the near plane cuts).
    Silhouettes addSilhouettes(graph::FrameGraph& graph, const PassFrame& frame, const std::vector<uint32_t>& casters,
                               graph::ImageHandle shadowMap, graph::ImageHandle pyramid, bool surfacesInDepth) const;

    const vk::Context* ctx_;
    VkFormat stencilFormat_;
    uint32_t slabCapacity_;
    vk::Pipeline pipeline_;
    vk::Pipeline maskedPipeline_;
    vk::Pipeline slabPipeline_, maskedSlabPipeline_;
    vk::Pipeline depthPipeline_, depthSlabPipeline_;  // unmasked, tested against the camera's depth
    // The silhouette pipelines, one per specialization (shadow_silhouettes.comp): indexed by SilhouetteJob.
    enum class SilhouetteJob : uint32_t {
        Reset,
        ResetKeep,
        Extract,
        ExtractKeep,
        Edges,
        ReplayVolumes,
        ReplayPieces,
        Count
    };
    const vk::Pipeline& silhouettePipeline(SilhouetteJob job) const { return silhouettePipelines_[uint32_t(job)]; }
    // Every job's pipeline, built by the first frame that extracts: a renderer that never bounds a march
    // (the full method) never compiles them.
    void ensureSilhouettePipelines() const;
    vk::ComputePipelineDesc extractDesc_;
    mutable vk::Pipeline silhouettePipelines_[uint32_t(SilhouetteJob::Count)];
};

}  // namespace tavs::passes
