// Allocation-failure injection on tavs-render as a user runs it: the fault layer (support/vk_fault_layer.cpp)
// fails the Nth fallible Vulkan call of the process, for every N a short temporal run reaches (or every
// TAVS_FAULT_STRIDE-th). Each run must exit 1 with one error line on stderr, "tavs-render: error: ...",
// naming the Vulkan call and its result; write no output file; and destroy every Vulkan object it
// created before the device (the layer counts them at vkDestroyDevice).
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "badinput/run_process.h"
#include "hardening/fault_context.h"

namespace tavs::test {
namespace {

namespace fs = std::filesystem;

struct LayerReport {
    bool read = false;
    uint64_t calls = 0;
    bool fired = false;
    std::string call;
    size_t live = 0;
};

LayerReport readReport(const fs::path& file) {
    LayerReport r;
    std::ifstream in(file);
    std::string calls, fired, call, live;
    in >> calls >> r.calls >> fired >> r.fired >> call >> r.call >> live >> r.live;
    r.read = bool(in) && calls == "calls" && live == "live";
    return r;
}

std::vector<std::string> lines(const std::string& text) {
    std::vector<std::string> out;
    std::istringstream in(text);
    for (std::string l; std::getline(in, l);)
        if (!l.empty()) out.push_back(l);
    return out;
}

class RenderCliFaults : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() / ("tavs_render_faults_" + std::to_string(getpid()));
        fs::remove_all(dir_);
        fs::create_directories(dir_);
        ASSERT_TRUE(fs::exists(renderBinary())) << renderBinary() << " not built";
        ASSERT_TRUE(fs::exists(TAVS_FAULT_LAYER_DIR "/VkLayer_tavs_fault.json")) << "fault layer manifest missing";
        setenv("VK_ADD_LAYER_PATH", TAVS_FAULT_LAYER_DIR, 1);
        setenv("VK_INSTANCE_LAYERS", "VK_LAYER_TAVS_fault_injection", 1);
        setenv("TAVS_FAULT_LAYER_REPORT", (dir_ / "report.txt").c_str(), 1);
    }
    void TearDown() override {
        for (const char* v :
             {"VK_ADD_LAYER_PATH", "VK_INSTANCE_LAYERS", "TAVS_FAULT_LAYER_REPORT", "TAVS_FAULT_LAYER_CALL"})
            unsetenv(v);
        fs::remove_all(dir_);
    }
    // One run failing call n (0: none), into a fresh output folder.
    ProcessResult run(uint64_t n, LayerReport* report) {
        fs::remove_all(dir_ / "out");
        fs::remove(dir_ / "report.txt");
        setenv("TAVS_FAULT_LAYER_CALL", std::to_string(n).c_str(), 1);
        ProcessResult r = runProcess(renderBinary(), {"--size", "24x16", "--frames", "3", "--method", "temporal",
                                                      "--steps", "16", "--shadow-map", "128", "--aov", "beauty,scatter",
                                                      "--out", (dir_ / "out").string(), "--quiet"});
        *report = readReport(dir_ / "report.txt");
        return r;
    }
    std::vector<std::string> outputFiles() const { return filesUnder(dir_ / "out"); }
    fs::path dir_;
};

TEST_F(RenderCliFaults, EveryFailedCallExitsOneWithOneLineAndNoOutput) {
    LayerReport clean;
    const ProcessResult ok = run(0, &clean);
    ASSERT_EQ(ok.exitCode, 0) << ok.err;
    ASSERT_TRUE(clean.read) << "the fault layer wrote no report: was it loaded?\n" << ok.err;
    EXPECT_EQ(clean.live, 0u) << "objects alive at vkDestroyDevice after a clean run";
    EXPECT_FALSE(outputFiles().empty());
    const uint64_t total = clean.calls;
    ASSERT_GT(total, 50u);
    const auto [first, last] = sweepRange(total);
    for (uint64_t n = first; n <= last; n += sweepStride()) {
        LayerReport rep;
        const ProcessResult r = run(n, &rep);
        const std::string where = "call " + std::to_string(n) + " of " + std::to_string(total) + " (" + rep.call + ")";
        ASSERT_TRUE(rep.read) << where << ": no report (the device was never destroyed?)\n" << r.err;
        EXPECT_TRUE(rep.fired) << where << " was never reached";
        EXPECT_EQ(r.exitCode, 1) << where << "\n" << r.err;
        // stderr: the device line the context prints once the device exists, then the error.
        std::vector<std::string> err = lines(r.err);
        std::erase_if(err, [](const std::string& l) { return l.rfind("tavs: device ", 0) == 0; });
        ASSERT_EQ(err.size(), 1u) << where << ": one error line and nothing else on stderr:\n" << r.err;
        EXPECT_EQ(err[0].rfind("tavs-render: error: ", 0), 0u) << where << ": " << err[0];
        EXPECT_NE(err[0].find(rep.call), std::string::npos) << where << ": the line names the call: " << err[0];
        EXPECT_NE(err[0].find("VK_ERROR_OUT_OF_"), std::string::npos) << where << ": the line names the result";
        EXPECT_TRUE(outputFiles().empty()) << where << ": partial output in " << (dir_ / "out");
        EXPECT_EQ(rep.live, 0u) << where << ": Vulkan objects alive at vkDestroyDevice";
        if (HasFailure()) break;
    }
    std::printf("failed calls %llu..%llu of %llu (every %llu)\n", (unsigned long long)first, (unsigned long long)last,
                (unsigned long long)total, (unsigned long long)sweepStride());
}

}  // namespace
}  // namespace tavs::test
