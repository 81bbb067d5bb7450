#include "hardening/fault_context.h"

#include <algorithm>
#include <cstdlib>

namespace tavs::test {

vk::Context& faultContext() {
    static std::unique_ptr<vk::Context> ctx = [] {
        vk::HeadlessOptions o;
        o.validation = vk::HeadlessOptions::defaultValidation();
        o.getDeviceProcAddr = fault::getDeviceProcAddr();
        return vk::Context::createHeadless(o);
    }();
    return *ctx;
}

std::pair<uint64_t, uint64_t> sweepRange(uint64_t total) {
    if (const char* only = std::getenv("TAVS_FAULT_CALL")) {
        char* end = nullptr;
        const uint64_t first = std::strtoull(only, &end, 10);
        const uint64_t last = *end == '-' ? std::min<uint64_t>(total, std::strtoull(end + 1, nullptr, 10)) : first;
        return {first, last};
    }
    return {1, total};
}

uint64_t sweepStride() {
    const char* s = std::getenv("TAVS_FAULT_STRIDE");
    const uint64_t v = s ? std::strtoull(s, nullptr, 10) : 1;
    return v == 0 ? 1 : v;
}

void FaultTest::SetUp() {
    vk::Context& ctx = faultContext();
    if (std::getenv("TAVS_VALIDATION") && std::string(std::getenv("TAVS_VALIDATION")) != "0") {
        ASSERT_TRUE(ctx.validationEnabled()) << "validation was requested but the layer is not active";
    }
    seenErrors_ = ctx.validationErrorCount();
    fault::disarm();
    expectNoLiveObjects("at the start of the test");
}

void FaultTest::TearDown() {
    fault::disarm();
    expectNoNewValidationErrors();
    expectNoLiveObjects("at the end of the test");
}

void FaultTest::expectNoNewValidationErrors() {
    const uint32_t now = faultContext().validationErrorCount();
    EXPECT_EQ(now, seenErrors_) << "Vulkan validation errors were reported (see stderr)";
    seenErrors_ = now;
}

void FaultTest::expectNoLiveObjects(const std::string& when) {
    const auto live = fault::liveObjects();
    std::string list;
    for (size_t i = 0; i < live.size() && i < 8; ++i) list += "\n  " + live[i];
    EXPECT_TRUE(live.empty()) << live.size() << " Vulkan objects alive " << when << ":" << list;
}

}  // namespace tavs::test
