// tavs-view (a windowed host of the public API): under a virtual X server, a few frames and a screenshot
// of the presented image with the expected size, showing the light shaft (bright and dark pixels); and
// its command line refusing bad arguments.
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

namespace {

TEST(View, ScreenshotUnderXvfb) {
#ifndef TAVS_VIEW_EXE
    GTEST_SKIP() << "tavs-view is not built (TAVS_BUILD_TOOLS=OFF)";
#else
    if (std::system("command -v xvfb-run > /dev/null 2>&1") != 0)
        GTEST_SKIP() << "xvfb-run is not installed (tools/install_deps.sh installs it)";
    const std::string out =
        (std::filesystem::temp_directory_path() / ("tavs_view_test_" + std::to_string(::getpid()) + ".png")).string();
    std::filesystem::remove(out);
    // --validation: the viewer's own messenger; it exits 1 on any validation error.
    const std::string cmd = "xvfb-run -a -s '-screen 0 640x480x24' '" TAVS_VIEW_EXE
                            "' --validation --size 160x120 --frames 4 --screenshot '" +
                            out + "'";
    ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
    auto in = OIIO::ImageInput::open(out);
    ASSERT_TRUE(in) << "no screenshot at " << out;
    const OIIO::ImageSpec spec = in->spec();
    EXPECT_EQ(spec.width, 160);
    EXPECT_EQ(spec.height, 120);
    std::vector<float> px(size_t(spec.width) * spec.height * spec.nchannels);
    ASSERT_TRUE(in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, px.data()));
    in->close();
    float lo = 1.0f, hi = 0.0f;
    size_t bright = 0, dark = 0;
    for (size_t i = 0; i < px.size(); i += size_t(spec.nchannels)) {
        const float l = (px[i] + px[i + 1] + px[i + 2]) / 3.0f;
        lo = std::min(lo, l);
        hi = std::max(hi, l);
        bright += l > 0.5f;
        dark += l < 0.15f;
    }
    EXPECT_GT(bright, 0u) << "no bright pixels (the light / its shaft); max " << hi;
    EXPECT_GT(dark, 0u) << "no dark pixels (shadow); min " << lo;
    std::filesystem::remove(out);
#endif
}

// Arguments are checked before any window opens: no X server needed. Each gets exit 2 and an error line
// naming the argument (then the usage line).
TEST(View, BadArgumentsExit2WithALineNamingThem) {
#ifndef TAVS_VIEW_EXE
    GTEST_SKIP() << "tavs-view is not built (TAVS_BUILD_TOOLS=OFF)";
#else
    const std::string log =
        (std::filesystem::temp_directory_path() / ("tavs_view_args_" + std::to_string(::getpid()) + ".txt")).string();
    const std::pair<const char*, const char*> cases[] = {
        {"--show nope", "tavs-view: error: --show: unknown 'nope'"},
        {"--frames -3", "tavs-view: error: --frames: '-3'"},
        {"--frames 2 --screenshot x.jpg", "tavs-view: error: --screenshot: 'x.jpg'"},
        {"--screenshot x.png", "tavs-view: error: --screenshot needs --frames N"},
        {"--exposure 0", "tavs-view: error: --exposure: '0'"},
        {"--size 0x5", "tavs-view: error: --size: '0x5'"},
        {"--method fast", "tavs-view: error: --method: unknown 'fast'"},
        {"--scene", "tavs-view: error: --scene: missing value"},
        {"--bogus", "tavs-view: error: unknown argument '--bogus'"}};
    for (const auto& [args, expected] : cases) {
        const std::string cmd = "'" TAVS_VIEW_EXE "' " + std::string(args) + " > '" + log + "' 2>&1";
        const int status = std::system(cmd.c_str());
        ASSERT_TRUE(WIFEXITED(status)) << cmd;
        EXPECT_EQ(WEXITSTATUS(status), 2) << cmd;
        std::ifstream in(log);
        std::string first;
        std::getline(in, first);
        EXPECT_EQ(first.rfind(expected, 0), 0u) << cmd << " printed: " << first;
    }
    std::filesystem::remove(log);
#endif
}

}  // namespace
