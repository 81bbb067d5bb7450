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

// The plan runs exactly `kept`, in this order, and culled exactly `culled`.
void expectPlan(const CompiledPlan& plan, const std::vector<std::string>& kept,
                const std::vector<std::string>& culled) {
    EXPECT_EQ(keptNames(plan), kept);
    EXPECT_EQ(plan.culled, culled);
}

// shadow -> surface -> combine, plus an unrelated debug pass declared in between.
TEST(Ordering, KeptPassesRunInDeclarationOrder) {
    TestGraph g;
    auto& shadow = addImageWriter(g, "shadow", "shadowMap", kDepthDesc, Access::DepthStencilWrite);
    auto& surface = g.addPass<OneImage>(
        "surface",
        [&](PassBuilder& b, OneImage& d) {
            b.read(shadow.h, Access::FragmentSampled);
            d.h = b.write(b.createImage("surface", kColorDesc), Access::ColorWrite);
        },
        noExec);
    auto& scatter = g.addPass<OneImage>(
        "scatter",
        [&](PassBuilder& b, OneImage& d) {
            b.read(shadow.h, Access::ComputeSampled);
            d.h = b.write(b.createImage("scatter", kColorDesc), Access::ComputeStorageWrite);
        },
        noExec);
    auto& combine = g.addPass<OneImage>(
        "combine",
        [&](PassBuilder& b, OneImage& d) {
            b.read(surface.h, Access::FragmentSampled);
            b.read(scatter.h, Access::FragmentSampled);
            d.h = b.write(b.createImage("final", kColorDesc), Access::ColorWrite);
        },
        noExec);
    g.markOutput(combine.h);
    g.compile();

    EXPECT_EQ(keptNames(g.plan()), (std::vector<std::string>{"shadow", "surface", "scatter", "combine"}));
    EXPECT_TRUE(g.plan().culled.empty());
    EXPECT_EQ(g.plan().passes[0].pass, 0u);
    EXPECT_EQ(g.plan().passes[3].pass, 3u);
    EXPECT_EQ(g.passCount(), 4u);
}

TEST(Culling, PassWhoseOutputNobodyReadsIsCulled) {
    TestGraph g;
    auto& a = addImageWriter(g, "a", "x", kColorDesc, Access::ColorWrite);
    g.addPass<OneImage>(
        "unused",
        [](PassBuilder& b, OneImage& d) { d.h = b.write(b.createImage("y", kColorDesc), Access::ColorWrite); }, noExec);
    g.markOutput(a.h);
    g.compile();
    expectPlan(g.plan(), {"a"}, {"unused"});
}

TEST(Culling, SideEffectPassIsKeptAndKeepsItsInputs) {
    TestGraph g;
    auto& producer = addBufferWriter(g, "producer", "stats", kBufferDesc, Access::ComputeStorageWrite);
    addSideEffectReader(g, "readback", producer.h, Access::TransferSrc);
    g.addPass<NoData>(
        "noEffect", [&](PassBuilder& b, NoData&) { b.read(producer.h, Access::TransferSrc); }, noExec);
    g.compile();
    expectPlan(g.plan(), {"producer", "readback"}, {"noEffect"});
}

TEST(Culling, ChainIsCulledTransitively) {
    TestGraph g;
    auto& a = addImageWriter(g, "a", "a", kColorDesc, Access::ColorWrite);
    auto& b1 = g.addPass<OneImage>(
        "b",
        [&](PassBuilder& b, OneImage& d) {
            b.read(a.h, Access::FragmentSampled);
            d.h = b.write(b.createImage("b", kColorDesc), Access::ColorWrite);
        },
        noExec);
    g.addPass<OneImage>(
        "c",
        [&](PassBuilder& b, OneImage& d) {
            b.read(b1.h, Access::ComputeSampled);
            d.h = b.write(b.createImage("c", kColorDesc), Access::ComputeStorageWrite);
        },
        noExec);
    auto& kept = addImageWriter(g, "kept", "k", kColorDesc, Access::ColorWrite);
    g.markOutput(kept.h);
    g.compile();
    expectPlan(g.plan(), {"kept"}, {"a", "b", "c"});
}

TEST(Culling, OverwrittenVersionCullsItsWriterButReadWriteKeepsIt) {
    TestGraph g;
    auto& clear = addImageWriter(g, "clear", "x", kColorDesc, Access::ColorWrite);
    // ColorWrite does not keep the contents: "clear" is dead.
    auto& overwrite = g.addPass<OneImage>(
        "overwrite", [&](PassBuilder& b, OneImage& d) { d.h = b.write(clear.h, Access::ColorWrite); }, noExec);
    // ColorReadWrite keeps them: "overwrite" is needed by "blend".
    auto& blend = g.addPass<OneImage>(
        "blend", [&](PassBuilder& b, OneImage& d) { d.h = b.write(overwrite.h, Access::ColorReadWrite); }, noExec);
    g.markOutput(blend.h);
    g.compile();
    expectPlan(g.plan(), {"overwrite", "blend"}, {"clear"});
}

TEST(Culling, ImportedWithFinalStateAndPersistentWritesAreRoots) {
    NullBackend backend;
    PersistentImage history("history", VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_SAMPLED_BIT);
    history.ensure(backend, kColorDesc);
    TestGraph g;
    ImageHandle target = g.importImage(
        "target", backend.makeImage(kColorDesc), {},
        {VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_PIPELINE_STAGE_2_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_READ_BIT});
    ImageHandle scratch = g.importImage("scratch", backend.makeImage(kColorDesc), {}, {});  // no final state
    ImageHandle hist = g.usePersistent(history);
    g.addPass<NoData>(
        "toTarget", [&](PassBuilder& b, NoData&) { b.write(target, Access::ColorWrite); }, noExec);
    g.addPass<NoData>(
        "toScratch", [&](PassBuilder& b, NoData&) { b.write(scratch, Access::ColorWrite); }, noExec);
    g.addPass<NoData>(
        "toHistory", [&](PassBuilder& b, NoData&) { b.write(hist, Access::ComputeStorageWrite); }, noExec);
    g.compile();
    expectPlan(g.plan(), {"toTarget", "toHistory"}, {"toScratch"});
}

TEST(Culling, ReadOnlyPassWithoutSideEffectIsCulled) {
    TestGraph g;
    auto& a = addImageWriter(g, "a", "x", kColorDesc, Access::ColorWrite);
    g.addPass<NoData>(
        "look", [&](PassBuilder& b, NoData&) { b.read(a.h, Access::FragmentSampled); }, noExec);
    g.compile();
    expectPlan(g.plan(), {}, {"a", "look"});
}

}  // namespace
}  // namespace tavs::graph::test
