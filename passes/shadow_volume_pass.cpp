#include "passes/shadow_volume_pass.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "frame/casters.h"
#include "passes/bounds_proxy.h"
#include "passes/caster_slab.h"
#include "passes/kept_silhouettes.h"
#include "shaders/embedded.h"
#include "vk/check.h"

namespace tavs::passes {
namespace {

void requireBlendable(const vk::Context& ctx, VkFormat f, const char* what) {
    VkFormatProperties fp{};
    ctx.fn().vkGetPhysicalDeviceFormatProperties(ctx.physicalDevice(), f, &fp);
    if (!(fp.optimalTilingFeatures & VK_FORMAT_FEATURE_COLOR_ATTACHMENT_BLEND_BIT))
        throwUnsupported(std::string("the device cannot blend ") + what + ", needed by the shadow-volume pass");
}

}  // namespace

ShadowVolumePass::ShadowVolumePass(const vk::Context& ctx, VkFormat stencilFormat, VkFormat depthFormat,
                                   uint32_t slabCapacity)
    : ctx_(&ctx), stencilFormat_(stencilFormat), slabCapacity_(std::max(slabCapacity, 1u)) {
    requireBlendable(ctx, kVolumeBoundsFormat, "R32G32_SFLOAT");
    requireBlendable(ctx, kVolumeCountFormat, "R32_SFLOAT");
    vk::GraphicsPipelineDesc d;
    d.name = "shadow_volumes";
    d.vert = shaders::shadow_volume_vert();
    d.frag = shaders::shadow_volume_frag();
    d.cull = VK_CULL_MODE_NONE;
    d.depthClamp = true;  // no near/far clipping: a quad between the camera and the near plane still counts
    d.colorFormats = {kVolumeBoundsFormat, kVolumeCountFormat};
    VkPipelineColorBlendAttachmentState maxBlend{};
    maxBlend.blendEnable = VK_TRUE;
    maxBlend.srcColorBlendFactor = maxBlend.dstColorBlendFactor = VK_BLEND_FACTOR_ONE;
    maxBlend.colorBlendOp = VK_BLEND_OP_MAX;
    maxBlend.srcAlphaBlendFactor = maxBlend.dstAlphaBlendFactor = VK_BLEND_FACTOR_ONE;
    maxBlend.alphaBlendOp = VK_BLEND_OP_MAX;
    maxBlend.colorWriteMask = VK_COLOR_COMPONENT_R_BIT | VK_COLOR_COMPONENT_G_BIT;
    VkPipelineColorBlendAttachmentState addBlend = maxBlend;
    addBlend.colorBlendOp = VK_BLEND_OP_ADD;
    addBlend.alphaBlendOp = VK_BLEND_OP_ADD;
    addBlend.colorWriteMask = VK_COLOR_COMPONENT_R_BIT;
    d.blend = {maxBlend, addBlend};
    // Both draws read their records from the extraction's buffers: no vertex input, no push constants.
    d.bindings = {{gpu::kBindingFrame, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER,
                   VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT},
                  {gpu::kBindingSceneDepth, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_FRAGMENT_BIT},
                  {gpu::kBindingVolumeRecords, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_VERTEX_BIT}};
    pipeline_ = vk::Pipeline(ctx, d);
    // The slabs that widen the bounds: same attachments and blending (they add 0 to the count).
    vk::GraphicsPipelineDesc slab = d;
    slab.name = "shadow_volume_slabs";
    slab.vert = shaders::shadow_volume_slab_vert();
    slab.frag = shaders::shadow_volume_slab_frag();
    slab.bindings[2] = {gpu::kBindingSlabs, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_VERTEX_BIT};
    slabPipeline_ = vk::Pipeline(ctx, slab);
    // Depth-tested variants (read-only): the shaders declare early_fragment_tests, so a polygon's fragments
    // behind the visible surface never run them.
    auto depthTested = [](vk::GraphicsPipelineDesc p, VkFormat format, const char* suffix) {
        p.name += suffix;
        p.depthFormat = format;
        p.depthTest = true;
        p.depthCompare = VK_COMPARE_OP_LESS_OR_EQUAL;
        return p;
    };
    if (graph::aspectOf(depthFormat) & VK_IMAGE_ASPECT_DEPTH_BIT) {
        depthPipeline_ = vk::Pipeline(ctx, depthTested(d, depthFormat, "_depth"));
        depthSlabPipeline_ = vk::Pipeline(ctx, depthTested(slab, depthFormat, "_depth"));
    }
    // Masked variants: stencil EQUAL 1, no writes, early (the shaders' early_fragment_tests), so the
    // fragments of unmasked pixels never run them; depth-tested too where the mask has a depth aspect.
    for (vk::GraphicsPipelineDesc* m : {&d, &slab}) {
        if (graph::aspectOf(stencilFormat) & VK_IMAGE_ASPECT_DEPTH_BIT) *m = depthTested(*m, stencilFormat, "");
        m->name += "_masked";
        m->stencilTest = true;
        m->stencilFront = m->stencilBack = stencilLightTest();  // this light's bit of the mask
        m->dynamicStencilMasks = true;
        m->stencilFormat = stencilFormat;
    }
    maskedPipeline_ = vk::Pipeline(ctx, d);
    maskedSlabPipeline_ = vk::Pipeline(ctx, slab);
    vk::ComputePipelineDesc& extract = extractDesc_;
    extract.name = "shadow_silhouettes";
    extract.comp = shaders::shadow_silhouettes_comp();
    extract.bindings = {
        {gpu::kBindingFrame, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, VK_SHADER_STAGE_COMPUTE_BIT},
        {gpu::kBindingShadowMap, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_COMPUTE_BIT},
        {gpu::kBindingPyramid, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_COMPUTE_BIT},
        {gpu::kBindingMeshVertices, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_COMPUTE_BIT},
        {gpu::kBindingMeshAdjacency, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_COMPUTE_BIT},
        {gpu::kBindingSlabs, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_COMPUTE_BIT},
        {gpu::kBindingVolumeRecords, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_COMPUTE_BIT},
        {gpu::kBindingKeptVolumes, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_COMPUTE_BIT},
        {gpu::kBindingKeptPieces, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_COMPUTE_BIT},
        {gpu::kBindingSilhouetteEdges, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_COMPUTE_BIT}};
    extract.pushConstantSize = sizeof(gpu::SilhouettePush);
}

void ShadowVolumePass::ensureSilhouettePipelines() const {
    if (silhouettePipelines_[0].handle()) return;
    const struct {
        SilhouetteJob job;
        uint32_t mode;
        bool keep;
        const char* suffix;
    } jobs[] = {{SilhouetteJob::Reset, gpu::kSilhouetteReset, false, "_reset"},
                {SilhouetteJob::ResetKeep, gpu::kSilhouetteReset, true, "_reset_keep"},
                {SilhouetteJob::Extract, gpu::kSilhouetteExtract, false, ""},
                {SilhouetteJob::ExtractKeep, gpu::kSilhouetteExtract, true, "_keep"},
                {SilhouetteJob::Edges, gpu::kSilhouetteEdges, false, "_edges"},
                {SilhouetteJob::ReplayVolumes, gpu::kSilhouetteReplayVolumes, false, "_replay_volumes"},
                {SilhouetteJob::ReplayPieces, gpu::kSilhouetteReplayPieces, false, "_replay_pieces"}};
    // Reset last: it is what says the others are built.
    for (size_t k = std::size(jobs); k-- > 0;) {
        vk::ComputePipelineDesc jobDesc = extractDesc_;
        jobDesc.name += jobs[k].suffix;
        jobDesc.constants = {jobs[k].mode, jobs[k].keep ? 1u : 0u};
        silhouettePipelines_[uint32_t(jobs[k].job)] = vk::Pipeline(*ctx_, jobDesc);
    }
}

namespace {

// Per caster, once: where its slabs start, how many pieces each of its edges may be cut into, and whether
// its volume needs its near caps.
struct CasterSlabs {
    const frame::GpuMesh* mesh = nullptr;  // the triangles extracted: the caster's, or its bounds proxy's
    std::optional<float> capDepth;         // with its proxy: the depth the proxy is flattened to
    float start = 0.0f;
    uint32_t pieces = 1;
    uint32_t triangles = 0;
    bool caps = true;
};

// The farthest point of the camera's near plane from the eye (every ray starts within that distance).
float nearPlaneReach(const frame::CameraState& camera) {
    const glm::mat4 inv = glm::inverse(camera.proj);
    float reach = 0.0f;
    for (float x : {-1.0f, 1.0f})
        for (float y : {-1.0f, 1.0f}) {
            const glm::vec4 p = inv * glm::vec4(x, y, 0.0f, 1.0f);
            reach = std::max(reach, glm::length(glm::vec3(p) / p.w));
        }
    return std::isfinite(reach) ? reach : std::numeric_limits<float>::infinity();
}

// A near cap is crossed in front of the visible surface only where the caster's own surface is missing
// from the depth buffer: cut by the camera's near plane, the camera inside it, or an alpha-masked
// caster's holes (shaders/shadow_volume.frag drops a cap at the surface it lies on). Where tavs drew every
// caster into that depth (the tool path), a caster whose bounds stay farther from the eye than any point
// of the near plane has every visible point of its surface there (the surface pass culls no face), so
// its caps never count: they are not extracted. A host's depth may lack a caster (shadow-only objects):
// there every caster keeps its caps.
// nearReach: nearPlaneReach of the frame's camera.
bool needsCaps(const PassFrame& frame, const frame::GpuMesh& mesh, const glm::mat4& model, float nearReach) {
    if (!frame.camera || mesh.masked()) return true;
    const auto [mn, mx] = frame::transformedBox(model, mesh.boundsMin, mesh.boundsMax);
    const glm::vec3 eye = frame.camera->position;
    const float gap = glm::length(glm::max(glm::max(mn - eye, eye - mx), glm::vec3(0.0f)));
    return !(gap > 1.01f * nearReach + 1e-4f * glm::length(mx - mn));
}

// nearReach: the camera's nearPlaneReach where every caster's surface is in its depth, else unused (every
// caster keeps its caps).
// cameraReach: nearPlaneReach of the frame's camera (bounds proxies).
CasterSlabs casterSlabs(const PassFrame& frame, uint32_t itemIndex, bool surfacesInDepth, float nearReach,
                        float cameraReach) {
    const auto& item = frame.scene->items()[itemIndex];
    const glm::mat4& m = (*frame.world)[item.node];
    const frame::LightState& light = *frame.light;
    CasterSlabs c;
    c.mesh = &frame.scene->meshes()[item.mesh];
    if (item.moving && frame.boundsProxies) c.capDepth = proxyCapDepth(light, *c.mesh, m, frame.camera, cameraReach);
    // A flattened proxy's caps lie in front of the mesh, where no surface of the depth buffer ends a ray.
    if (c.capDepth) c.mesh = c.mesh->maskProxy.get();
    const auto& mesh = *c.mesh;
    c.start = slabStart(light, m, mesh.boundsMin, mesh.boundsMax);
    c.caps = c.capDepth || !surfacesInDepth || needsCaps(frame, mesh, m, nearReach);
    c.triangles = mesh.adjacencyCount / 6;
    const float scale =
        std::max({glm::length(glm::vec3(m[0])), glm::length(glm::vec3(m[1])), glm::length(glm::vec3(m[2]))});
    const float texel = light.type == scene::LightType::Directional
                            ? light.shadowTexel
                            : light.shadowTexel * std::max(c.start, 0.5f * light.znear);
    // A point light's slabs are one piece each: its faces have no one depth plane.
    if (light.type != scene::LightType::Point && mesh.longestEdge * scale > gpu::kSlabPieceTexels * texel)
        c.pieces = gpu::kSlabPiecesPerEdge;
    return c;
}

}  // namespace

ShadowVolumePass::Silhouettes ShadowVolumePass::addSilhouettes(graph::FrameGraph& graph, const PassFrame& frame,
                                                               const std::vector<uint32_t>& casters,
                                                               graph::ImageHandle shadowMap, graph::ImageHandle pyramid,
                                                               bool surfacesInDepth) const {
    struct Data {
        Silhouettes out;
        graph::ImageHandle shadowMap, pyramid;
        graph::BufferHandle keptVolumes, keptPieces, edges;
    };
    // Built the first time a frame extracts (here, while the graph is built, so a failure comes before recording).
    ensureSilhouettePipelines();
    std::vector<CasterSlabs> info;
    uint64_t slabBound = 1;  // slot 0 is the overflow's
    uint64_t volumeBound = 0, edgeBound = 0;
    uint64_t staticVolumes = 0, staticPieces = 0, staticEdges = 0;  // the static casters' share of the bounds
    KeptSilhouettes::Key key;
    key.light = *frame.light;
    const float cameraReach = frame.camera ? nearPlaneReach(*frame.camera) : 0.0f;
    const float nearReach = surfacesInDepth ? cameraReach : 0.0f;
    for (uint32_t c : casters) {
        info.push_back(casterSlabs(frame, c, surfacesInDepth, nearReach, cameraReach));
        const CasterSlabs& ci = info.back();
        // A closed mesh's edge (1.5 per triangle) gets its quad and slabs from one of its two triangles, an
        // open mesh's from up to both; every processed triangle is a cap.
        const auto& item = frame.scene->items()[c];
        const bool closed = ci.mesh->closed;
        const uint64_t edges = (uint64_t(ci.triangles) * (closed ? 3u : 6u) + 1u) / 2u;
        slabBound += edges * ci.pieces;
        edgeBound += edges;
        volumeBound += edges + (ci.caps ? ci.triangles : 0u);
        if (!item.moving && ci.triangles) {
            staticPieces += edges * ci.pieces;
            staticEdges += edges;
            staticVolumes += edges + (ci.caps ? ci.triangles : 0u);
            key.casters.push_back({c, (*frame.world)[item.node], ci.triangles, ci.pieces, ci.start, ci.caps});
        }
    }
    const uint32_t slabCapacity = uint32_t(std::min<uint64_t>(slabBound, slabCapacity_));
    // The volume buffer holds kMaxVolumeRecords / kMaxSlabRecords times as many records as the slab buffer.
    const uint64_t volumeLimit = uint64_t(slabCapacity_) * kMaxVolumeRecords / kMaxSlabRecords;
    const uint32_t volumeCapacity = uint32_t(std::max<uint64_t>(std::min(volumeBound, volumeLimit), 1));
    // The kept buffers hold what the static casters put into the record buffers, at most as much as those.
    KeptSilhouettes* kept = key.casters.empty() ? nullptr : frame.keptSilhouettes;
    const KeptSilhouettes::Use use = kept ? kept->plan(key, uint32_t(std::min<uint64_t>(staticVolumes, volumeCapacity)),
                                                       uint32_t(std::min<uint64_t>(staticPieces, slabCapacity)))
                                          : KeptSilhouettes::Use::None;
    // The edges of the casters extracted this frame (a replay brings its own pieces); every edge is one volume
    // polygon, so no more than those fit either.
    const uint64_t extractedEdges = use == KeptSilhouettes::Use::Replay ? edgeBound - staticEdges : edgeBound;
    const uint32_t edgeCapacity = uint32_t(std::max<uint64_t>(std::min<uint64_t>(extractedEdges, volumeCapacity), 1));
    const auto& data = graph.addPass<Data>(
        frame.passName(use == KeptSilhouettes::Use::Replay ? "shadow_silhouettes_kept" : "shadow_silhouettes"),
        [&](graph::PassBuilder& b, Data& d) {
            b.stage(stageId(FrameStage::Volumes));
            // Reset first: the extraction dispatches read and write after a barrier.
            d.out.volumes =
                b.write(b.createBuffer(frame.passName("shadow_volume_records"),
                                       {kRecordHeaderBytes + VkDeviceSize(volumeCapacity) * kVolumeRecordBytes}),
                        graph::Access::ComputeStorageWrite);
            d.out.slabs = b.write(b.createBuffer(frame.passName("shadow_slab_records"),
                                                 {kRecordHeaderBytes + VkDeviceSize(slabCapacity) * kSlabRecordBytes}),
                                  graph::Access::ComputeStorageWrite);
            d.edges = b.write(b.createBuffer(frame.passName("shadow_silhouette_edges"),
                                             {kRecordHeaderBytes + VkDeviceSize(edgeCapacity) * kEdgeRecordBytes}),
                              graph::Access::IndirectDispatchStorageWrite);
            d.shadowMap = b.read(shadowMap, graph::Access::ComputeSampled);
            d.pyramid = b.read(pyramid, graph::Access::ComputeSampled);
            if (use == KeptSilhouettes::Use::Build) {
                d.keptVolumes = b.write(graph.usePersistent(kept->volumes()), graph::Access::ComputeStorageWrite);
                d.keptPieces = b.write(graph.usePersistent(kept->pieces()), graph::Access::ComputeStorageWrite);
            } else if (use == KeptSilhouettes::Use::Replay) {
                d.keptVolumes =
                    b.read(graph.usePersistent(kept->volumes()), graph::Access::IndirectDispatchStorageRead);
                d.keptPieces = b.read(graph.usePersistent(kept->pieces()), graph::Access::IndirectDispatchStorageRead);
            }
        },
        [this, frame, casters, info, slabCapacity, volumeCapacity, edgeCapacity, use, kept](graph::PassContext& pc,
                                                                                            const Data& d) {
            const auto& fn = frame.ctx->fn();
            VkCommandBuffer cmd = pc.cmd();
            const VkBuffer volumes = pc.buffer(d.out.volumes).buffer, slabs = pc.buffer(d.out.slabs).buffer;
            const VkBuffer edges = pc.buffer(d.edges).buffer;
            // Without a cache the kept bindings alias the record buffers (no job reaches them then).
            const bool withKept = use != KeptSilhouettes::Use::None;
            const VkBuffer keptVolumes = withKept ? pc.buffer(d.keptVolumes).buffer : volumes;
            const VkBuffer keptPieces = withKept ? pc.buffer(d.keptPieces).buffer : slabs;
            gpu::SilhouettePush push{};
            push.mode = glm::uvec4(edgeCapacity, slabCapacity, volumeCapacity, 0u);
            if (withKept) push.kept = glm::uvec4(kept->volumeCapacity(), kept->pieceCapacity(), 0u, 0u);
            // Every job's pipeline gets its own descriptors and push constants (the layouts are alike, but
            // nothing is left to carry over between pipelines).
            const vk::Pipeline* bound = nullptr;
            auto run = [&](SilhouetteJob job, VkBuffer vertices, VkBuffer adjacency) {
                const vk::Pipeline& p = silhouettePipeline(job);
                if (bound != &p) fn.vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, p.handle());
                bound = &p;
                vk::DescriptorWriter()
                    .uniform(gpu::kBindingFrame, frame.uniforms, frame.uniformOffset, sizeof(gpu::FrameUniforms))
                    .sampled(gpu::kBindingShadowMap, pc.image(d.shadowMap).view, frame.shadowSampler())
                    .sampled(gpu::kBindingPyramid, pc.image(d.pyramid).view, frame.samplers->nearestClamp.handle())
                    .storageBuffer(gpu::kBindingMeshVertices, vertices, 0, VK_WHOLE_SIZE)
                    .storageBuffer(gpu::kBindingMeshAdjacency, adjacency, 0, VK_WHOLE_SIZE)
                    .storageBuffer(gpu::kBindingSlabs, slabs, 0, VK_WHOLE_SIZE)
                    .storageBuffer(gpu::kBindingVolumeRecords, volumes, 0, VK_WHOLE_SIZE)
                    .storageBuffer(gpu::kBindingKeptVolumes, keptVolumes, 0, VK_WHOLE_SIZE)
                    .storageBuffer(gpu::kBindingKeptPieces, keptPieces, 0, VK_WHOLE_SIZE)
                    .storageBuffer(gpu::kBindingSilhouetteEdges, edges, 0, VK_WHOLE_SIZE)
                    .push(*frame.ctx, cmd, p);
                fn.vkCmdPushConstants(cmd, p.layout(), VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(push), &push);
            };
            // Every dispatch hands out slots of the same buffers: one after the other.
            constexpr VkAccessFlags2 kStorage =
                VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT | VK_ACCESS_2_SHADER_STORAGE_READ_BIT;
            // The reset (with a build, of the kept buffers too), before every extraction; the mesh buffers it
            // is bound with are not read.
            run(use == KeptSilhouettes::Use::Build ? SilhouetteJob::ResetKeep : SilhouetteJob::Reset, slabs, slabs);
            fn.vkCmdDispatch(cmd, 1, 1, 1);
            if (use == KeptSilhouettes::Use::Replay) {
                // The kept polygons and pieces; their headers hold the dispatches' group counts.
                for (SilhouetteJob job : {SilhouetteJob::ReplayVolumes, SilhouetteJob::ReplayPieces}) {
                    computeBarrier(*frame.ctx, cmd, kStorage, kStorage, true);
                    run(job, slabs, slabs);
                    fn.vkCmdDispatchIndirect(cmd, job == SilhouetteJob::ReplayVolumes ? keptVolumes : keptPieces, 0);
                }
            }
            bool extracted = false;
            for (size_t i = 0; i < casters.size(); ++i) {
                const auto& item = frame.scene->items()[casters[i]];
                const auto& mesh = *info[i].mesh;
                if (!info[i].triangles) continue;
                const bool isStatic = !item.moving;
                if (use == KeptSilhouettes::Use::Replay && isStatic) continue;  // replayed above
                push.model = (*frame.world)[item.node];
                const bool keep = use == KeptSilhouettes::Use::Build && isStatic;
                push.mesh = glm::uvec4(info[i].triangles,
                                       (mesh.closed ? 1u : 0u) | (info[i].caps ? 2u : 0u) |
                                           (info[i].capDepth ? gpu::kSilhouetteFlattened : 0u),
                                       floatBits(info[i].start), info[i].pieces);
                push.flatten = glm::uvec4(floatBits(info[i].capDepth.value_or(0.0f)), 0u, 0u, 0u);
                // The group count and the group size (shadow_silhouettes.comp) every device allows.
                constexpr uint32_t kMaxGroups = 65535, kGroupSize = 64;
                for (uint32_t first = 0; first < info[i].triangles; first += kMaxGroups * kGroupSize) {
                    computeBarrier(*frame.ctx, cmd, kStorage, kStorage, use == KeptSilhouettes::Use::Replay);
                    push.mode.w = first;
                    run(keep ? SilhouetteJob::ExtractKeep : SilhouetteJob::Extract, mesh.vertices.handle(),
                        mesh.adjacency.handle());
                    fn.vkCmdDispatch(
                        cmd, std::min(kMaxGroups, (info[i].triangles - first + kGroupSize - 1) / kGroupSize), 1, 1);
                    extracted = true;
                }
            }
            if (extracted) {  // the edges' quads and slabs; the edge buffer's header holds the group count
                computeBarrier(*frame.ctx, cmd, kStorage, kStorage, true);
                run(SilhouetteJob::Edges, slabs, slabs);
                fn.vkCmdDispatchIndirect(cmd, edges, 0);
            }
            if (use == KeptSilhouettes::Use::Build) kept->recorded();
        });
    return data.out;
}

ShadowVolumeOutputs ShadowVolumePass::add(graph::FrameGraph& graph, const PassFrame& frame, graph::ImageHandle distance,
                                          const std::vector<uint32_t>& casters, graph::ImageHandle shadowMap,
                                          graph::ImageHandle pyramid, graph::ImageHandle mask,
                                          graph::ImageHandle cameraDepth) const {
    struct Data {
        ShadowVolumeOutputs out;
        graph::ImageHandle distance, mask, depth;
        Silhouettes records;
    };
    const Silhouettes records = addSilhouettes(graph, frame, casters, shadowMap, pyramid, cameraDepth.valid());
    const bool masked = mask.valid();
    const bool depthTested = !masked && cameraDepth.valid() && depthPipeline_.handle() != VK_NULL_HANDLE;
    const auto& data = graph.addPass<Data>(
        frame.passName("shadow_volumes"),
        [&](graph::PassBuilder& b, Data& d) {
            b.stage(stageId(FrameStage::Volumes));
            d.out.bounds = b.write(
                b.createImage(frame.passName("volume_bounds"), {kVolumeBoundsFormat, frame.width, frame.height}),
                graph::Access::ColorWrite);
            d.out.count =
                b.write(b.createImage(frame.passName("volume_count"), {kVolumeCountFormat, frame.width, frame.height}),
                        graph::Access::ColorWrite);
            d.distance = b.read(distance, graph::Access::FragmentSampled);
            d.records.volumes = b.read(records.volumes, graph::Access::IndirectDrawStorageRead);
            d.records.slabs = b.read(records.slabs, graph::Access::IndirectDrawStorageRead);
            if (masked) d.mask = b.read(mask, graph::Access::DepthStencilRead);
            if (depthTested) d.depth = b.read(cameraDepth, graph::Access::DepthStencilRead);
        },
        [this, frame, masked, depthTested](graph::PassContext& pc, const Data& d) {
            const auto& fn = frame.ctx->fn();
            VkCommandBuffer cmd = pc.cmd();
            const VkClearColorValue boundsClear{{-3.0e38f, -3.0e38f, 0.0f, 0.0f}}, countClear{{0.0f, 0.0f, 0.0f, 0.0f}};
            VkRenderingAttachmentInfo colors[2] = {clearedColorAttachment(pc.image(d.out.bounds).view, boundsClear),
                                                   clearedColorAttachment(pc.image(d.out.count).view, countClear)};
            // Drawn only inside the footprint rectangles (drawPerFootprintRect), and read only at the pixels
            // drawn: cleared there alone, so the pass costs what the rectangles hold.
            const bool inRects = masked && drawsInFootprintRects(frame);
            if (inRects)
                for (auto& c : colors) c.loadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE;
            VkRenderingInfo ri{VK_STRUCTURE_TYPE_RENDERING_INFO};
            ri.renderArea = {{0, 0}, {frame.width, frame.height}};
            ri.layerCount = 1;
            ri.colorAttachmentCount = 2;
            ri.pColorAttachments = colors;
            VkRenderingAttachmentInfo stencil{};
            if (masked) attachMaskStencil(ri, stencil, pc.image(d.mask).view, stencilFormat_);
            VkRenderingAttachmentInfo depth{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
            if (depthTested) {
                depth.imageView = pc.image(d.depth).view;
                depth.imageLayout = VK_IMAGE_LAYOUT_DEPTH_STENCIL_READ_ONLY_OPTIMAL;
                depth.loadOp = VK_ATTACHMENT_LOAD_OP_LOAD;
                depth.storeOp = VK_ATTACHMENT_STORE_OP_NONE;
                ri.pDepthAttachment = &depth;
            }
            fn.vkCmdBeginRendering(cmd, &ri);
            setViewport(*frame.ctx, cmd, frame.width, frame.height);
            if (inRects) {
                const VkClearAttachment clears[2] = {{VK_IMAGE_ASPECT_COLOR_BIT, 0, {boundsClear}},
                                                     {VK_IMAGE_ASPECT_COLOR_BIT, 1, {countClear}}};
                std::vector<VkClearRect> rects;
                for (const VkRect2D& r : frame.footprintRects) rects.push_back({r, 0, 1});
                fn.vkCmdClearAttachments(cmd, 2, clears, uint32_t(rects.size()), rects.data());
            }
            const VkImageView distanceView = pc.image(d.distance).view;
            // First the volumes (bounds and count), then the slabs (bounds only): an indirect draw each.
            const vk::Pipeline& volumes = masked ? maskedPipeline_ : depthTested ? depthPipeline_ : pipeline_;
            const vk::Pipeline& slabs = masked ? maskedSlabPipeline_ : depthTested ? depthSlabPipeline_ : slabPipeline_;
            struct Draw {
                const vk::Pipeline& pipeline;
                graph::BufferHandle recordBuffer;
                uint32_t binding;
            };
            const Draw draws[] = {{volumes, d.records.volumes, gpu::kBindingVolumeRecords},
                                  {slabs, d.records.slabs, gpu::kBindingSlabs}};
            for (const Draw& draw : draws) {
                fn.vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, draw.pipeline.handle());
                if (masked) setStencilLightTest(frame, cmd);
                const VkBuffer buffer = pc.buffer(draw.recordBuffer).buffer;
                vk::DescriptorWriter()
                    .uniform(gpu::kBindingFrame, frame.uniforms, frame.uniformOffset, sizeof(gpu::FrameUniforms))
                    .sampled(gpu::kBindingSceneDepth, distanceView, frame.samplers->nearestClamp.handle())
                    .storageBuffer(draw.binding, buffer, 0, VK_WHOLE_SIZE)
                    .push(*frame.ctx, cmd, draw.pipeline);
                // Under the mask's pixels marched whole, only inside the rectangles that hold them.
                drawPerFootprintRect(frame, cmd,
                                     [&] { fn.vkCmdDrawIndirect(cmd, buffer, 0, 1, sizeof(VkDrawIndirectCommand)); });
            }
            fn.vkCmdEndRendering(cmd);
        });
    return data.out;
}

}  // namespace tavs::passes
