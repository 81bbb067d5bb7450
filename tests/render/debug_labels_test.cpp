// The debug labels tavs records, as a capture tool (RenderDoc) shows them: a tree "tavs frame N" > stage >
// pass. A test device whose vkGetDeviceProcAddr hands out recording label entry points (forwarding to the
// real ones, so the validation layer still checks the labels) sees every label the renderer records.
#include <cstring>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/frame_stage.h"
#include "support/gpu_test.h"

namespace tavs::test {
namespace {

// Label events per command buffer: "+name" opens a label, "-" closes the innermost.
std::map<VkCommandBuffer, std::vector<std::string>> g_labels;
PFN_vkCmdBeginDebugUtilsLabelEXT g_realBegin = nullptr;
PFN_vkCmdEndDebugUtilsLabelEXT g_realEnd = nullptr;

VKAPI_ATTR void VKAPI_CALL recordBegin(VkCommandBuffer cmd, const VkDebugUtilsLabelEXT* label) {
    g_labels[cmd].push_back("+" + std::string(label->pLabelName));
    g_realBegin(cmd, label);
}

VKAPI_ATTR void VKAPI_CALL recordEnd(VkCommandBuffer cmd) {
    g_labels[cmd].push_back("-");
    g_realEnd(cmd);
}

VKAPI_ATTR PFN_vkVoidFunction VKAPI_CALL recordingGetDeviceProcAddr(VkDevice device, const char* name) {
    PFN_vkVoidFunction real = vkGetDeviceProcAddr(device, name);
    if (real && std::strcmp(name, "vkCmdBeginDebugUtilsLabelEXT") == 0) {
        g_realBegin = reinterpret_cast<PFN_vkCmdBeginDebugUtilsLabelEXT>(real);
        return reinterpret_cast<PFN_vkVoidFunction>(&recordBegin);
    }
    if (real && std::strcmp(name, "vkCmdEndDebugUtilsLabelEXT") == 0) {
        g_realEnd = reinterpret_cast<PFN_vkCmdEndDebugUtilsLabelEXT>(real);
        return reinterpret_cast<PFN_vkVoidFunction>(&recordEnd);
    }
    return real;
}

vk::Context& labelContext() {
    static std::unique_ptr<vk::Context> ctx = [] {
        vk::HeadlessOptions o;
        o.validation = vk::HeadlessOptions::defaultValidation();
        o.getDeviceProcAddr = &recordingGetDeviceProcAddr;
        return vk::Context::createHeadless(o);
    }();
    return *ctx;
}

struct Node {
    std::string name;
    std::vector<Node> children;
};

// Parses a command buffer's label events into a forest; fails the test on an unbalanced sequence.
std::vector<Node> labelTree(const std::vector<std::string>& events) {
    Node root;
    std::vector<Node*> open{&root};
    for (const std::string& e : events) {
        if (e == "-") {
            EXPECT_GT(open.size(), 1u) << "a label closed that was never opened";
            if (open.size() > 1) open.pop_back();
        } else {
            open.back()->children.push_back({e.substr(1), {}});
            open.push_back(&open.back()->children.back());
        }
    }
    EXPECT_EQ(open.size(), 1u) << "labels left open at the end of the command buffer";
    return root.children;
}

class DebugLabels : public ::testing::TestWithParam<frame::ScatterMethod> {};

TEST_P(DebugLabels, EveryPassSitsUnderItsStageUnderTheFrame) {
    vk::Context& ctx = labelContext();
    ASSERT_TRUE(ctx.debugLabels()) << "the test device has no VK_EXT_debug_utils labels";
    const uint32_t errorsBefore = ctx.validationErrorCount();
    render::RendererSettings settings;
    settings.width = 64;
    settings.height = 48;
    settings.shadow.size = 256;
    settings.steps = 16;
    settings.method = GetParam();
    vk::CommandRunner runner(ctx, 1);
    render::Renderer renderer(ctx, settings);
    renderer.setScene(bundledScene("assets/default_scene.glb"));
    for (int k = 0; k < 4; ++k) {
        g_labels.clear();
        VkCommandBuffer cmd = runner.begin(uint64_t(k));
        renderer.record(
            cmd, uint64_t(k),
            animationFrame(k, 30.0, k == 3 ? std::vector{render::Aov::Scatter} : std::vector<render::Aov>{}));
        runner.submit();
        runner.waitIdle();
        ASSERT_EQ(g_labels.size(), 1u) << "frame " << k << ": labels in more than the frame's command buffer";
        ASSERT_EQ(g_labels.begin()->first, cmd);
        const std::vector<Node> roots = labelTree(g_labels.begin()->second);
        ASSERT_EQ(roots.size(), 1u) << "frame " << k << ": one root label per frame";
        EXPECT_EQ(roots[0].name, "tavs frame " + std::to_string(k));

        // Flattened in order, the leaves are the plan's passes, each under the group its stage names.
        const auto& plan = renderer.lastPlan().passes;
        size_t next = 0;
        std::string previousStage;
        for (const Node& stage : roots[0].children) {
            EXPECT_FALSE(stage.children.empty()) << "frame " << k << ": stage group '" << stage.name << "' is empty";
            EXPECT_NE(stage.name, previousStage) << "frame " << k << ": two consecutive groups of one stage";
            previousStage = stage.name;
            for (const Node& pass : stage.children) {
                EXPECT_TRUE(pass.children.empty()) << "pass label '" << pass.name << "' has children";
                ASSERT_LT(next, plan.size()) << "frame " << k << ": more pass labels than passes";
                EXPECT_EQ(pass.name, plan[next].name) << "frame " << k;
                const auto s = frameStageFromId(plan[next].stage);
                ASSERT_TRUE(s) << plan[next].name;
                EXPECT_EQ(stage.name, frameStageName(*s)) << "frame " << k << ": pass " << pass.name;
                ++next;
            }
        }
        EXPECT_EQ(next, plan.size()) << "frame " << k << ": passes without a label";
    }
    EXPECT_EQ(ctx.validationErrorCount(), errorsBefore) << "validation errors (see stderr)";
}

INSTANTIATE_TEST_SUITE_P(Methods, DebugLabels, allScatterMethods(), scatterMethodParamName);

}  // namespace
}  // namespace tavs::test
