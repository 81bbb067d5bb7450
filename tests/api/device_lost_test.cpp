// A lost device is reported, not retried: the host hands tavs a vkGetDeviceProcAddr whose
// vkGetQueryPoolResults (tavs reads its timestamp and coverage queries with it every frame) starts
// returning VK_ERROR_DEVICE_LOST. The call that meets it returns Status::DeviceLost, and every later
// call returns DeviceLost at once without calling into the device again.
#include <atomic>
#include <cstring>

#include <gtest/gtest.h>

#include "host_support.h"

namespace tavs::test {
namespace {

PFN_vkGetDeviceProcAddr realGetDeviceProcAddr = nullptr;
PFN_vkGetQueryPoolResults realGetQueryPoolResults = nullptr;
std::atomic<bool> lose{false};
std::atomic<int> lostCalls{0};

VKAPI_ATTR VkResult VKAPI_CALL getQueryPoolResults(VkDevice device, VkQueryPool pool, uint32_t first, uint32_t count,
                                                   size_t size, void* data, VkDeviceSize stride,
                                                   VkQueryResultFlags flags) {
    if (lose) {
        ++lostCalls;
        return VK_ERROR_DEVICE_LOST;
    }
    return realGetQueryPoolResults(device, pool, first, count, size, data, stride, flags);
}

VKAPI_ATTR PFN_vkVoidFunction VKAPI_CALL getDeviceProcAddr(VkDevice device, const char* name) {
    if (std::strcmp(name, "vkGetQueryPoolResults") == 0) {
        realGetQueryPoolResults = reinterpret_cast<PFN_vkGetQueryPoolResults>(realGetDeviceProcAddr(device, name));
        return reinterpret_cast<PFN_vkVoidFunction>(&getQueryPoolResults);
    }
    return realGetDeviceProcAddr(device, name);
}

class DeviceLost : public HostTest {
protected:
    void TearDown() override {
        lose = false;
        HostTest::TearDown();
    }
};

TEST_F(DeviceLost, IsReportedOnceAndNeverRetried) {
    realGetDeviceProcAddr = hostDevice().hostDevice(2).getDeviceProcAddr;
    ASSERT_NE(realGetDeviceProcAddr, nullptr);
    host::HostOptions o = hostOptions(64, 48, tavs::Method::Temporal);
    o.getDeviceProcAddr = &getDeviceProcAddr;
    host::ExampleHost app(hostDevice(), hostScene(), o);
    for (int k = 0; k < 3; ++k) ASSERT_EQ(app.frame(double(k) / 30.0), tavs::Status::Ok);
    app.readScatter();  // every query of those frames is available: the next read happens in the next call
    tavs::PassTiming timings[32];
    uint32_t count = 0;
    ASSERT_EQ(app.pass().lastTimings(timings, 32, &count), tavs::Status::Ok);
    EXPECT_GT(count, 0u);

    lose = true;
    lostCalls = 0;
    // The first call that reads a query meets the loss (the frame's coverage query, or the timings).
    tavs::Status first = app.frame(3.0 / 30.0);
    if (first == tavs::Status::Ok) first = app.pass().lastTimings(timings, 32, &count);
    EXPECT_EQ(first, tavs::Status::DeviceLost);
    EXPECT_EQ(lostCalls.load(), 1) << "the lost result was retried";
    // From then on nothing touches the device.
    EXPECT_EQ(app.frame(4.0 / 30.0), tavs::Status::DeviceLost);
    EXPECT_EQ(app.pass().lastTimings(timings, 32, &count), tavs::Status::DeviceLost);
    tavs::Settings s = o.settings;
    s.width = 64;
    s.height = 48;
    EXPECT_EQ(app.pass().setSettings(s), tavs::Status::DeviceLost);
    EXPECT_EQ(app.pass().resize(32, 32), tavs::Status::DeviceLost);
    float positions[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
    uint32_t indices[3] = {0, 1, 2};
    tavs::MeshDesc mesh{positions, 3, indices, 3};
    tavs::MeshId id = 0;
    EXPECT_EQ(app.pass().registerMesh(mesh, &id), tavs::Status::DeviceLost);
    EXPECT_EQ(lostCalls.load(), 1) << "a call after the loss went to the device";
    lose = false;
}

}  // namespace
}  // namespace tavs::test
