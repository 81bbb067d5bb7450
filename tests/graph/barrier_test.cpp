// Barrier and layout derivation: the compiled plan's barriers for the access patterns the passes use.
#include <gtest/gtest.h>

#include "graph_test_helpers.h"
#include "null_backend.h"

namespace tavs::graph::test {
namespace {

constexpr VkPipelineStageFlags2 kTests =
    VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT;

void expectBarrier(const ImageBarrier& b, VkPipelineStageFlags2 srcStages, VkAccessFlags2 srcAccess,
                   VkPipelineStageFlags2 dstStages, VkAccessFlags2 dstAccess, VkImageLayout oldLayout,
                   VkImageLayout newLayout) {
    EXPECT_EQ(b.srcStages, srcStages);
    EXPECT_EQ(b.srcAccess, srcAccess);
    EXPECT_EQ(b.dstStages, dstStages);
    EXPECT_EQ(b.dstAccess, dstAccess);
    EXPECT_EQ(b.oldLayout, oldLayout);
    EXPECT_EQ(b.newLayout, newLayout);
}

// Pass "w" writes a transient with `writeAccess`, side-effect passes "r0", "r1", ... read it in order.
struct Chain {
    TestGraph g;
    ImageHandle h;
    Chain(const ImageDesc& desc, Access writeAccess, std::initializer_list<Access> reads) {
        h = g.addPass<OneImage>(
                 "w", [&](PassBuilder& b, OneImage& d) { d.h = b.write(b.createImage("img", desc), writeAccess); },
                 noExec)
                .h;
        int i = 0;
        for (Access a : reads) {
            std::string name = "r";
            name += std::to_string(i++);  // (not "r" + to_string: GCC 12's -Wrestrict misfires on it)
            g.addPass<NoData>(
                name,
                [&](PassBuilder& b, NoData&) {
                    b.read(h, a);
                    b.sideEffect();
                },
                noExec);
        }
        g.compile();
    }
    const CompiledPass& pass(const std::string& name) const { return passNamed(g.plan(), name); }
};

TEST(Barriers, TransientImageStartsUndefined) {
    Chain c(kColorDesc, Access::ComputeStorageWrite, {Access::ComputeStorageRead});
    ASSERT_EQ(c.pass("w").imageBarriers.size(), 1u);
    expectBarrier(c.pass("w").imageBarriers[0], VK_PIPELINE_STAGE_2_NONE, VK_ACCESS_2_NONE,
                  VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                  VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_GENERAL);
    EXPECT_EQ(c.pass("w").imageBarriers[0].resource, c.h.id);
}

TEST(Barriers, ColorWriteThenFragmentSampledTransitionsWithRaw) {
    Chain c(kColorDesc, Access::ColorWrite, {Access::FragmentSampled});
    ASSERT_EQ(c.pass("w").imageBarriers.size(), 1u);
    expectBarrier(c.pass("w").imageBarriers[0], VK_PIPELINE_STAGE_2_NONE, VK_ACCESS_2_NONE,
                  VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
                  VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL);
    ASSERT_EQ(c.pass("r0").imageBarriers.size(), 1u);
    expectBarrier(c.pass("r0").imageBarriers[0], VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                  VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                  VK_ACCESS_2_SHADER_SAMPLED_READ_BIT, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                  VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
}

TEST(Barriers, DepthWriteThenReadOnlySampled) {
    Chain c(kDepthDesc, Access::DepthStencilWrite, {Access::DepthStencilSampledRead});
    ASSERT_EQ(c.pass("r0").imageBarriers.size(), 1u);
    // Only the write bits need to be made available.
    expectBarrier(c.pass("r0").imageBarriers[0], kTests, VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT,
                  kTests | VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                  VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT | VK_ACCESS_2_SHADER_SAMPLED_READ_BIT,
                  VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL, VK_IMAGE_LAYOUT_DEPTH_STENCIL_READ_ONLY_OPTIMAL);
}

TEST(Barriers, StorageWriteThenStorageReadIsAMemoryBarrierInGeneral) {
    Chain c(kColorDesc, Access::ComputeStorageWrite, {Access::ComputeStorageRead});
    ASSERT_EQ(c.pass("r0").imageBarriers.size(), 1u);
    expectBarrier(c.pass("r0").imageBarriers[0], VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                  VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                  VK_ACCESS_2_SHADER_STORAGE_READ_BIT, VK_IMAGE_LAYOUT_GENERAL, VK_IMAGE_LAYOUT_GENERAL);
}

TEST(Barriers, ReadAfterReadInTheSameLayoutNeedsNothing) {
    Chain c(kColorDesc, Access::ColorWrite, {Access::FragmentSampled, Access::FragmentSampled});
    EXPECT_EQ(c.pass("r0").imageBarriers.size(), 1u);
    EXPECT_TRUE(c.pass("r1").imageBarriers.empty());
}

// The first reader's barrier made the write visible to the fragment stage only; a compute reader must
// still wait for it (chained after the first barrier, so no access to make available again).
TEST(Barriers, ReaderAtANewStageGetsAChainedBarrierWithoutTransition) {
    Chain c(kColorDesc, Access::ColorWrite, {Access::FragmentSampled, Access::ComputeSampled});
    ASSERT_EQ(c.pass("r1").imageBarriers.size(), 1u);
    expectBarrier(c.pass("r1").imageBarriers[0], VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, VK_ACCESS_2_NONE,
                  VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT,
                  VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
}

TEST(Barriers, WriteAfterReadIsAnExecutionDependencyOnAllReaders) {
    TestGraph g;
    ImageHandle v1 = g.addPass<OneImage>(
                          "w1",
                          [](PassBuilder& b, OneImage& d) {
                              d.h = b.write(b.createImage("img", kColorDesc), Access::ComputeStorageWrite);
                          },
                          noExec)
                         .h;
    addSideEffectReader(g, "fragRead", v1, Access::FragmentStorageRead);
    addSideEffectReader(g, "computeRead", v1, Access::ComputeStorageRead);
    ImageHandle v2 =
        g.addPass<OneImage>(
             "w2", [&](PassBuilder& b, OneImage& d) { d.h = b.write(v1, Access::ComputeStorageWrite); }, noExec)
            .h;
    g.markOutput(v2);
    g.compile();
    const CompiledPass& w2 = passNamed(g.plan(), "w2");
    ASSERT_EQ(w2.imageBarriers.size(), 1u);
    expectBarrier(w2.imageBarriers[0], VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT | VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                  VK_ACCESS_2_NONE, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                  VK_IMAGE_LAYOUT_GENERAL, VK_IMAGE_LAYOUT_GENERAL);
}

TEST(Barriers, WriteAfterWriteMakesTheFirstWriteAvailable) {
    TestGraph g;
    ImageHandle v1 =
        g.addPass<OneImage>(
             "w1",
             [](PassBuilder& b, OneImage& d) { d.h = b.write(b.createImage("img", kColorDesc), Access::ColorWrite); },
             noExec)
            .h;
    ImageHandle v2 = g.addPass<OneImage>(
                          "w2", [&](PassBuilder& b, OneImage& d) { d.h = b.write(v1, Access::ColorReadWrite); }, noExec)
                         .h;
    g.markOutput(v2);
    g.compile();
    const CompiledPass& w2 = passNamed(g.plan(), "w2");
    ASSERT_EQ(w2.imageBarriers.size(), 1u);
    expectBarrier(w2.imageBarriers[0], VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                  VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                  VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
                  VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL);
}

TEST(Barriers, ImportedImageArrivesInItsStateAndLeavesInTheFinalOne) {
    NullBackend backend;
    TestGraph g;
    ImageHandle target = g.importImage(
        "target", backend.makeImage(kColorDesc),
        {VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_PIPELINE_STAGE_2_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT},
        {VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
         VK_ACCESS_2_SHADER_SAMPLED_READ_BIT});
    g.addPass<NoData>(
        "draw", [&](PassBuilder& b, NoData&) { b.write(target, Access::ColorWrite); }, noExec);
    g.compile();
    const CompiledPass& draw = passNamed(g.plan(), "draw");
    ASSERT_EQ(draw.imageBarriers.size(), 1u);
    expectBarrier(draw.imageBarriers[0], VK_PIPELINE_STAGE_2_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                  VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
                  VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL);
    ASSERT_EQ(g.plan().finalImageBarriers.size(), 1u);
    EXPECT_EQ(g.plan().finalImageBarriers[0].resource, target.id);
    expectBarrier(g.plan().finalImageBarriers[0], VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                  VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                  VK_ACCESS_2_SHADER_SAMPLED_READ_BIT, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                  VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
}

TEST(Barriers, ImportedReadStateIsMergedWithLaterReaders) {
    NullBackend backend;
    TestGraph g;
    // Arrives sampled by the host's fragment shader, nothing pending: a compute read needs no barrier,
    // but the later write must wait for both readers.
    ImageHandle img = g.importImage("hostTex", backend.makeImage(kColorDesc),
                                    {VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                                     VK_ACCESS_2_SHADER_SAMPLED_READ_BIT},
                                    {});
    addSideEffectReader(g, "sample", img, Access::ComputeSampled);
    ImageHandle v1 =
        g.addPass<OneImage>(
             "overwrite", [&](PassBuilder& b, OneImage& d) { d.h = b.write(img, Access::ColorWrite); }, noExec)
            .h;
    g.markOutput(v1);
    g.compile();
    EXPECT_TRUE(passNamed(g.plan(), "sample").imageBarriers.empty());
    const CompiledPass& overwrite = passNamed(g.plan(), "overwrite");
    ASSERT_EQ(overwrite.imageBarriers.size(), 1u);
    expectBarrier(overwrite.imageBarriers[0],
                  VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT | VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_NONE,
                  VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
                  VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL);
    EXPECT_TRUE(g.plan().finalImageBarriers.empty()) << "final.layout UNDEFINED means leave it as it is";
}

TEST(Barriers, ReadAndWriteInOnePassFoldIntoOneBarrier) {
    TestGraph g;
    ImageHandle v1 = g.addPass<OneImage>(
                          "w",
                          [](PassBuilder& b, OneImage& d) {
                              d.h = b.write(b.createImage("img", kColorDesc), Access::ComputeStorageWrite);
                          },
                          noExec)
                         .h;
    ImageHandle v2 = g.addPass<OneImage>(
                          "rw",
                          [&](PassBuilder& b, OneImage& d) {
                              b.read(v1, Access::ComputeStorageRead);
                              d.h = b.write(v1, Access::ComputeStorageWrite);
                          },
                          noExec)
                         .h;
    g.markOutput(v2);
    g.compile();
    const CompiledPass& rw = passNamed(g.plan(), "rw");
    ASSERT_EQ(rw.imageBarriers.size(), 1u);
    expectBarrier(rw.imageBarriers[0], VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                  VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                  VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT, VK_IMAGE_LAYOUT_GENERAL,
                  VK_IMAGE_LAYOUT_GENERAL);
    EXPECT_EQ(v2.version, 2u);
}

TEST(Barriers, BufferFirstWriteNeedsNoBarrierThenRawToIndirect) {
    TestGraph g;
    BufferHandle args = g.addPass<OneBuffer>(
                             "cull",
                             [](PassBuilder& b, OneBuffer& d) {
                                 d.h = b.write(b.createBuffer("drawArgs", kBufferDesc), Access::ComputeStorageWrite);
                             },
                             noExec)
                            .h;
    addSideEffectReader(g, "draw", args, Access::IndirectRead);
    g.compile();
    EXPECT_TRUE(passNamed(g.plan(), "cull").bufferBarriers.empty());
    const CompiledPass& draw = passNamed(g.plan(), "draw");
    ASSERT_EQ(draw.bufferBarriers.size(), 1u);
    const BufferBarrier& b = draw.bufferBarriers[0];
    EXPECT_EQ(b.resource, args.id);
    EXPECT_EQ(b.srcStages, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT);
    EXPECT_EQ(b.srcAccess, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
    EXPECT_EQ(b.dstStages, VK_PIPELINE_STAGE_2_DRAW_INDIRECT_BIT);
    EXPECT_EQ(b.dstAccess, VK_ACCESS_2_INDIRECT_COMMAND_READ_BIT);
}

// No write anywhere before, same layout: only the host's readers must be waited for.
TEST(Barriers, WriteAfterHostReadsWithoutAnyEarlierWrite) {
    NullBackend backend;
    TestGraph g;
    BufferHandle vb =
        g.importBuffer("vertices", backend.makeBuffer(kBufferDesc), VK_PIPELINE_STAGE_2_VERTEX_ATTRIBUTE_INPUT_BIT,
                       VK_ACCESS_2_VERTEX_ATTRIBUTE_READ_BIT);
    BufferHandle v1 =
        g.addPass<OneBuffer>(
             "skin", [&](PassBuilder& b, OneBuffer& d) { d.h = b.write(vb, Access::ComputeStorageWrite); }, noExec)
            .h;
    g.markOutput(v1);
    g.compile();
    const CompiledPass& skin = passNamed(g.plan(), "skin");
    ASSERT_EQ(skin.bufferBarriers.size(), 1u);
    EXPECT_EQ(skin.bufferBarriers[0].srcStages, VK_PIPELINE_STAGE_2_VERTEX_ATTRIBUTE_INPUT_BIT);
    EXPECT_EQ(skin.bufferBarriers[0].srcAccess, VK_ACCESS_2_NONE);
    EXPECT_EQ(skin.bufferBarriers[0].dstStages, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT);
    EXPECT_EQ(skin.bufferBarriers[0].dstAccess, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
}

TEST(Barriers, ImportedReadbackBufferIsMadeVisibleToTheHost) {
    NullBackend backend;
    TestGraph g;
    BufferHandle rb = g.importBuffer("readback", backend.makeBuffer(kBufferDesc), VK_PIPELINE_STAGE_2_NONE,
                                     VK_ACCESS_2_NONE, VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT);
    g.addPass<NoData>(
        "copy", [&](PassBuilder& b, NoData&) { b.write(rb, Access::TransferDst); }, noExec);
    g.compile();
    EXPECT_TRUE(g.plan().culled.empty()) << "a final state makes the buffer a root";
    ASSERT_EQ(g.plan().finalBufferBarriers.size(), 1u);
    const BufferBarrier& b = g.plan().finalBufferBarriers[0];
    EXPECT_EQ(b.srcStages, VK_PIPELINE_STAGE_2_TRANSFER_BIT);
    EXPECT_EQ(b.srcAccess, VK_ACCESS_2_TRANSFER_WRITE_BIT);
    EXPECT_EQ(b.dstStages, VK_PIPELINE_STAGE_2_HOST_BIT);
    EXPECT_EQ(b.dstAccess, VK_ACCESS_2_HOST_READ_BIT);
}

}  // namespace
}  // namespace tavs::graph::test
