// Every pass the host path runs reports the stage it belongs to (PassTiming::stage), for each method,
// with tavs's own and the host's shadow map, and with the mask view exported.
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

}  // namespace
}  // namespace tavs::test
