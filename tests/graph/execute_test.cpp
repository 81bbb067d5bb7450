// execute(): transient lifetime and usage, the barrier structs handed to the backend, the per-pass
// begin/end (timing) bracket, and the pass context.
#include <gtest/gtest.h>

#include <stdexcept>

#include "graph_test_helpers.h"
#include "null_backend.h"

namespace tavs::graph::test {
namespace {

using Call = NullBackend::Call;

TEST(Execute, BeginEndOncePerKeptPassInOrderWithSlots) {
    NullBackend backend;
    TestGraph g;
    std::vector<std::string> ran;
    auto& a = g.addPass<OneImage>(
        "a", [](PassBuilder& b, OneImage& d) { d.h = b.write(b.createImage("x", kColorDesc), Access::ColorWrite); },
        [&](PassContext&, const OneImage&) { ran.push_back("a"); });
    g.addPass<OneImage>(
        "culled",
        [](PassBuilder& b, OneImage& d) { d.h = b.write(b.createImage("unused", kColorDesc), Access::ColorWrite); },
        [&](PassContext&, const OneImage&) { ran.push_back("culled"); });
    auto& c = g.addPass<OneImage>(
        "c",
        [&](PassBuilder& b, OneImage& d) {
            b.read(a.h, Access::FragmentSampled);
            d.h = b.write(b.createImage("y", kColorDesc), Access::ColorWrite);
        },
        [&](PassContext&, const OneImage&) { ran.push_back("c"); });
    g.markOutput(c.h);
    g.execute(backend, VK_NULL_HANDLE, 7);

    EXPECT_EQ(ran, (std::vector<std::string>{"a", "c"}));
    EXPECT_EQ(backend.passNames(), (std::vector<std::string>{"a", "c"}));
    // Barrier, begin(0), end(0), barrier, begin(1), end(1): slots are compiled-order indices.
    ASSERT_EQ(backend.calls.size(), 6u);
    EXPECT_EQ(backend.calls[0].kind, Call::Barrier);
    EXPECT_EQ(backend.calls[1].kind, Call::BeginPass);
    EXPECT_EQ(backend.calls[1].slot, 0u);
    EXPECT_EQ(backend.calls[2].kind, Call::EndPass);
    EXPECT_EQ(backend.calls[2].slot, 0u);
    EXPECT_EQ(backend.calls[3].kind, Call::Barrier);
    EXPECT_EQ(backend.calls[3].images.size(), 2u);  // x: RAW + transition, y: UNDEFINED -> colour
    EXPECT_EQ(backend.calls[4].kind, Call::BeginPass);
    EXPECT_EQ(backend.calls[4].slot, 1u);
    EXPECT_EQ(backend.calls[4].name, "c");
    EXPECT_EQ(backend.calls[5].kind, Call::EndPass);
    EXPECT_EQ(backend.calls[5].slot, 1u);
    // The culled pass's image is never acquired; the rest are released again.
    ASSERT_EQ(backend.acquired.size(), 2u);
    EXPECT_EQ(backend.acquired[0].name, "x");
    EXPECT_EQ(backend.acquired[1].name, "y");
    EXPECT_TRUE(backend.liveTransientImages.empty());
}

TEST(Execute, EachPassHandsItsStageToThePlanAndTheBackend) {
    NullBackend backend;
    FrameGraph g;
    auto& a = g.addPass<OneImage>(
        "a",
        [](PassBuilder& b, OneImage& d) {
            b.stage(1);
            d.h = b.write(b.createImage("x", kColorDesc), Access::ColorWrite);
        },
        noExec);
    g.addPass<NoData>(
        "b",
        [&](PassBuilder& b, NoData&) {
            b.stage(4);
            b.read(a.h, Access::FragmentSampled);
            b.sideEffect();
        },
        noExec);
    g.execute(backend, VK_NULL_HANDLE, 1);
    ASSERT_EQ(g.plan().passes.size(), 2u);
    EXPECT_EQ(g.plan().passes[0].stage, 1);
    EXPECT_EQ(g.plan().passes[1].stage, 4);
    std::vector<StageId> begun;
    for (const Call& c : backend.calls)
        if (c.kind == Call::BeginPass) begun.push_back(c.stage);
    EXPECT_EQ(begun, (std::vector<StageId>{1, 4}));
}

// The labels a capture shows: one group for the frame, in it one group per run of consecutive passes
// of one stage (a stage that comes back later opens a new group), each pass inside its stage's group.
TEST(Execute, LabelsNestFrameStageAndPass) {
    NullBackend backend;
    FrameGraph g;
    const StageId stages[] = {1, 1, 4, 1};
    ImageHandle prev{};
    for (int i = 0; i < 4; ++i) {
        auto& p = g.addPass<OneImage>(
            "p" + std::to_string(i),
            [&, i](PassBuilder& b, OneImage& d) {
                b.stage(stages[i]);
                if (i > 0) b.read(prev, Access::FragmentSampled);
                d.h = b.write(b.createImage("img" + std::to_string(i), kColorDesc), Access::ColorWrite);
                if (i == 3) b.sideEffect();
            },
            noExec);
        prev = p.h;
    }
    g.execute(backend, VK_NULL_HANDLE, 9);
    EXPECT_EQ(backend.labels,
              (std::vector<std::string>{"+tavs frame 9", "+stage 1", "+p0", "-", "+p1", "-", "-", "+stage 4", "+p2",
                                        "-", "-", "+stage 1", "+p3", "-", "-", "-"}));
}

TEST(Execute, TransientUsageIsTheUnionOfItsAccesses) {
    NullBackend backend;
    TestGraph g;
    auto& w = addImageWriter(g, "w", "img", kColorDesc, Access::ColorWrite);
    addSideEffectReader(g, "sample", w.h, Access::FragmentSampled);
    addSideEffectReader(g, "copy", w.h, Access::TransferSrc);
    auto& buf = addBufferWriter(g, "fill", "args", kBufferDesc, Access::TransferDst);
    addSideEffectReader(g, "draw", buf.h, Access::IndirectRead);
    g.execute(backend, VK_NULL_HANDLE, 1);
    ASSERT_EQ(backend.acquired.size(), 2u);
    EXPECT_TRUE(backend.acquired[0].image);
    EXPECT_EQ(backend.acquired[0].imageDesc, kColorDesc);
    EXPECT_EQ(backend.acquired[0].usage,
              static_cast<uint64_t>(VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT |
                                    VK_IMAGE_USAGE_TRANSFER_SRC_BIT));
    EXPECT_FALSE(backend.acquired[1].image);
    EXPECT_EQ(backend.acquired[1].bufferDesc.size, kBufferDesc.size);
    EXPECT_EQ(backend.acquired[1].usage,
              static_cast<uint64_t>(VK_BUFFER_USAGE_TRANSFER_DST_BIT | VK_BUFFER_USAGE_INDIRECT_BUFFER_BIT));
    EXPECT_TRUE(backend.liveTransientImages.empty());
    EXPECT_TRUE(backend.liveTransientBuffers.empty());
}

TEST(Execute, VulkanBarrierStructsCarryTheRightFields) {
    NullBackend backend;
    TestGraph g;
    VkImage depthImage = VK_NULL_HANDLE;
    VkBuffer argsBuffer = VK_NULL_HANDLE;
    struct Data {
        ImageHandle depth;
        BufferHandle args;
    };
    auto& w = g.addPass<Data>(
        "shadow",
        [](PassBuilder& b, Data& d) {
            d.depth = b.write(b.createImage("shadowMap", kDepthDesc), Access::DepthStencilWrite);
            d.args = b.write(b.createBuffer("args", kBufferDesc), Access::ComputeStorageWrite);
        },
        [&](PassContext& ctx, const Data& d) {
            depthImage = ctx.image(d.depth).image;
            argsBuffer = ctx.buffer(d.args).buffer;
        });
    g.addPass<NoData>(
        "use",
        [&](PassBuilder& b, NoData&) {
            b.read(w.depth, Access::FragmentSampled);
            b.read(w.args, Access::IndirectRead);
            b.sideEffect();
        },
        noExec);
    g.execute(backend, VK_NULL_HANDLE, 1);
    auto barriers = backend.barriers();
    ASSERT_EQ(barriers.size(), 2u);
    ASSERT_EQ(barriers[1]->images.size(), 1u);
    ASSERT_EQ(barriers[1]->buffers.size(), 1u);
    const VkImageMemoryBarrier2& ib = barriers[1]->images[0];
    EXPECT_EQ(ib.sType, VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER_2);
    EXPECT_EQ(ib.image, depthImage);
    EXPECT_NE(ib.image, VK_NULL_HANDLE);
    EXPECT_EQ(ib.subresourceRange.aspectMask, VK_IMAGE_ASPECT_DEPTH_BIT | VK_IMAGE_ASPECT_STENCIL_BIT);
    EXPECT_EQ(ib.subresourceRange.baseMipLevel, 0u);
    EXPECT_EQ(ib.subresourceRange.levelCount, 1u);
    EXPECT_EQ(ib.subresourceRange.baseArrayLayer, 0u);
    EXPECT_EQ(ib.subresourceRange.layerCount, 1u);
    EXPECT_EQ(ib.srcQueueFamilyIndex, VK_QUEUE_FAMILY_IGNORED);
    EXPECT_EQ(ib.dstQueueFamilyIndex, VK_QUEUE_FAMILY_IGNORED);
    EXPECT_EQ(ib.oldLayout, VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL);
    EXPECT_EQ(ib.newLayout, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
    const VkBufferMemoryBarrier2& bb = barriers[1]->buffers[0];
    EXPECT_EQ(bb.sType, VK_STRUCTURE_TYPE_BUFFER_MEMORY_BARRIER_2);
    EXPECT_EQ(bb.buffer, argsBuffer);
    EXPECT_EQ(bb.offset, 0u);
    EXPECT_EQ(bb.size, VK_WHOLE_SIZE);
    EXPECT_EQ(bb.srcQueueFamilyIndex, VK_QUEUE_FAMILY_IGNORED);
    EXPECT_EQ(aspectOf(VK_FORMAT_R8G8B8A8_UNORM), static_cast<VkImageAspectFlags>(VK_IMAGE_ASPECT_COLOR_BIT));
    EXPECT_EQ(aspectOf(VK_FORMAT_D32_SFLOAT), static_cast<VkImageAspectFlags>(VK_IMAGE_ASPECT_DEPTH_BIT));
    EXPECT_EQ(aspectOf(VK_FORMAT_S8_UINT), static_cast<VkImageAspectFlags>(VK_IMAGE_ASPECT_STENCIL_BIT));
}

TEST(Execute, FinalBarriersFollowTheLastPass) {
    NullBackend backend;
    TestGraph g;
    PhysicalImage hostImage = backend.makeImage(kColorDesc);
    ImageHandle target = g.importImage(
        "target", hostImage, {},
        {VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_PIPELINE_STAGE_2_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_READ_BIT});
    g.addPass<NoData>(
        "draw", [&](PassBuilder& b, NoData&) { b.write(target, Access::ColorWrite); },
        [&](PassContext& ctx, const NoData&) {
            EXPECT_EQ(ctx.image(target).image, hostImage.image);
            EXPECT_EQ(ctx.frameNumber(), 42u);
        });
    g.execute(backend, VK_NULL_HANDLE, 42);
    ASSERT_EQ(backend.calls.size(), 4u);
    EXPECT_EQ(backend.calls[2].kind, Call::EndPass);
    ASSERT_EQ(backend.calls[3].kind, Call::Barrier);
    ASSERT_EQ(backend.calls[3].images.size(), 1u);
    EXPECT_EQ(backend.calls[3].images[0].image, hostImage.image);
    EXPECT_EQ(backend.calls[3].images[0].newLayout, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL);
    EXPECT_TRUE(backend.acquired.empty()) << "imported images are not acquired";
}

TEST(Execute, TransientsAreReleasedWhenAPassThrows) {
    NullBackend backend;
    TestGraph g;
    auto& a = g.addPass<OneImage>(
        "boom", [](PassBuilder& b, OneImage& d) { d.h = b.write(b.createImage("x", kColorDesc), Access::ColorWrite); },
        [](PassContext&, const OneImage&) { throw std::runtime_error("record failed"); });
    g.markOutput(a.h);
    EXPECT_THROW(g.execute(backend, VK_NULL_HANDLE, 1), std::runtime_error);
    EXPECT_EQ(backend.acquired.size(), 1u);
    EXPECT_TRUE(backend.liveTransientImages.empty());
}

TEST(Execute, SecondExecuteIsAnError) {
    NullBackend backend;
    TestGraph g;
    auto& a = addImageWriter(g, "a", "x", kColorDesc, Access::ColorWrite);
    g.markOutput(a.h);
    g.execute(backend, VK_NULL_HANDLE, 1);
    EXPECT_CONTAINS(graphErrorOf([&] { g.execute(backend, VK_NULL_HANDLE, 2); }), "twice");
}

}  // namespace
}  // namespace tavs::graph::test
