// Persistent resources and history images: lifecycle, recreation, and sync state across frames.
#include <gtest/gtest.h>

#include "graph_test_helpers.h"
#include "null_backend.h"

namespace tavs::graph::test {
namespace {

constexpr VkImageUsageFlags kHistoryUsage = VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_SAMPLED_BIT |
                                            VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT;

TEST(HistoryImage, FirstFrameHasNoHistory) {
    NullBackend backend;
    HistoryImage h("scatter", kHistoryUsage);
    h.ensure(backend, kColorDesc);
    EXPECT_EQ(backend.imagesCreated, 2);
    EXPECT_EQ(backend.createdNames, (std::vector<std::string>{"scatter.0", "scatter.1"}));
    EXPECT_FALSE(h.hasHistory());
    EXPECT_NE(h.current().physical().image, h.previous().physical().image);
    EXPECT_EQ(h.current().physical().desc, kColorDesc);
    EXPECT_EQ(h.current().physical().usage, kHistoryUsage);
}

TEST(HistoryImage, CommitSwapsAndMakesPreviousValid) {
    NullBackend backend;
    HistoryImage h("scatter", kHistoryUsage);
    h.ensure(backend, kColorDesc);
    VkImage written = h.current().physical().image;
    VkImage other = h.previous().physical().image;
    h.commit();
    EXPECT_TRUE(h.hasHistory());
    EXPECT_EQ(h.previous().physical().image, written);
    EXPECT_EQ(h.current().physical().image, other);
    EXPECT_TRUE(h.previous().valid());
    h.commit();
    EXPECT_EQ(h.previous().physical().image, other);
    EXPECT_EQ(h.current().physical().image, written);
    EXPECT_TRUE(h.hasHistory());
    // Ensuring with the same desc keeps everything.
    h.ensure(backend, kColorDesc);
    EXPECT_TRUE(h.hasHistory());
    EXPECT_EQ(backend.imagesCreated, 2);
}

TEST(HistoryImage, ResetForgetsHistoryWithoutRecreating) {
    NullBackend backend;
    HistoryImage h("scatter", kHistoryUsage);
    h.ensure(backend, kColorDesc);
    h.commit();
    ASSERT_TRUE(h.hasHistory());
    h.reset();
    EXPECT_FALSE(h.hasHistory());
    EXPECT_FALSE(h.current().valid());
    EXPECT_EQ(backend.imagesCreated, 2);
    EXPECT_EQ(backend.imagesDestroyed, 0);
}

TEST(HistoryImage, ResizeLosesHistoryAndRecreates) {
    NullBackend backend;
    HistoryImage h("scatter", kHistoryUsage);
    h.ensure(backend, kColorDesc);
    h.commit();
    h.previous().state() = {VK_IMAGE_LAYOUT_GENERAL, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                            VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT};
    const ImageDesc bigger{kColorDesc.format, 128, 64};
    h.ensure(backend, bigger);
    EXPECT_FALSE(h.hasHistory());
    EXPECT_EQ(backend.imagesCreated, 4);
    EXPECT_EQ(backend.imagesDestroyed, 2);
    EXPECT_EQ(h.previous().physical().desc, bigger);
    EXPECT_EQ(h.current().physical().desc, bigger);
    EXPECT_EQ(h.previous().state().layout, VK_IMAGE_LAYOUT_UNDEFINED);
    EXPECT_EQ(h.previous().state().stages, VK_PIPELINE_STAGE_2_NONE);
    EXPECT_EQ(h.previous().state().access, VK_ACCESS_2_NONE);
    h.release();
    EXPECT_EQ(backend.imagesDestroyed, 4);
    EXPECT_FALSE(h.current().exists());
}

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
        FrameGraph g;
        ImageHandle h = g.usePersistent(img);
        ImageHandle v1 = g.addPass<OneImage>("draw", [&](PassBuilder& b, OneImage& d) {
            d.h = b.write(h, Access::ColorWrite);
        }, noExec).h;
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
        FrameGraph g;
        ImageHandle h = g.usePersistent(img);
        g.addPass<NoData>("march", [&](PassBuilder& b, NoData&) { b.write(h, Access::ComputeStorageWrite); }, noExec);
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

// The temporal loop: frame 1 writes current and commits; frame 2 samples previous (frame 1's image,
// in GENERAL after a storage write) and writes the other image, fresh from UNDEFINED.
TEST(PersistentSync, HistoryAcrossTwoFrames) {
    NullBackend backend;
    HistoryImage hist("scatter", kHistoryUsage);
    hist.ensure(backend, kColorDesc);
    VkImage first = hist.current().physical().image;
    {
        FrameGraph g;
        ASSERT_FALSE(hist.hasHistory());
        ImageHandle cur = g.usePersistent(hist.current());
        g.addPass<NoData>("march", [&](PassBuilder& b, NoData&) { b.write(cur, Access::ComputeStorageWrite); }, noExec);
        g.execute(backend, VK_NULL_HANDLE, 1);
        hist.commit();
    }
    backend.calls.clear();
    {
        FrameGraph g;
        ASSERT_TRUE(hist.hasHistory());
        ImageHandle prev = g.usePersistent(hist.previous());
        ImageHandle cur = g.usePersistent(hist.current());
        g.addPass<NoData>("march", [&](PassBuilder& b, NoData&) {
            b.read(prev, Access::ComputeSampled);
            b.write(cur, Access::ComputeStorageWrite);
        }, noExec);
        g.execute(backend, VK_NULL_HANDLE, 2);
        hist.commit();
    }
    auto barriers = backend.barriers();
    ASSERT_EQ(barriers.size(), 1u);
    ASSERT_EQ(barriers[0]->images.size(), 2u);
    const VkImageMemoryBarrier2& prevB = barriers[0]->images[0];
    const VkImageMemoryBarrier2& curB = barriers[0]->images[1];
    EXPECT_EQ(prevB.image, first);
    EXPECT_EQ(prevB.oldLayout, VK_IMAGE_LAYOUT_GENERAL);
    EXPECT_EQ(prevB.newLayout, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
    EXPECT_EQ(prevB.srcStageMask, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT);
    EXPECT_EQ(prevB.srcAccessMask, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
    EXPECT_EQ(curB.oldLayout, VK_IMAGE_LAYOUT_UNDEFINED);
    EXPECT_EQ(curB.newLayout, VK_IMAGE_LAYOUT_GENERAL);
    EXPECT_EQ(hist.previous().physical().image, curB.image);
}

TEST(PersistentSync, UseOnlyInACulledPassLeavesTheStateAlone) {
    NullBackend backend;
    PersistentImage img("p", kHistoryUsage);
    img.ensure(backend, kColorDesc);
    const ImageState before{VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                            VK_ACCESS_2_SHADER_SAMPLED_READ_BIT};
    img.state() = before;
    FrameGraph g;
    ImageHandle h = g.usePersistent(img);
    g.addPass<NoData>("look", [&](PassBuilder& b, NoData&) { b.read(h, Access::ComputeSampled); }, noExec);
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
        FrameGraph g;
        BufferHandle h = g.usePersistent(buf);
        g.addPass<NoData>("count", [&](PassBuilder& b, NoData&) { b.write(h, Access::ComputeStorageWrite); }, noExec);
        g.execute(backend, VK_NULL_HANDLE, 1);
    }
    EXPECT_EQ(buf.stages(), VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT);
    EXPECT_EQ(buf.access(), VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
    backend.calls.clear();
    {
        FrameGraph g;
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
