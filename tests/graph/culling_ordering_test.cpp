#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "graph_test_helpers.h"
#include "null_backend.h"

namespace tavs::graph::test {
namespace {

std::vector<std::string> keptNames(const CompiledPlan& plan) {
    std::vector<std::string> names;
    for (const CompiledPass& p : plan.passes) names.push_back(p.name);
    return names;
}

// shadow -> surface -> combine, plus an unrelated debug pass declared in between.
TEST(Ordering, KeptPassesRunInDeclarationOrder) {
    FrameGraph g;
    auto& shadow = g.addPass<OneImage>("shadow", [](PassBuilder& b, OneImage& d) {
        d.h = b.write(b.createImage("shadowMap", kDepthDesc), Access::DepthStencilWrite);
    }, noExec);
    auto& surface = g.addPass<OneImage>("surface", [&](PassBuilder& b, OneImage& d) {
        b.read(shadow.h, Access::FragmentSampled);
        d.h = b.write(b.createImage("surface", kColorDesc), Access::ColorWrite);
    }, noExec);
    auto& scatter = g.addPass<OneImage>("scatter", [&](PassBuilder& b, OneImage& d) {
        b.read(shadow.h, Access::ComputeSampled);
        d.h = b.write(b.createImage("scatter", kColorDesc), Access::ComputeStorageWrite);
    }, noExec);
    auto& combine = g.addPass<OneImage>("combine", [&](PassBuilder& b, OneImage& d) {
        b.read(surface.h, Access::FragmentSampled);
        b.read(scatter.h, Access::FragmentSampled);
        d.h = b.write(b.createImage("final", kColorDesc), Access::ColorWrite);
    }, noExec);
    g.markOutput(combine.h);
    g.compile();

    EXPECT_EQ(keptNames(g.plan()), (std::vector<std::string>{"shadow", "surface", "scatter", "combine"}));
    EXPECT_TRUE(g.plan().culled.empty());
    EXPECT_EQ(g.plan().passes[0].pass, 0u);
    EXPECT_EQ(g.plan().passes[3].pass, 3u);
    EXPECT_EQ(g.passCount(), 4u);
}

TEST(Culling, PassWhoseOutputNobodyReadsIsCulled) {
    FrameGraph g;
    auto& a = g.addPass<OneImage>("a", [](PassBuilder& b, OneImage& d) {
        d.h = b.write(b.createImage("x", kColorDesc), Access::ColorWrite);
    }, noExec);
    g.addPass<OneImage>("unused", [](PassBuilder& b, OneImage& d) {
        d.h = b.write(b.createImage("y", kColorDesc), Access::ColorWrite);
    }, noExec);
    g.markOutput(a.h);
    g.compile();
    EXPECT_EQ(keptNames(g.plan()), std::vector<std::string>{"a"});
    EXPECT_EQ(g.plan().culled, std::vector<std::string>{"unused"});
}

TEST(Culling, SideEffectPassIsKeptAndKeepsItsInputs) {
    FrameGraph g;
    auto& producer = g.addPass<OneBuffer>("producer", [](PassBuilder& b, OneBuffer& d) {
        d.h = b.write(b.createBuffer("stats", kBufferDesc), Access::ComputeStorageWrite);
    }, noExec);
    g.addPass<NoData>("readback", [&](PassBuilder& b, NoData&) {
        b.read(producer.h, Access::TransferSrc);
        b.sideEffect();
    }, noExec);
    g.addPass<NoData>("noEffect", [&](PassBuilder& b, NoData&) { b.read(producer.h, Access::TransferSrc); }, noExec);
    g.compile();
    EXPECT_EQ(keptNames(g.plan()), (std::vector<std::string>{"producer", "readback"}));
    EXPECT_EQ(g.plan().culled, std::vector<std::string>{"noEffect"});
}

TEST(Culling, ChainIsCulledTransitively) {
    FrameGraph g;
    auto& a = g.addPass<OneImage>("a", [](PassBuilder& b, OneImage& d) {
        d.h = b.write(b.createImage("a", kColorDesc), Access::ColorWrite);
    }, noExec);
    auto& b1 = g.addPass<OneImage>("b", [&](PassBuilder& b, OneImage& d) {
        b.read(a.h, Access::FragmentSampled);
        d.h = b.write(b.createImage("b", kColorDesc), Access::ColorWrite);
    }, noExec);
    g.addPass<OneImage>("c", [&](PassBuilder& b, OneImage& d) {
        b.read(b1.h, Access::ComputeSampled);
        d.h = b.write(b.createImage("c", kColorDesc), Access::ComputeStorageWrite);
    }, noExec);
    auto& kept = g.addPass<OneImage>("kept", [](PassBuilder& b, OneImage& d) {
        d.h = b.write(b.createImage("k", kColorDesc), Access::ColorWrite);
    }, noExec);
    g.markOutput(kept.h);
    g.compile();
    EXPECT_EQ(keptNames(g.plan()), std::vector<std::string>{"kept"});
    EXPECT_EQ(g.plan().culled, (std::vector<std::string>{"a", "b", "c"}));
}

TEST(Culling, OverwrittenVersionCullsItsWriterButReadWriteKeepsIt) {
    FrameGraph g;
    auto& clear = g.addPass<OneImage>("clear", [](PassBuilder& b, OneImage& d) {
        d.h = b.write(b.createImage("x", kColorDesc), Access::ColorWrite);
    }, noExec);
    // ColorWrite does not keep the contents: "clear" is dead.
    auto& overwrite = g.addPass<OneImage>("overwrite", [&](PassBuilder& b, OneImage& d) {
        d.h = b.write(clear.h, Access::ColorWrite);
    }, noExec);
    // ColorReadWrite keeps them: "overwrite" is needed by "blend".
    auto& blend = g.addPass<OneImage>("blend", [&](PassBuilder& b, OneImage& d) {
        d.h = b.write(overwrite.h, Access::ColorReadWrite);
    }, noExec);
    g.markOutput(blend.h);
    g.compile();
    EXPECT_EQ(keptNames(g.plan()), (std::vector<std::string>{"overwrite", "blend"}));
    EXPECT_EQ(g.plan().culled, std::vector<std::string>{"clear"});
}

TEST(Culling, ImportedWithFinalStateAndPersistentWritesAreRoots) {
    NullBackend backend;
    PersistentImage history("history", VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_SAMPLED_BIT);
    history.ensure(backend, kColorDesc);
    FrameGraph g;
    ImageHandle target = g.importImage("target", backend.makeImage(kColorDesc), {},
                                       {VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_PIPELINE_STAGE_2_TRANSFER_BIT,
                                        VK_ACCESS_2_TRANSFER_READ_BIT});
    ImageHandle scratch = g.importImage("scratch", backend.makeImage(kColorDesc), {}, {});  // no final state
    ImageHandle hist = g.usePersistent(history);
    g.addPass<NoData>("toTarget", [&](PassBuilder& b, NoData&) { b.write(target, Access::ColorWrite); }, noExec);
    g.addPass<NoData>("toScratch", [&](PassBuilder& b, NoData&) { b.write(scratch, Access::ColorWrite); }, noExec);
    g.addPass<NoData>("toHistory", [&](PassBuilder& b, NoData&) { b.write(hist, Access::ComputeStorageWrite); }, noExec);
    g.compile();
    EXPECT_EQ(keptNames(g.plan()), (std::vector<std::string>{"toTarget", "toHistory"}));
    EXPECT_EQ(g.plan().culled, std::vector<std::string>{"toScratch"});
}

TEST(Culling, ReadOnlyPassWithoutSideEffectIsCulled) {
    FrameGraph g;
    auto& a = g.addPass<OneImage>("a", [](PassBuilder& b, OneImage& d) {
        d.h = b.write(b.createImage("x", kColorDesc), Access::ColorWrite);
    }, noExec);
    g.addPass<NoData>("look", [&](PassBuilder& b, NoData&) { b.read(a.h, Access::FragmentSampled); }, noExec);
    g.compile();
    EXPECT_TRUE(g.plan().passes.empty());
    EXPECT_EQ(g.plan().culled, (std::vector<std::string>{"a", "look"}));
}

}  // namespace
}  // namespace tavs::graph::test
