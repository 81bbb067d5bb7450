// tavs-render --capture-frame: without RenderDoc it says in one line how to launch it and renders anyway;
// under `renderdoccmd capture` (when installed) the frame's .rdc appears, or the test is skipped with
// the reason when RenderDoc cannot run tavs on lavapipe (docs/profiling.md, "RenderDoc").
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "badinput/run_process.h"
#include "support/gpu_test.h"

namespace tavs::test {
namespace {

namespace fs = std::filesystem;

fs::path freshDir(const std::string& name) {
    const fs::path dir = fs::path(::testing::TempDir()) / ("tavs_capture_" + name);
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

std::string onPath(const std::string& program) {
    const char* path = std::getenv("PATH");
    std::string dirs = path ? path : "/usr/bin";
    for (size_t start = 0; start <= dirs.size();) {
        const size_t end = std::min(dirs.find(':', start), dirs.size());
        const fs::path p = fs::path(dirs.substr(start, end - start)) / program;
        if (access(p.c_str(), X_OK) == 0) return p.string();
        start = end + 1;
    }
    return "";
}

size_t countNonEmptyLines(const std::string& s) {
    size_t n = 0;
    for (size_t at = 0; at < s.size();) {
        const size_t end = std::min(s.find('\n', at), s.size());
        n += end > at;
        at = end + 1;
    }
    return n;
}

TEST(Capture, WithoutRenderDocSaysHowToLaunchItAndRenders) {
    const fs::path dir = freshDir("hint");
    const auto r = runProcess(renderBinary(), {"--size", "16x16", "--frames", "2", "--capture-frame", "1", "--out",
                                               (dir / "out").string(), "--quiet"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.err.find("renderdoccmd capture"), std::string::npos) << r.err;
    EXPECT_EQ(countNonEmptyLines(r.err.substr(r.err.find("tavs-render: --capture-frame"))), 1u) << r.err;
    EXPECT_TRUE(fs::exists(dir / "out" / "beauty_0001.png"));
    const auto bad = runProcess(renderBinary(),
                                {"--frames", "2", "--capture-frame", "2", "--out", (dir / "bad").string(), "--quiet"});
    EXPECT_EQ(bad.exitCode, 2) << bad.err;
}

TEST(Capture, UnderRenderDocTheFrameIsCaptured) {
    const std::string renderdoccmd = onPath("renderdoccmd");
    if (renderdoccmd.empty()) GTEST_SKIP() << "renderdoccmd is not installed (Debian package renderdoccmd)";
    const fs::path dir = freshDir("rdc");
    const auto r =
        runProcess(renderdoccmd, {"capture", "-w", "-c", (dir / "cap").string(), renderBinary(), "--size", "16x16",
                                  "--frames", "3", "--capture-frame", "1", "--out", (dir / "out").string(), "--quiet"});
    const std::string output = r.out + r.err;
    std::vector<fs::path> captures;
    for (const auto& e : fs::directory_iterator(dir))
        if (e.path().extension() == ".rdc") captures.push_back(e.path());
    if (captures.empty() && output.find("no suitable Vulkan device") != std::string::npos)
        GTEST_SKIP() << "RenderDoc's layer cannot run tavs on lavapipe (it hides Vulkan 1.3, which tavs "
                        "needs): "
                     << output;
    ASSERT_EQ(captures.size(), 1u) << output;
    EXPECT_GT(fs::file_size(captures[0]), 0u);
    EXPECT_NE(captures[0].filename().string().find("frame"), std::string::npos) << captures[0];
}

}  // namespace
}  // namespace tavs::test
