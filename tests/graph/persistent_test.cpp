// Persistent resources: lifecycle, recreation, and sync state across frames.
#include <gtest/gtest.h>

#include "graph_test_helpers.h"
#include "null_backend.h"

namespace tavs::graph::test {
namespace {

constexpr VkImageUsageFlags kHistoryUsage =
    VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT;

TEST(PersistentImage, DestructorReleasesThroughTheAllocator) {
    NullBackend backend;
    {
        PersistentImage img("stencil", VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT);
        EXPECT_FALSE(img.exists());
        img.ensure(backend, kDepthDesc);
        EXPECT_TRUE(img.exists());
        EXPECT_FALSE(img.valid());
    }
    EXPECT_EQ(backend.imagesCreated, 1);
    EXPECT_EQ(backend.imagesDestroyed, 1);
}

TEST(PersistentBuffer, RecreatedOnSizeChangeAndReleased) {
    NullBackend backend;
    {
        PersistentBuffer buf("prevTransforms", VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, true);
        buf.ensure(backend, {64});
        buf.ensure(backend, {64});
        EXPECT_EQ(backend.buffersCreated, 1);
        buf.setValid(true);
        buf.stages() = VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT;
        buf.ensure(backend, {128});
        EXPECT_EQ(backend.buffersCreated, 2);
        EXPECT_EQ(backend.buffersDestroyed, 1);
        EXPECT_EQ(buf.physical().size, 128u);
        EXPECT_FALSE(buf.valid());
        EXPECT_EQ(buf.stages(), VK_PIPELINE_STAGE_2_NONE);
    }
    EXPECT_EQ(backend.buffersDestroyed, 2);
}

// Frame 1 writes the image and samples it, leaving it SHADER_READ_ONLY; frame 2's first write must
// transition from there (not UNDEFINED) and wait for frame 1's sampling.
TEST(PersistentSync, StateIsCarriedIntoTheNextFrame) {
    NullBackend backend;
    PersistentImage img("mask", kHistoryUsage);
    img.ensure(backend, kColorDesc);
    {
        TestGraph g;
        ImageHandle h = g.usePersistent(img);
        ImageHandle v1 =
            g.addPass<OneImage>(
                 "draw", [&](PassBuilder& b, OneImage& d) { d.h = b.write(h, Access::ColorWrite); }, noExec)
                .h;
        addSideEffectReader(g, "sample", v1, Access::FragmentSampled);
        g.execute(backend, VK_NULL_HANDLE, 1);
        // First use of a fresh persistent image starts from UNDEFINED.
        ASSERT_FALSE(backend.barriers().empty());
        EXPECT_EQ(backend.barriers()[0]->images[0].oldLayout, VK_IMAGE_LAYOUT_UNDEFINED);
    }
    EXPECT_EQ(img.state().layout, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
    EXPECT_NE(img.state().stages & VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, 0u);
    EXPECT_FALSE(img.valid()) << "validity is the caller's business";

    backend.calls.clear();
    {
        TestGraph g;
        ImageHandle h = g.usePersistent(img);
        g.addPass<NoData>(
            "march", [&](PassBuilder& b, NoData&) { b.write(h, Access::ComputeStorageWrite); }, noExec);
        g.execute(backend, VK_NULL_HANDLE, 2);
    }
    auto barriers = backend.barriers();
    ASSERT_EQ(barriers.size(), 1u);
    ASSERT_EQ(barriers[0]->images.size(), 1u);
    const VkImageMemoryBarrier2& b = barriers[0]->images[0];
    EXPECT_EQ(b.image, img.physical().image);
    EXPECT_EQ(b.oldLayout, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
    EXPECT_EQ(b.newLayout, VK_IMAGE_LAYOUT_GENERAL);
    EXPECT_NE(b.srcStageMask & VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, 0u);
    EXPECT_EQ(b.dstStageMask, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT);
    EXPECT_EQ(img.state().layout, VK_IMAGE_LAYOUT_GENERAL);
    EXPECT_EQ(img.state().stages, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT);
    EXPECT_EQ(img.state().access, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
}

// A history across two frames (two persistent images used in turn, as a ping-pong history would):
// frame 1 writes the first; frame 2 samples it (in GENERAL after a storage write) and writes the
// second, fresh from UNDEFINED.
TEST(PersistentSync, HistoryAcrossTwoFrames) {
    NullBackend backend;
    PersistentImage first("scatter.0", kHistoryUsage), second("scatter.1", kHistoryUsage);
    first.ensure(backend, kColorDesc);
    second.ensure(backend, kColorDesc);
    {
        TestGraph g;
        ImageHandle cur = g.usePersistent(first);
        g.addPass<NoData>(
            "march", [&](PassBuilder& b, NoData&) { b.write(cur, Access::ComputeStorageWrite); }, noExec);
        g.execute(backend, VK_NULL_HANDLE, 1);
    }
    backend.calls.clear();
    {
        TestGraph g;
        ImageHandle prev = g.usePersistent(first);
        ImageHandle cur = g.usePersistent(second);
        g.addPass<NoData>(
            "march",
            [&](PassBuilder& b, NoData&) {
                b.read(prev, Access::ComputeSampled);
                b.write(cur, Access::ComputeStorageWrite);
            },
            noExec);
        g.execute(backend, VK_NULL_HANDLE, 2);
    }
    auto barriers = backend.barriers();
    ASSERT_EQ(barriers.size(), 1u);
    ASSERT_EQ(barriers[0]->images.size(), 2u);
    const VkImageMemoryBarrier2& prevB = barriers[0]->images[0];
    const VkImageMemoryBarrier2& curB = barriers[0]->images[1];
    EXPECT_EQ(prevB.image, first.physical().image);
    EXPECT_EQ(prevB.oldLayout, VK_IMAGE_LAYOUT_GENERAL);
    EXPECT_EQ(prevB.newLayout, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
    EXPECT_EQ(prevB.srcStageMask, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT);
    EXPECT_EQ(prevB.srcAccessMask, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
    EXPECT_EQ(curB.image, second.physical().image);
    EXPECT_EQ(curB.oldLayout, VK_IMAGE_LAYOUT_UNDEFINED);
    EXPECT_EQ(curB.newLayout, VK_IMAGE_LAYOUT_GENERAL);
}

TEST(PersistentSync, UseOnlyInACulledPassLeavesTheStateAlone) {
    NullBackend backend;
    PersistentImage img("p", kHistoryUsage);
    img.ensure(backend, kColorDesc);
    const ImageState before{VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                            VK_ACCESS_2_SHADER_SAMPLED_READ_BIT};
    img.state() = before;
    TestGraph g;
    ImageHandle h = g.usePersistent(img);
    g.addPass<NoData>(
        "look", [&](PassBuilder& b, NoData&) { b.read(h, Access::ComputeSampled); }, noExec);
    g.execute(backend, VK_NULL_HANDLE, 1);
    EXPECT_EQ(g.plan().culled, std::vector<std::string>{"look"});
    EXPECT_EQ(img.state().layout, before.layout);
    EXPECT_EQ(img.state().stages, before.stages);
    EXPECT_EQ(img.state().access, before.access);
}

TEST(PersistentSync, BufferStateCarriedAcrossFrames) {
    NullBackend backend;
    PersistentBuffer buf("counters", VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_INDIRECT_BUFFER_BIT, false);
    buf.ensure(backend, kBufferDesc);
    {
        TestGraph g;
        BufferHandle h = g.usePersistent(buf);
        g.addPass<NoData>(
            "count", [&](PassBuilder& b, NoData&) { b.write(h, Access::ComputeStorageWrite); }, noExec);
        g.execute(backend, VK_NULL_HANDLE, 1);
    }
    EXPECT_EQ(buf.stages(), VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT);
    EXPECT_EQ(buf.access(), VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
    backend.calls.clear();
    {
        TestGraph g;
        BufferHandle h = g.usePersistent(buf);
        addSideEffectReader(g, "draw", h, Access::IndirectRead);
        g.execute(backend, VK_NULL_HANDLE, 2);
    }
    auto barriers = backend.barriers();
    ASSERT_EQ(barriers.size(), 1u);
    ASSERT_EQ(barriers[0]->buffers.size(), 1u);
    EXPECT_EQ(barriers[0]->buffers[0].srcStageMask, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT);
    EXPECT_EQ(barriers[0]->buffers[0].srcAccessMask, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
    EXPECT_EQ(barriers[0]->buffers[0].dstAccessMask, VK_ACCESS_2_INDIRECT_COMMAND_READ_BIT);
    EXPECT_EQ(barriers[0]->buffers[0].buffer, buf.physical().buffer);
}

}  // namespace
}  // namespace tavs::graph::test
