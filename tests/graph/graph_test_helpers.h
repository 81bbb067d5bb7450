// Small helpers shared by the graph tests.
#pragma once
#include <string>
#include <utility>

#include <gtest/gtest.h>

#include "graph/frame_graph.h"

// gmock is not linked; a substring check with the whole message on failure.
#define EXPECT_CONTAINS(text, part)                            \
    EXPECT_NE(std::string(text).find(part), std::string::npos) \
        << "message \"" << (text) << "\" does not contain \"" << (part) << "\""

namespace tavs::graph::test {

inline const ImageDesc kColorDesc{VK_FORMAT_R16G16B16A16_SFLOAT, 64, 32};
inline const ImageDesc kDepthDesc{VK_FORMAT_D32_SFLOAT_S8_UINT, 64, 32};
inline const BufferDesc kBufferDesc{256};

struct NoData {};
struct OneImage {
    ImageHandle h;
};
struct OneBuffer {
    BufferHandle h;
};
inline constexpr auto noExec = [](PassContext&, const auto&) {};

// Any stage: the graph only carries the id.
inline constexpr StageId kTestStage = 3;

// A frame graph whose passes all declare kTestStage (the stage tests call FrameGraph::addPass itself).
class TestGraph : public FrameGraph {
public:
    template <class Data, class Setup, class Exec>
    const Data& addPass(const std::string& name, Setup&& setup, Exec&& exec) {
        return FrameGraph::addPass<Data>(
            name,
            [&setup](PassBuilder& b, Data& d) {
                b.stage(kTestStage);
                setup(b, d);
            },
            std::forward<Exec>(exec));
    }
};

// Adds pass `pass`, which creates the transient image `image` and writes it with `access`.
inline const OneImage& addImageWriter(TestGraph& g, const std::string& pass, const std::string& image,
                                      const ImageDesc& desc, Access access) {
    return g.addPass<OneImage>(
        pass, [&](PassBuilder& b, OneImage& d) { d.h = b.write(b.createImage(image, desc), access); }, noExec);
}

// Adds pass `pass`, which creates the transient buffer `buffer` and writes it with `access`.
inline const OneBuffer& addBufferWriter(TestGraph& g, const std::string& pass, const std::string& buffer,
                                        const BufferDesc& desc, Access access) {
    return g.addPass<OneBuffer>(
        pass, [&](PassBuilder& b, OneBuffer& d) { d.h = b.write(b.createBuffer(buffer, desc), access); }, noExec);
}

// Adds pass `pass`, which reads `h` with `access` and has a side effect (so it is never culled).
template <typename Handle>
void addSideEffectReader(TestGraph& g, const std::string& pass, Handle h, Access access) {
    g.addPass<NoData>(
        pass,
        [&](PassBuilder& b, NoData&) {
            b.read(h, access);
            b.sideEffect();
        },
        noExec);
}

inline const CompiledPass& passNamed(const CompiledPlan& plan, const std::string& name) {
    for (const CompiledPass& p : plan.passes)
        if (p.name == name) return p;
    throw std::runtime_error("no compiled pass " + name);
}

// Runs f and returns the GraphError message (fails the test if nothing or something else is thrown).
template <class F>
std::string graphErrorOf(F&& f) {
    try {
        f();
    } catch (const GraphError& e) {
        return e.what();
    } catch (const std::exception& e) {
        ADD_FAILURE() << "unexpected exception: " << e.what();
        return {};
    }
    ADD_FAILURE() << "no GraphError thrown";
    return {};
}

}  // namespace tavs::graph::test
