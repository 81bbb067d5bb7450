// The hardening suite's device: a headless lavapipe context (validation and synchronization validation
// on) whose entry points go through the fault injector, and a fixture that fails a test on any new
// validation error or on a tavs object still alive at its end.
#pragma once
#include <cstdint>
#include <string>
#include <utility>

#include <gtest/gtest.h>

#include "support/vk_fault_injector.h"
#include "vk/context.h"

namespace tavs::test {

vk::Context& faultContext();

// The calls a sweep over `total` calls fails: all of them, or those TAVS_FAULT_CALL names ("N" or
// "A-B", to debug one failure alone).
std::pair<uint64_t, uint64_t> sweepRange(uint64_t total);
// The step between failed calls: TAVS_FAULT_STRIDE (default 1, every call). `.ci/run` sets it to keep the
// suite within its time budget; a local run sweeps every call.
uint64_t sweepStride();

class FaultTest : public ::testing::Test {
public:
    // Fails the test naming every object created through the injector and not destroyed.
    static void expectNoLiveObjects(const std::string& when);

protected:
    void SetUp() override;
    void TearDown() override;
    // Fails the test if validation errors were reported since the last call (or SetUp).
    void expectNoNewValidationErrors();

private:
    uint32_t seenErrors_ = 0;
};

}  // namespace tavs::test
