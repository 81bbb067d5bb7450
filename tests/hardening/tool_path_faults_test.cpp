// Allocation-failure injection on the tool path (Renderer + CommandRunner on tavs's own device, as
// tavs-render and tavs-profile run it): for every N, the Nth fallible Vulkan call of a renderer's set-up
// and of a few frames (a moving object, a resize, readbacks) fails with an out-of-memory result. Each
// time the failure arrives as tavs::Error(Vulkan) carrying that VkResult, nothing crashes, validation
// stays clean, and no Vulkan object outlives the renderer. A failure inside Renderer::record leaves the
// renderer usable: the frame is recorded again and the run ends on the image an undisturbed run gives.
// The renderer's set-up is the same for every method, so only Full sweeps it.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <vector>

#include <gtest/gtest.h>

#include "core/error.h"
#include "hardening/fault_context.h"
#include "render/renderer.h"
#include "scene/defaults.h"
#include "support/gpu_test.h"
#include "vk/command_runner.h"

namespace tavs::test {
namespace {

constexpr int kFrames = 4;  // before the resize; two more after it
constexpr uint32_t kWidth = 48, kHeight = 36;

const scene::Scene& defaultScene() {
    static const scene::Scene s = bundledScene("assets/default_scene.glb");
    return s;
}

render::RendererSettings settingsFor(frame::ScatterMethod method) {
    render::RendererSettings r;
    r.width = kWidth;
    r.height = kHeight;
    r.method = method;
    r.steps = 16;
    r.shadow.size = 128;
    r.framesInFlight = 2;
    return r;
}

// One run: the renderer and its command runner, and the steps it goes through.
class ToolRun {
public:
    explicit ToolRun(const render::RendererSettings& s)
        : runner_(faultContext(), s.framesInFlight), renderer_(faultContext(), s) {
        renderer_.setScene(defaultScene());
    }
    static constexpr int kSteps = kFrames + 3;  // frames, resize, two frames
    // Step i: a frame (the last reads back its beauty) or the resize.
    void step(int i) {
        if (i == kFrames) {
            runner_.waitIdle();
            renderer_.resize(kWidth / 2, kHeight / 2);
            return;
        }
        const uint64_t frame = uint64_t(i < kFrames ? i : i - 1);
        std::vector<render::Aov> readback;
        if (i == kSteps - 1) readback = {render::Aov::Beauty};
        VkCommandBuffer cmd = runner_.begin(frame);
        inRecord_ = true;
        renderer_.record(cmd, frame, animationFrame(int(frame), 30.0, readback));
        inRecord_ = false;
        runner_.submit();
    }
    std::vector<float> result() {
        runner_.waitIdle();
        return renderer_.readAov(render::Aov::Beauty, uint64_t(kSteps - 2));
    }
    // Whether the last failure came from inside Renderer::record (the renderer stays usable).
    bool failedInRecord() const { return inRecord_; }
    void clearRecordFlag() { inRecord_ = false; }

private:
    vk::CommandRunner runner_;
    render::Renderer renderer_;
    bool inRecord_ = false;
};

std::vector<float> undisturbed(const render::RendererSettings& s) {
    ToolRun run(s);
    for (int i = 0; i < ToolRun::kSteps; ++i) run.step(i);
    return run.result();
}

float maxAbsDiff(const std::vector<float>& a, const std::vector<float>& b) {
    float m = 0.0f;
    for (size_t i = 0; i < a.size() && i < b.size(); ++i) m = std::max(m, std::fabs(a[i] - b[i]));
    return a.size() == b.size() ? m : INFINITY;
}

class ToolPathFaults : public FaultTest, public ::testing::WithParamInterface<frame::ScatterMethod> {};

TEST_P(ToolPathFaults, EveryAllocationFailureIsTypedLeakFreeAndRecoverable) {
    const render::RendererSettings s = settingsFor(GetParam());
    fault::arm(UINT64_MAX, VK_SUCCESS);  // counts without failing
    const std::vector<float> reference = undisturbed(s);
    const uint64_t total = fault::callsSinceArm();
    fault::disarm();
    ASSERT_GT(total, 20u);
    expectNoLiveObjects("after the undisturbed run");
    float peak = 0.0f;
    for (float v : reference) peak = std::max(peak, std::fabs(v));
    ASSERT_GT(peak, 0.0f);

    // The renderer's set-up does not depend on the method: Full sweeps it, the others start after it.
    fault::arm(UINT64_MAX, VK_SUCCESS);
    { ToolRun setupOnly(s); }
    const uint64_t setupCalls = fault::callsSinceArm();
    fault::disarm();
    ASSERT_LT(setupCalls, total);

    int recovered = 0;
    auto [first, last] = sweepRange(total);
    if (GetParam() != frame::ScatterMethod::Full) first = std::max(first, setupCalls + 1);
    for (uint64_t n = first; n <= last; n += sweepStride()) {
        const VkResult injected = n % 2 ? VK_ERROR_OUT_OF_DEVICE_MEMORY : VK_ERROR_OUT_OF_HOST_MEMORY;
        if (std::getenv("TAVS_FAULT_CALL")) std::fprintf(stderr, "failing call %llu\n", (unsigned long long)n);
        fault::arm(n, injected);
        bool caught = false;
        auto expectTyped = [&](const Error& e) {
            caught = true;
            EXPECT_EQ(e.kind(), ErrorKind::Vulkan) << "call " << n << ": " << e.what();
            EXPECT_EQ(e.vkResult(), int32_t(injected)) << "call " << n << ": " << e.what();
        };
        {
            std::optional<ToolRun> run;
            try {
                run.emplace(s);
            } catch (const Error& e) {
                expectTyped(e);
            }
            bool completed = run.has_value();
            int failedStep = -1;
            for (int i = 0; run && i < ToolRun::kSteps; ++i) {
                try {
                    run->step(i);
                } catch (const Error& e) {
                    expectTyped(e);
                    fault::disarm();
                    failedStep = i;
                    if (!run->failedInRecord()) {  // a failed submit: the tools give up (destroyed below)
                        completed = false;
                        break;
                    }
                    // The renderer stays usable: record the frame again and go on.
                    run->clearRecordFlag();
                    --i;
                }
            }
            fault::disarm();
            if (completed) {
                EXPECT_LE(maxAbsDiff(run->result(), reference), 1e-5f * peak)
                    << "call " << n << " (" << fault::firedCall() << ", step " << failedStep
                    << "): the run after the failure differs";
                ++recovered;
            }
        }
        EXPECT_TRUE(fault::fired()) << "call " << n << " of " << total << " was never reached";
        EXPECT_TRUE(caught) << "call " << n << " (" << fault::firedCall() << ") failed but no error reached the caller";
        expectNoLiveObjects("after failing call " + std::to_string(n) + " (" + fault::firedCall() + ")");
        expectNoNewValidationErrors();
        if (HasFailure()) break;  // the first broken call is the one to read
    }
    std::printf("failed calls %llu..%llu of %llu, %d of them recovered in Renderer::record\n",
                (unsigned long long)first, (unsigned long long)last, (unsigned long long)total, recovered);
    if (last == total) {
        EXPECT_GT(recovered, 0) << "no failure inside a frame was swept";
    }
}

INSTANTIATE_TEST_SUITE_P(Methods, ToolPathFaults, allScatterMethods(), scatterMethodParamName);

}  // namespace
}  // namespace tavs::test
