// The public API's contract as a host sees it: status codes on bad input (nothing thrown, nothing
// recorded), version checks, and the calls that change a live pass (resize, setSettings) followed by
// frames that still work, all on the host's own validated device.
#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <string>
#include <unordered_map>
#include <vector>

#include <gtest/gtest.h>

#include "host_support.h"
#include "support/image_diff.h"

namespace tavs::test {
namespace {

class Api : public HostTest {};

TEST_F(Api, StatusNames) {
    EXPECT_STREQ(tavs::statusName(tavs::Status::Ok), "Ok");
    EXPECT_STREQ(tavs::statusName(tavs::Status::InvalidArgument), "InvalidArgument");
    EXPECT_STREQ(tavs::statusName(tavs::Status::DeviceLost), "DeviceLost");
    EXPECT_STREQ(tavs::statusName(static_cast<tavs::Status>(1234)), "Unknown");
}

TEST_F(Api, CreateRejectsNullHandlesAndBadParameters) {
    tavs::Settings settings;
    settings.width = 64;
    settings.height = 48;
    std::unique_ptr<tavs::VolumetricPass> pass;
    EXPECT_EQ(tavs::createPass(tavs::HostDevice{}, settings, &pass), tavs::Status::InvalidArgument);
    EXPECT_FALSE(pass);
    EXPECT_EQ(tavs::createPass(hostDevice().hostDevice(2), settings, nullptr), tavs::Status::InvalidArgument);
    tavs::HostDevice noDevice = hostDevice().hostDevice(2);
    noDevice.device = VK_NULL_HANDLE;
    EXPECT_EQ(tavs::createPass(noDevice, settings, &pass), tavs::Status::InvalidArgument);
    tavs::HostDevice frames = hostDevice().hostDevice(0);
    EXPECT_EQ(tavs::createPass(frames, settings, &pass), tavs::Status::InvalidArgument);
    tavs::Settings noSize;
    EXPECT_EQ(tavs::createPass(hostDevice().hostDevice(2), noSize, &pass), tavs::Status::InvalidArgument);
    EXPECT_FALSE(pass);
}

TEST_F(Api, CreateChecksTheHeaderVersion) {
    tavs::Settings settings;
    settings.width = 64;
    settings.height = 48;
    std::unique_ptr<tavs::VolumetricPass> pass;
    tavs::HostDevice hd = hostDevice().hostDevice(2);
    hd.headerVersion = TAVS_MAKE_VERSION(TAVS_VERSION_MAJOR + 1, 0, 0);
    EXPECT_EQ(tavs::createPass(hd, settings, &pass), tavs::Status::VersionMismatch);
    hd.headerVersion =
        TAVS_MAKE_VERSION(TAVS_VERSION_MAJOR, TAVS_VERSION_MINOR + 1, 0);  // a newer header than the library
    EXPECT_EQ(tavs::createPass(hd, settings, &pass), tavs::Status::VersionMismatch);
    EXPECT_FALSE(pass);
    hd.headerVersion =
        TAVS_MAKE_VERSION(TAVS_VERSION_MAJOR, TAVS_VERSION_MINOR, TAVS_VERSION_PATCH + 7);  // patch: compatible
    EXPECT_EQ(tavs::createPass(hd, settings, &pass), tavs::Status::Ok);
    EXPECT_TRUE(pass);
}

TEST_F(Api, RegisterMeshRejectsBadMeshes) {
    host::ExampleHost app(hostDevice(), hostScene(), hostOptions(32, 24, tavs::Method::Hybrid));
    const float positions[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
    const uint32_t indices[3] = {0, 1, 2}, outOfRange[3] = {0, 1, 3};
    tavs::MeshDesc desc{positions, 3, indices, 3};
    tavs::MeshId id = 0;
    EXPECT_EQ(app.pass().registerMesh(desc, nullptr), tavs::Status::InvalidArgument);
    tavs::MeshDesc bad = desc;
    bad.indices = outOfRange;
    EXPECT_EQ(app.pass().registerMesh(bad, &id), tavs::Status::InvalidArgument);
    bad = desc;
    bad.indexCount = 2;
    EXPECT_EQ(app.pass().registerMesh(bad, &id), tavs::Status::InvalidArgument);
    EXPECT_EQ(app.pass().registerMesh(desc, &id), tavs::Status::Ok);
    EXPECT_EQ(id, tavs::MeshId(hostScene().primitives.size()));  // ids follow registration order
}

TEST_F(Api, RecordRejectsBadFramesAndRecovers) {
    host::ExampleHost app(hostDevice(), hostScene(), hostOptions(32, 24, tavs::Method::Temporal));
    tavs::FrameInputs in = app.inputs(0.0);
    std::vector<tavs::Instance> instances(in.instances, in.instances + in.instanceCount);
    instances.back().mesh = 999;  // never registered
    tavs::FrameInputs unknown = in;
    unknown.instances = instances.data();
    EXPECT_EQ(app.frame(unknown), tavs::Status::InvalidArgument);
    tavs::FrameInputs badMedium = app.inputs(0.0);
    badMedium.medium.g = 1.0f;
    EXPECT_EQ(app.frame(badMedium), tavs::Status::InvalidArgument);
    tavs::FrameInputs badLight = app.inputs(0.0);
    badLight.light.outerConeAngle = badLight.light.innerConeAngle;
    EXPECT_EQ(app.frame(badLight), tavs::Status::InvalidArgument);
    tavs::FrameInputs nullInstances = app.inputs(0.0);
    nullInstances.instances = nullptr;
    EXPECT_EQ(app.frame(nullInstances), tavs::Status::InvalidArgument);
    tavs::FrameOutputs out;
    EXPECT_EQ(app.pass().record(VK_NULL_HANDLE, app.inputs(0.0), &out), tavs::Status::InvalidArgument);
    // Nothing was recorded by the failed calls: the next frame is a normal one.
    ASSERT_EQ(app.frame(0.0), tavs::Status::Ok);
    EXPECT_GT(rgbPeak(app.readScatter()), 0.0f);
}

TEST_F(Api, NoScatteringGivesAZeroImage) {
    host::ExampleHost app(hostDevice(), hostScene(), hostOptions(32, 24, tavs::Method::Hybrid));
    ASSERT_EQ(app.frame(0.0), tavs::Status::Ok);  // a lit frame first: the image must not keep it
    ASSERT_GT(rgbPeak(app.readScatter()), 0.0f);
    tavs::FrameInputs in = app.inputs(1.0 / 30.0);
    std::fill(std::begin(in.medium.sigmaS), std::end(in.medium.sigmaS), 0.0f);
    ASSERT_EQ(app.frame(in), tavs::Status::Ok);
    const std::vector<float> scatter = app.readScatter();
    EXPECT_EQ(rgbPeak(scatter), 0.0f);
    EXPECT_TRUE(std::all_of(scatter.begin(), scatter.end(), [](float v) { return v == 0.0f || v == 1.0f; }))
        << "RGB must be 0 (alpha may be 1)";
}

TEST_F(Api, ResizeThenRecord) {
    host::ExampleHost app(hostDevice(), hostScene(), hostOptions(32, 24, tavs::Method::Temporal));
    ASSERT_EQ(app.frame(0.0), tavs::Status::Ok);
    EXPECT_EQ(app.pass().resize(0, 24), tavs::Status::InvalidArgument);
    ASSERT_EQ(app.resize(48, 40), tavs::Status::Ok);
    ASSERT_EQ(app.frame(1.0 / 30.0), tavs::Status::Ok);
    ASSERT_EQ(app.frame(2.0 / 30.0), tavs::Status::Ok);
    const std::vector<float> scatter = app.readScatter();
    EXPECT_EQ(scatter.size(), size_t(48) * 40 * 4);
    EXPECT_GT(rgbPeak(scatter), 0.0f);
}

TEST_F(Api, SetSettingsChangesTheMethod) {
    host::ExampleHost app(hostDevice(), hostScene(), hostOptions(32, 24, tavs::Method::Hybrid));
    ASSERT_EQ(app.frame(0.0), tavs::Status::Ok);
    const std::vector<float> hybrid = app.readScatter();
    tavs::Settings s;
    s.width = 32;
    s.height = 24;
    s.method = tavs::Method::Full;
    s.steps = 0;
    EXPECT_EQ(app.pass().setSettings(s), tavs::Status::InvalidArgument);  // validated before anything changes
    s.steps = 64;
    ASSERT_EQ(app.pass().setSettings(s), tavs::Status::Ok);
    ASSERT_EQ(app.frame(0.0), tavs::Status::Ok);  // the meshes survive the rebuild
    const std::vector<float> full = app.readScatter();
    const ImageDiff d = diffAgainst(full, hybrid);
    ASSERT_GT(d.peak, 0.0f);
    EXPECT_LT(d.worst / d.peak, 0.05f) << "full and hybrid marching estimate the same integral";
    s.method = tavs::Method::Temporal;
    ASSERT_EQ(app.pass().setSettings(s), tavs::Status::Ok);
    tavs::FrameOutputs out;
    ASSERT_EQ(app.frame(0.0, &out), tavs::Status::Ok);
    EXPECT_STREQ(out.temporalMode, "full") << "a new temporal pass has no history";
    ASSERT_EQ(app.frame(0.0, &out), tavs::Status::Ok);
    EXPECT_STREQ(out.temporalMode, "reused") << "nothing moved (same time)";
}

TEST_F(Api, LastTimingsReportsPasses) {
    host::ExampleHost app(hostDevice(), hostScene(), hostOptions(32, 24, tavs::Method::Hybrid));
    uint32_t count = 7;
    EXPECT_EQ(app.pass().lastTimings(nullptr, 0, nullptr), tavs::Status::InvalidArgument);
    ASSERT_EQ(app.pass().lastTimings(nullptr, 0, &count), tavs::Status::Ok);
    EXPECT_EQ(count, 0u) << "no frame has finished yet";
    for (int k = 0; k < 3; ++k) ASSERT_EQ(app.frame(double(k) / 30.0), tavs::Status::Ok);
    app.readScatter();  // waits for the device
    ASSERT_EQ(app.pass().lastTimings(nullptr, 0, &count), tavs::Status::Ok);
    ASSERT_GT(count, 0u);
    std::vector<tavs::PassTiming> t(count);
    uint32_t n = 0;
    ASSERT_EQ(app.pass().lastTimings(t.data(), count, &n), tavs::Status::Ok);
    EXPECT_EQ(n, count);
    bool scatter = false;
    for (const auto& p : t) {
        EXPECT_GE(p.milliseconds, 0.0) << p.name;
        scatter = scatter || std::string(p.name).find("scatter") != std::string::npos;
    }
    EXPECT_TRUE(scatter) << "a scatter pass is timed";
    uint32_t few = 0;
    ASSERT_EQ(app.pass().lastTimings(t.data(), 1, &few), tavs::Status::Ok);
    EXPECT_EQ(few, count) << "count is the total even when capacity is smaller";
}

// The host's frame transitions its depth image from the layout it believes it is in (ExampleHost::frame),
// so a layout tavs did not restore (or misreported) is a validation error on the next frame (HostTest).
TEST_F(Api, DepthLayoutIsRestoredOrReported) {
    host::ExampleHost app(hostDevice(), hostScene(), hostOptions(32, 24, tavs::Method::Temporal));
    tavs::FrameOutputs out;
    ASSERT_EQ(app.frame(0.0, &out), tavs::Status::Ok);
    EXPECT_EQ(out.depthLayout, VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL);
    ASSERT_EQ(app.frame(1.0 / 30.0, &out), tavs::Status::Ok);
    tavs::FrameInputs keep = app.inputs(2.0 / 30.0);
    keep.depth.restoreLayout = false;
    ASSERT_EQ(app.frame(keep, &out), tavs::Status::Ok);
    EXPECT_EQ(out.depthLayout, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
    EXPECT_EQ(app.depthLayout(), VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
    ASSERT_EQ(app.frame(3.0 / 30.0, &out), tavs::Status::Ok);  // the host starts from the reported layout
    EXPECT_EQ(out.depthLayout, VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL);
    app.readScatter();
}

}  // namespace
}  // namespace tavs::test

namespace tavs::test {
namespace {

// Host allocation callbacks that count and forward to malloc: every allocation tavs makes through them
// must be freed through them by the time the pass is destroyed.
struct CountingAllocator {
    int allocations = 0, frees = 0, live = 0;
    std::unordered_map<void*, size_t> sizes;
    static void* VKAPI_PTR alloc(void* user, size_t size, size_t align, VkSystemAllocationScope) {
        auto* self = static_cast<CountingAllocator*>(user);
        void* p = nullptr;
        if (posix_memalign(&p, std::max(align, sizeof(void*)), size) != 0) return nullptr;
        ++self->allocations;
        ++self->live;
        self->sizes[p] = size;
        return p;
    }
    static void* VKAPI_PTR realloc(void* user, void* old, size_t size, size_t align, VkSystemAllocationScope scope) {
        if (!old) return alloc(user, size, align, scope);
        if (size == 0) {
            freeFn(user, old);
            return nullptr;
        }
        void* p = alloc(user, size, align, scope);
        if (!p) return nullptr;
        auto* self = static_cast<CountingAllocator*>(user);
        std::memcpy(p, old, std::min(size, self->sizes[old]));
        freeFn(user, old);
        return p;
    }
    static void VKAPI_PTR freeFn(void* user, void* p) {
        if (!p) return;
        auto* self = static_cast<CountingAllocator*>(user);
        ++self->frees;
        --self->live;
        self->sizes.erase(p);
        std::free(p);
    }
    VkAllocationCallbacks callbacks() {
        VkAllocationCallbacks cb{};
        cb.pUserData = this;
        cb.pfnAllocation = &alloc;
        cb.pfnReallocation = &realloc;
        cb.pfnFree = &freeFn;
        return cb;
    }
};

TEST_F(Api, AllocatorCallbacksSeeEveryAllocation) {
    CountingAllocator counter;
    const VkAllocationCallbacks cb = counter.callbacks();
    {
        host::HostOptions o = hostOptions(32, 24, tavs::Method::Temporal);
        o.allocator = &cb;
        host::ExampleHost app(hostDevice(), hostScene(), o);
        ASSERT_EQ(app.frame(0.0), tavs::Status::Ok);
        ASSERT_EQ(app.frame(1.0 / 30.0), tavs::Status::Ok);
        app.readScatter();
    }
    EXPECT_GT(counter.allocations, 0) << "tavs created its objects without the host's callbacks";
    EXPECT_EQ(counter.live, 0) << counter.allocations << " allocations, " << counter.frees << " frees";
}

}  // namespace
}  // namespace tavs::test
