// Declaration mistakes are GraphErrors whose messages name the pass and the resource.
#include <gtest/gtest.h>

#include "graph_test_helpers.h"
#include "null_backend.h"

namespace tavs::graph::test {
namespace {

ImageHandle writeColor(TestGraph& g, const std::string& pass, const std::string& image) {
    return g
        .addPass<OneImage>(
            pass,
            [&](PassBuilder& b, OneImage& d) { d.h = b.write(b.createImage(image, kColorDesc), Access::ColorWrite); },
            noExec)
        .h;
}

TEST(GraphErrors, ReadingAStaleVersionNamesPassResourceAndVersions) {
    TestGraph g;
    ImageHandle v1 = writeColor(g, "surface", "radiance");
    g.addPass<NoData>(
        "blend", [&](PassBuilder& b, NoData&) { b.write(v1, Access::ColorReadWrite); }, noExec);
    std::string msg = graphErrorOf([&] {
        g.addPass<NoData>(
            "tonemap", [&](PassBuilder& b, NoData&) { b.read(v1, Access::FragmentSampled); }, noExec);
    });
    EXPECT_CONTAINS(msg, "pass 'tonemap'");
    EXPECT_CONTAINS(msg, "image 'radiance'");
    EXPECT_CONTAINS(msg, "stale");
    EXPECT_CONTAINS(msg, "version 1");
    EXPECT_CONTAINS(msg, "version 2");
}

TEST(GraphErrors, WritingAStaleVersionIsAnError) {
    TestGraph g;
    ImageHandle v1 = writeColor(g, "a", "img");
    g.addPass<NoData>(
        "b", [&](PassBuilder& b, NoData&) { b.write(v1, Access::ColorReadWrite); }, noExec);
    std::string msg = graphErrorOf([&] {
        g.addPass<NoData>(
            "c", [&](PassBuilder& b, NoData&) { b.write(v1, Access::ColorWrite); }, noExec);
    });
    EXPECT_CONTAINS(msg, "pass 'c'");
    EXPECT_CONTAINS(msg, "image 'img'");
    EXPECT_CONTAINS(msg, "handle version 1, current version 2");
}

TEST(GraphErrors, StaleBufferHandle) {
    TestGraph g;
    BufferHandle v1 = g.addPass<OneBuffer>(
                           "a",
                           [](PassBuilder& b, OneBuffer& d) {
                               d.h = b.write(b.createBuffer("counts", kBufferDesc), Access::ComputeStorageWrite);
                           },
                           noExec)
                          .h;
    g.addPass<NoData>(
        "b", [&](PassBuilder& b, NoData&) { b.write(v1, Access::TransferDst); }, noExec);
    std::string msg = graphErrorOf([&] {
        g.addPass<NoData>(
            "c", [&](PassBuilder& b, NoData&) { b.read(v1, Access::IndirectRead); }, noExec);
    });
    EXPECT_CONTAINS(msg, "pass 'c'");
    EXPECT_CONTAINS(msg, "buffer 'counts'");
}

TEST(GraphErrors, WritingTwiceInOnePass) {
    TestGraph g;
    std::string msg = graphErrorOf([&] {
        g.addPass<NoData>(
            "twice",
            [](PassBuilder& b, NoData&) {
                ImageHandle h = b.createImage("img", kColorDesc);
                b.write(h, Access::ColorWrite);
                b.write(h, Access::ColorWrite);
            },
            noExec);
    });
    EXPECT_CONTAINS(msg, "pass 'twice'");
    EXPECT_CONTAINS(msg, "writes image 'img' twice");
}

TEST(GraphErrors, ReadingANeverWrittenTransient) {
    TestGraph g;
    std::string msg = graphErrorOf([&] {
        g.addPass<NoData>(
            "early",
            [](PassBuilder& b, NoData&) { b.read(b.createImage("nothing", kColorDesc), Access::FragmentSampled); },
            noExec);
    });
    EXPECT_CONTAINS(msg, "pass 'early'");
    EXPECT_CONTAINS(msg, "image 'nothing'");
    EXPECT_CONTAINS(msg, "no earlier pass wrote it");
    // A read-write access keeps the old contents, so it is a read of nothing too.
    msg = graphErrorOf([&] {
        g.addPass<NoData>(
            "blend",
            [](PassBuilder& b, NoData&) { b.write(b.createImage("fresh", kColorDesc), Access::ColorReadWrite); },
            noExec);
    });
    EXPECT_CONTAINS(msg, "image 'fresh'");
}

TEST(GraphErrors, AccessNotValidForTheResourceKind) {
    TestGraph g;
    std::string msg = graphErrorOf([&] {
        g.addPass<NoData>(
            "p", [](PassBuilder& b, NoData&) { b.write(b.createBuffer("buf", kBufferDesc), Access::ColorWrite); },
            noExec);
    });
    EXPECT_CONTAINS(msg, "pass 'p'");
    EXPECT_CONTAINS(msg, "Access::ColorWrite is not valid for a");
    EXPECT_CONTAINS(msg, "buffer 'buf'");

    ImageHandle img = writeColor(g, "w", "img");
    msg = graphErrorOf([&] {
        g.addPass<NoData>(
            "q", [&](PassBuilder& b, NoData&) { b.read(img, Access::HostRead); }, noExec);
    });
    EXPECT_CONTAINS(msg, "Access::HostRead is not valid for an image (image 'img')");
    msg = graphErrorOf([&] {
        g.addPass<NoData>(
            "r", [&](PassBuilder& b, NoData&) { b.read(img, Access::None); }, noExec);
    });
    EXPECT_CONTAINS(msg, "Access::None");
}

TEST(GraphErrors, ReadWithAWritingAccessAndViceVersa) {
    TestGraph g;
    ImageHandle img = writeColor(g, "w", "img");
    std::string msg = graphErrorOf([&] {
        g.addPass<NoData>(
            "p", [&](PassBuilder& b, NoData&) { b.read(img, Access::ColorWrite); }, noExec);
    });
    EXPECT_CONTAINS(msg, "which writes");
    msg = graphErrorOf([&] {
        g.addPass<NoData>(
            "q", [&](PassBuilder& b, NoData&) { b.write(img, Access::FragmentSampled); }, noExec);
    });
    EXPECT_CONTAINS(msg, "which only reads");
}

TEST(GraphErrors, ConflictingLayoutsInOnePass) {
    TestGraph g;
    ImageHandle img = writeColor(g, "w", "img");
    std::string msg = graphErrorOf([&] {
        g.addPass<NoData>(
            "feedback",
            [&](PassBuilder& b, NoData&) {
                b.read(img, Access::FragmentSampled);
                b.write(img, Access::ColorWrite);
            },
            noExec);
    });
    EXPECT_CONTAINS(msg, "pass 'feedback'");
    EXPECT_CONTAINS(msg, "different layouts");
}

TEST(GraphErrors, SupersededOutput) {
    TestGraph g;
    ImageHandle v1 = writeColor(g, "a", "img");
    g.markOutput(v1);
    g.addPass<NoData>(
        "later", [&](PassBuilder& b, NoData&) { b.write(v1, Access::ColorWrite); }, noExec);
    std::string msg = graphErrorOf([&] { g.compile(); });
    EXPECT_CONTAINS(msg, "image 'img'");
    EXPECT_CONTAINS(msg, "superseded by version 2");
    EXPECT_CONTAINS(msg, "pass 'later'");
}

TEST(GraphErrors, PersistentImageWithoutTheNeededUsage) {
    NullBackend backend;
    PersistentImage img("hist", VK_IMAGE_USAGE_SAMPLED_BIT);
    img.ensure(backend, kColorDesc);
    TestGraph g;
    ImageHandle h = g.usePersistent(img);
    g.addPass<NoData>(
        "march", [&](PassBuilder& b, NoData&) { b.write(h, Access::ComputeStorageWrite); }, noExec);
    std::string msg = graphErrorOf([&] { g.compile(); });
    EXPECT_CONTAINS(msg, "pass 'march'");
    EXPECT_CONTAINS(msg, "image 'hist' lacks usage 0x8");  // VK_IMAGE_USAGE_STORAGE_BIT
}

TEST(GraphErrors, BadImportsAndMissingPersistent) {
    NullBackend backend;
    TestGraph g;
    EXPECT_CONTAINS(graphErrorOf([&] { g.importImage("null", PhysicalImage{}, {}, {}); }), "'null'");
    PhysicalImage noFormat = backend.makeImage({});
    EXPECT_CONTAINS(graphErrorOf([&] { g.importImage("fmt", noFormat, {}, {}); }), "format");
    PersistentImage never("never", VK_IMAGE_USAGE_SAMPLED_BIT);
    EXPECT_CONTAINS(graphErrorOf([&] { g.usePersistent(never); }), "'never' does not exist");
    EXPECT_CONTAINS(graphErrorOf([&] { g.plan(); }), "before compile");
}

TEST(GraphErrors, ContextLookupOfAnUndeclaredResource) {
    NullBackend backend;
    TestGraph g;
    ImageHandle a = writeColor(g, "a", "imgA");
    ImageHandle b2;
    bool threw = false;
    g.addPass<OneImage>(
        "b",
        [&](PassBuilder& b, OneImage& d) {
            d.h = b.write(b.createImage("imgB", kColorDesc), Access::ColorWrite);
            b2 = d.h;
        },
        [&](PassContext& ctx, const OneImage& d) {
            EXPECT_NE(ctx.image(d.h).image, VK_NULL_HANDLE);
            std::string msg = graphErrorOf([&] { ctx.image(a); });
            EXPECT_CONTAINS(msg, "pass 'b'");
            EXPECT_CONTAINS(msg, "image 'imgA'");
            threw = !msg.empty();
        });
    g.markOutput(a);
    g.markOutput(b2);
    g.execute(backend, VK_NULL_HANDLE, 1);
    EXPECT_TRUE(threw);
}

// Stages are required: a pass that declares none fails compile() with its name, even when it would be
// culled (a rarely kept pass must not hide without one).
TEST(GraphErrors, PassWithoutAStageNamesThePass) {
    TestGraph g;
    ImageHandle kept = writeColor(g, "surface", "radiance");
    g.FrameGraph::addPass<OneImage>(
        "unstaged",
        [](PassBuilder& b, OneImage& d) { d.h = b.write(b.createImage("unused", kColorDesc), Access::ColorWrite); },
        noExec);
    g.markOutput(kept);
    const std::string msg = graphErrorOf([&] { g.compile(); });
    EXPECT_CONTAINS(msg, "pass 'unstaged' declares no stage");
}

TEST(GraphErrors, NoStageIsNotAValidStage) {
    FrameGraph g;
    const std::string msg = graphErrorOf([&] {
        g.addPass<NoData>(
            "bad", [](PassBuilder& b, NoData&) { b.stage(kNoStage); }, noExec);
    });
    EXPECT_CONTAINS(msg, "pass 'bad': invalid stage id");
}

}  // namespace
}  // namespace tavs::graph::test
