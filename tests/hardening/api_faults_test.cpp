// Allocation-failure injection on the host API path: the host hands tavs a vkGetDeviceProcAddr that
// goes through the fault injector, and for every N the Nth fallible Vulkan call tavs makes fails with
// an out-of-memory result, first over createPass + registerMesh, then over a few frames (a moving
// object, a resize, a settings change) recorded into the host's command buffers. Every failed call
// returns Status::OutOfMemory; createPass leaves *pass null; nothing crashes; validation (on the host's
// device, which runs tavs's commands) stays clean; no Vulkan object tavs created outlives the pass; and
// after a failed record(), resize() or setSettings() the pass is usable: the call is made again and the
// run ends on the image an undisturbed run gives.
#include <cmath>
#include <cstdio>
#include <optional>
#include <vector>

#include <gtest/gtest.h>

#include "api/host_support.h"
#include "hardening/fault_context.h"
#include "host_renderer.h"

namespace tavs::test {
namespace {

constexpr uint32_t kWidth = 48, kHeight = 36;

host::HostOptions faultOptions(tavs::Method method) {
    host::HostOptions o = hostOptions(kWidth, kHeight, method);
    o.settings.steps = 16;
    o.settings.shadowMapSize = 128;
    o.shadow = host::ShadowSource::Tavs;
    o.getDeviceProcAddr = fault::getDeviceProcAddr();
    return o;
}

// The steps after the host is set up; each returns tavs's status: frames, resize, a frame, and with
// the temporal method setSettings and a frame (setSettings rebuilds the renderer the same way for every
// method, so one method sweeps it).
constexpr int kFrames = 4;
int stepCount(tavs::Method method) { return method == tavs::Method::Temporal ? kFrames + 4 : kFrames + 2; }

tavs::Status step(host::ExampleHost& app, const host::HostOptions& o, int i) {
    if (i == kFrames) return app.resize(kWidth / 2, kHeight / 2);
    if (i == kFrames + 2) {
        tavs::Settings s = o.settings;
        s.width = kWidth / 2;
        s.height = kHeight / 2;
        s.steps = 24;
        return app.pass().setSettings(s);
    }
    return app.frame(double(i) / 30.0);
}

class ApiFaults : public HostTest {
protected:
    void SetUp() override {
        HostTest::SetUp();
        fault::setRealGetDeviceProcAddr(hostDevice().hostDevice(2).getDeviceProcAddr);
        fault::disarm();
        FaultTest::expectNoLiveObjects("at the start of the test");
    }
    void TearDown() override {
        fault::disarm();
        FaultTest::expectNoLiveObjects("at the end of the test");
        HostTest::TearDown();
    }
    void expectNoNewHostValidationErrors(uint64_t n) {
        EXPECT_EQ(hostDevice().validationErrors(), errorsAtStart_)
            << "call " << n << " (" << fault::firedCall() << "): validation errors on the host's device";
    }
};

// The undisturbed run's final scatter image.
std::vector<float> undisturbed(const host::HostOptions& o) {
    host::ExampleHost app(hostDevice(), hostScene(), o);
    for (int i = 0; i < stepCount(o.settings.method); ++i) EXPECT_EQ(step(app, o, i), tavs::Status::Ok);
    return app.readScatter();
}

float maxAbsDiff(const std::vector<float>& a, const std::vector<float>& b) {
    if (a.size() != b.size()) return INFINITY;
    float m = 0.0f;
    for (size_t i = 0; i < a.size(); ++i) m = std::max(m, std::fabs(a[i] - b[i]));
    return m;
}

class ApiFrameFaults : public ApiFaults, public ::testing::WithParamInterface<tavs::Method> {};

// The pass's set-up does not depend on the method.
TEST_F(ApiFaults, CreatePassAndRegisterMeshFailCleanly) {
    host::HostOptions o = faultOptions(tavs::Method::Temporal);
    tavs::HostDevice hd = hostDevice().hostDevice(o.framesInFlight);
    hd.getDeviceProcAddr = fault::getDeviceProcAddr();
    tavs::Settings settings = o.settings;
    settings.width = kWidth;
    settings.height = kHeight;
    auto createAndRegister = [&](std::unique_ptr<tavs::VolumetricPass>* pass) {
        tavs::Status s = tavs::createPass(hd, settings, pass);
        if (s != tavs::Status::Ok) return s;
        for (const auto& p : hostScene().primitives) {
            tavs::MeshDesc desc{p.positions.data(), uint32_t(p.positions.size() / 3), p.indices.data(),
                                uint32_t(p.indices.size())};
            tavs::MeshId id = 0;
            s = (*pass)->registerMesh(desc, &id);
            if (s != tavs::Status::Ok) return s;
        }
        return s;
    };
    fault::arm(UINT64_MAX, VK_SUCCESS);
    {
        std::unique_ptr<tavs::VolumetricPass> pass;
        ASSERT_EQ(createAndRegister(&pass), tavs::Status::Ok);
    }
    const uint64_t total = fault::callsSinceArm();
    fault::disarm();
    ASSERT_GT(total, 20u);
    const auto [first, last] = sweepRange(total);
    for (uint64_t n = first; n <= last; n += sweepStride()) {
        fault::arm(n, n % 2 ? VK_ERROR_OUT_OF_DEVICE_MEMORY : VK_ERROR_OUT_OF_HOST_MEMORY);
        {
            std::unique_ptr<tavs::VolumetricPass> pass;
            const tavs::Status s = createAndRegister(&pass);
            EXPECT_TRUE(fault::fired()) << "call " << n << " of " << total << " was never reached";
            EXPECT_EQ(s, tavs::Status::OutOfMemory) << "call " << n << " (" << fault::firedCall() << ")";
            if (pass) {  // registerMesh failed: the pass takes the mesh when asked again
                fault::disarm();
                const auto& p = hostScene().primitives.back();
                tavs::MeshDesc desc{p.positions.data(), uint32_t(p.positions.size() / 3), p.indices.data(),
                                    uint32_t(p.indices.size())};
                tavs::MeshId id = 0;
                EXPECT_EQ(pass->registerMesh(desc, &id), tavs::Status::Ok) << "call " << n;
            }
        }
        fault::disarm();
        FaultTest::expectNoLiveObjects("after failing call " + std::to_string(n) + " (" + fault::firedCall() + ")");
        expectNoNewHostValidationErrors(n);
        if (HasFailure()) break;
    }
    std::printf("failed calls %llu..%llu of %llu\n", (unsigned long long)first, (unsigned long long)last,
                (unsigned long long)total);
}

TEST_P(ApiFrameFaults, FrameResizeAndSettingsFailuresLeaveThePassUsable) {
    const host::HostOptions o = faultOptions(GetParam());
    const std::vector<float> reference = undisturbed(o);
    float peak = 0.0f;
    for (float v : reference) peak = std::max(peak, std::fabs(v));
    ASSERT_GT(peak, 0.0f);
    // The calls of the steps alone (the host's set-up is swept by the test above).
    uint64_t total = 0;
    {
        host::ExampleHost app(hostDevice(), hostScene(), o);
        fault::arm(UINT64_MAX, VK_SUCCESS);
        for (int i = 0; i < stepCount(o.settings.method); ++i) ASSERT_EQ(step(app, o, i), tavs::Status::Ok);
        total = fault::callsSinceArm();
        fault::disarm();
    }
    ASSERT_GT(total, 5u);
    const auto [first, last] = sweepRange(total);
    for (uint64_t n = first; n <= last; n += sweepStride()) {
        {
            host::ExampleHost app(hostDevice(), hostScene(), o);
            fault::arm(n, n % 2 ? VK_ERROR_OUT_OF_DEVICE_MEMORY : VK_ERROR_OUT_OF_HOST_MEMORY);
            int failures = 0;
            for (int i = 0; i < stepCount(o.settings.method); ++i) {
                const tavs::Status s = step(app, o, i);
                if (s == tavs::Status::Ok) continue;
                EXPECT_EQ(s, tavs::Status::OutOfMemory) << "call " << n << " (" << fault::firedCall() << ")";
                fault::disarm();
                if (++failures > 1) break;
                --i;  // the pass stays usable: make the same call again
            }
            EXPECT_TRUE(fault::fired()) << "call " << n << " of " << total << " was never reached";
            EXPECT_EQ(failures, 1) << "call " << n << " (" << fault::firedCall() << ")";
            fault::disarm();
            EXPECT_LE(maxAbsDiff(app.readScatter(), reference), 1e-5f * peak)
                << "call " << n << " (" << fault::firedCall() << "): the run after the failure differs";
        }
        FaultTest::expectNoLiveObjects("after failing call " + std::to_string(n) + " (" + fault::firedCall() + ")");
        expectNoNewHostValidationErrors(n);
        if (HasFailure()) break;
    }
    std::printf("failed calls %llu..%llu of %llu\n", (unsigned long long)first, (unsigned long long)last,
                (unsigned long long)total);
}

INSTANTIATE_TEST_SUITE_P(Methods, ApiFrameFaults,
                         ::testing::Values(tavs::Method::Full, tavs::Method::Hybrid, tavs::Method::Temporal),
                         [](const ::testing::TestParamInfo<tavs::Method>& p) {
                             switch (p.param) {
                                 case tavs::Method::Full: return std::string("Full");
                                 case tavs::Method::Hybrid: return std::string("Hybrid");
                                 default: return std::string("Temporal");
                             }
                         });

}  // namespace
}  // namespace tavs::test
