// Every pass the host path runs reports the stage it belongs to (PassTiming::stage), for each method,
// with tavs's own and the host's shadow map, and with the mask view exported.
#include <cstring>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "host_support.h"

namespace tavs::test {
namespace {

class HostStages : public HostTest {};

std::vector<tavs::PassTiming> timingsAfterFrames(host::ExampleHost& app, int frames) {
    for (int k = 0; k < frames; ++k) EXPECT_EQ(app.frame(double(k) / 30.0), tavs::Status::Ok);
    app.readScatter();  // waits for the device
    uint32_t count = 0;
    EXPECT_EQ(app.pass().lastTimings(nullptr, 0, &count), tavs::Status::Ok);
    std::vector<tavs::PassTiming> t(count);
    EXPECT_EQ(app.pass().lastTimings(t.data(), count, &count), tavs::Status::Ok);
    return t;
}

TEST_F(HostStages, EveryHostPassHasAStage) {
    const std::set<std::string> stages = {"upload", "shadow", "surface", "volumes",
                                          "mask",   "march",  "combine", "readback"};
    std::set<std::string> seen;
    for (tavs::Method method : {tavs::Method::Full, tavs::Method::Hybrid, tavs::Method::Temporal})
        for (host::ShadowSource shadow : {host::ShadowSource::Tavs, host::ShadowSource::Host}) {
            SCOPED_TRACE("method " + std::to_string(int(method)) + ", shadow " + std::to_string(int(shadow)));
            host::HostOptions o = hostOptions(32, 24, method);
            o.shadow = shadow;
            o.settings.exportMask = method == tavs::Method::Temporal;
            host::ExampleHost app(hostDevice(), hostScene(), o);
            const auto timings = timingsAfterFrames(app, 3);
            ASSERT_FALSE(timings.empty());
            for (const auto& p : timings) {
                EXPECT_TRUE(stages.count(p.stage)) << p.name << " has stage '" << p.stage << "'";
                seen.insert(std::string(p.name) + ":" + p.stage);
            }
        }
    // A few passes whose stage is fixed by docs/profiling.md.
    for (const char* expected : {"depth_to_distance:surface", "shadow_volumes:volumes", "publish_scatter:combine",
                                 "mask_view:mask", "publish_mask:combine", "shadow_map:shadow"})
        EXPECT_TRUE(seen.count(expected)) << expected;
}

// A host built against the 0.2 header knows PassTiming without `stage`: the library must fill an array of
// that shorter struct, element by element at its stride, and write nothing past its end.
TEST_F(HostStages, AnOlderHeaderGetsTheShorterPassTiming) {
    struct PassTiming02 {
        char name[32];
        double milliseconds;
    };
    static_assert(sizeof(PassTiming02) < sizeof(tavs::PassTiming));
    const host::HostOptions o =
        olderHeaderOptions(hostOptions(32, 24, tavs::Method::Hybrid), TAVS_MAKE_VERSION(0, 2, 0));
    host::ExampleHost app(hostDevice(), hostScene(), o);
    const std::vector<tavs::PassTiming> current = [&] {
        host::HostOptions now = hostOptions(32, 24, tavs::Method::Hybrid);
        host::ExampleHost reference(hostDevice(), hostScene(), now);
        return timingsAfterFrames(reference, 2);
    }();
    for (int k = 0; k < 2; ++k) ASSERT_EQ(app.frame(double(k) / 30.0), tavs::Status::Ok);
    app.readScatter();
    uint32_t count = 0;
    ASSERT_EQ(app.pass().lastTimings(nullptr, 0, &count), tavs::Status::Ok);
    ASSERT_EQ(count, current.size());
    std::vector<PassTiming02> old(count + 1);
    std::memset(&old[count], 0x5a, sizeof(PassTiming02));  // a guard element after the array
    ASSERT_EQ(app.pass().lastTimings(reinterpret_cast<tavs::PassTiming*>(old.data()), count, &count), tavs::Status::Ok);
    for (uint32_t i = 0; i < count; ++i) EXPECT_STREQ(old[i].name, current[i].name) << "element " << i;
    const auto* guard = reinterpret_cast<const unsigned char*>(&old[count]);
    for (size_t b = 0; b < sizeof(PassTiming02); ++b) ASSERT_EQ(guard[b], 0x5a) << "written past the array, byte " << b;
}

}  // namespace
}  // namespace tavs::test
