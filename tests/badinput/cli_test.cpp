// tavs-render's command line against bad input: every case must exit with code 2, print exactly one
// line to stderr starting with "tavs-render: error:", and leave no file in the output folder (no
// partial output). Plus the success path (exit 0, beauty PNG + EXR written) and --help.
// The binary is $TAVS_BINARY_DIR/tools/render/tavs-render (ctest's environment sets TAVS_BINARY_DIR).
#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "badinput/run_process.h"
#include "support/gpu_test.h"

namespace tavs::test {
namespace {

namespace fs = std::filesystem;

std::string base64(const std::string& bytes) {
    static const char* table = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    size_t i = 0;
    for (; i + 2 < bytes.size(); i += 3) {
        const uint32_t v =
            uint32_t(uint8_t(bytes[i])) << 16 | uint32_t(uint8_t(bytes[i + 1])) << 8 | uint8_t(bytes[i + 2]);
        for (int s = 18; s >= 0; s -= 6) out += table[(v >> s) & 63];
    }
    if (i < bytes.size()) {
        uint32_t v = uint32_t(uint8_t(bytes[i])) << 16;
        if (i + 1 < bytes.size()) v |= uint32_t(uint8_t(bytes[i + 1])) << 8;
        out += table[(v >> 18) & 63];
        out += table[(v >> 12) & 63];
        out += i + 1 < bytes.size() ? table[(v >> 6) & 63] : '=';
        out += '=';
    }
    return out;
}

// A one-triangle glTF (non-indexed, 3 float VEC3 positions = 36 bytes in a data URI). `accessorCount`
// above 3 makes the accessor run past its buffer view; `pointLight` adds a KHR_lights_punctual point light.
std::string triangleGltf(int accessorCount, bool pointLight) {
    const float p[9] = {-1, 0, 0, 1, 0, 0, 0, 1, 0};
    const std::string data = base64(std::string(reinterpret_cast<const char*>(p), sizeof p));
    std::string light =
        pointLight ? R"(,{"translation":[0,2,2],"extensions":{"KHR_lights_punctual":{"light":0}}})" : "";
    std::string lights = pointLight ? R"("extensionsUsed":["KHR_lights_punctual"],
        "extensions":{"KHR_lights_punctual":{"lights":[{"type":"point","intensity":10}]}},)"
                                    : "";
    return R"({"asset":{"version":"2.0"},)" + lights + R"("scene":0,"scenes":[{"nodes":[0)" +
           std::string(pointLight ? ",1" : "") + R"(]}],"nodes":[{"mesh":0})" + light + R"(],
        "meshes":[{"primitives":[{"attributes":{"POSITION":0}}]}],
        "buffers":[{"byteLength":36,"uri":"data:application/octet-stream;base64,)" +
           data + R"("}],
        "bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":36}],
        "accessors":[{"bufferView":0,"componentType":5126,"count":)" +
           std::to_string(accessorCount) + R"(,"type":"VEC3","min":[-1,0,0],"max":[1,1,0]}]})";
}

class Cli : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() / ("tavs_cli_test_" + std::to_string(getpid()) + "_" +
                                            ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::remove_all(dir_);
        fs::create_directories(dir_);
        write("malformed.gltf", R"({"asset": {"version": "2.0"}, "scenes": [ )");
        write("point_light.gltf", triangleGltf(3, true));
        write("accessor_out_of_range.gltf", triangleGltf(4, false));
        write("triangle.gltf", triangleGltf(3, false));
        std::string named = triangleGltf(3, false);
        const std::string scenes = R"("scenes":[{)";
        named.replace(named.find(scenes), scenes.size(), scenes + R"("name":7,)");
        write("numeric_scene_name.gltf", named);
        fs::create_directories(dir_ / "a_directory.gltf");
        ASSERT_TRUE(fs::exists(renderBinary())) << renderBinary() << " not built (build target tavs-render)";
    }
    void TearDown() override { fs::remove_all(dir_); }
    std::string path(const std::string& name) const { return (dir_ / name).string(); }
    void write(const std::string& name, const std::string& text) const { std::ofstream(dir_ / name) << text; }
    // Files under the output folder (which may legitimately not exist).
    std::vector<std::string> outputFiles() const { return filesUnder(dir_ / "out"); }
    fs::path dir_;
};

struct BadCase {
    const char* name;
    std::vector<std::string> args;  // "@X" is replaced by the test folder's file X
};

class CliBadInput : public Cli, public ::testing::WithParamInterface<BadCase> {};

TEST_P(CliBadInput, ExitsTwoWithOneErrorLineAndNoOutput) {
    // Ours first: CLI11 keeps an option's last value, so a case's own --size wins.
    std::vector<std::string> full = {"--size", "16x16", "--out", path("out")};
    for (const auto& a : GetParam().args) full.push_back(a.rfind("@", 0) == 0 ? path(a.substr(1)) : a);
    const ProcessResult r = runProcess(renderBinary(), full);
    EXPECT_EQ(r.exitCode, 2) << "stderr: " << r.err;
    const bool oneLine = !r.err.empty() && r.err.back() == '\n' && r.err.find('\n') == r.err.size() - 1;
    EXPECT_TRUE(oneLine) << "stderr is not exactly one line:\n" << r.err;
    EXPECT_EQ(r.err.rfind("tavs-render: error:", 0), 0u) << "stderr: " << r.err;
    EXPECT_TRUE(outputFiles().empty()) << "partial output left in " << path("out");
}

const BadCase kBadCases[] = {
    {"MissingSceneFile", {"@does_not_exist.glb"}},
    {"DirectoryAsScene", {"@a_directory.gltf"}},
    {"MalformedJson", {"@malformed.gltf"}},
    {"AccessorOutOfRange", {"@accessor_out_of_range.gltf"}},
    {"SizeZeroWidth", {"--size", "0x5"}},
    {"SizeNotANumber", {"--size", "abc"}},
    {"ZeroFrames", {"--frames", "0"}},
    {"UnknownAov", {"--aov", "nonsense"}},
    {"NegativeSigmaS", {"--sigma-s", "-1"}},
    {"GOutOfRange", {"--g", "1.5"}},
    {"ShadowMapTooSmall", {"--shadow-map", "3"}},
    {"UnknownFlag", {"--no-such-flag"}},
    {"WarningUnderStrict", {"@numeric_scene_name.gltf", "--strict"}},
    {"LightPastTheLast", {"@point_light.gltf", "--light", "1"}},  // one light: --light is 0-based
    {"LightNegative", {"@point_light.gltf", "--light", "-1"}},
    {"LightOfASceneWithoutLightsButTheDefault", {"@triangle.gltf", "--light", "1"}},
    {"ScaleThree", {"--scale", "3"}},
    {"ScaleZero", {"--scale", "0"}},
    {"ScaleNotANumber", {"--scale", "two"}},
};

INSTANTIATE_TEST_SUITE_P(Cases, CliBadInput, ::testing::ValuesIn(kBadCases),
                         [](const ::testing::TestParamInfo<BadCase>& p) { return std::string(p.param.name); });

// The bad glTF cases differ from this valid triangle in one thing each, so they fail for that thing.
TEST_F(Cli, ValidTriangleRenders) {
    const ProcessResult r =
        runProcess(renderBinary(), {path("triangle.gltf"), "--size", "16x16", "--out", path("out"), "--quiet"});
    EXPECT_EQ(r.exitCode, 0) << r.err;
    EXPECT_TRUE(fs::exists(path("out/beauty_0000.png")));
}

// A file with a point light renders (every method) without a warning; the minmax march refuses it
// with one line naming both.
TEST_F(Cli, PointLightRenders) {
    for (const char* method : {"full", "hybrid", "temporal"}) {
        const ProcessResult r = runProcess(renderBinary(), {path("point_light.gltf"), "--size", "16x16", "--method",
                                                            method, "--frames", "2", "--out", path("out"), "--quiet"});
        EXPECT_EQ(r.exitCode, 0) << method << ": " << r.err;
        EXPECT_EQ(r.err.find("warning"), std::string::npos) << r.err;
        EXPECT_TRUE(fs::exists(path("out/beauty_0001.png"))) << method;
    }
}

TEST_F(Cli, LightZeroIsTheFirstLight) {
    const ProcessResult r = runProcess(
        renderBinary(), {path("point_light.gltf"), "--size", "16x16", "--light", "0", "--out", path("out"), "--quiet"});
    EXPECT_EQ(r.exitCode, 0) << r.err;
    EXPECT_TRUE(fs::exists(path("out/beauty_0000.png")));
}

TEST_F(Cli, PointLightWithMinmaxMarchIsOneError) {
    const ProcessResult r = runProcess(renderBinary(), {path("point_light.gltf"), "--size", "16x16", "--march",
                                                        "minmax", "--out", path("out"), "--quiet"});
    EXPECT_EQ(r.exitCode, 1) << r.err;
    // The device line the context prints, then the error on one line.
    const size_t at = r.err.find("tavs-render: error:");
    ASSERT_NE(at, std::string::npos) << r.err;
    const std::string line = r.err.substr(at);
    EXPECT_NE(line.find("minmax march"), std::string::npos) << r.err;
    EXPECT_NE(line.find("point light"), std::string::npos) << r.err;
    EXPECT_EQ(std::count(line.begin(), line.end(), '\n'), 1) << r.err;
}

// The temporal method at a reduced march scale renders (the default scene's torus moves: masked frames).
TEST_F(Cli, TemporalWithScaleRenders) {
    const ProcessResult r = runProcess(renderBinary(), {"--size", "32x24", "--method", "temporal", "--scale", "2",
                                                        "--frames", "3", "--aov", "scatter", "--out", path("out")});
    EXPECT_EQ(r.exitCode, 0) << r.err;
    for (const char* f : {"scatter_0000.exr", "scatter_0001.exr", "scatter_0002.exr"})
        EXPECT_TRUE(fs::exists(fs::path(path("out")) / f)) << f;
}

TEST_F(Cli, DefaultSceneWritesPngAndExr) {
    const ProcessResult r =
        runProcess(renderBinary(), {"--size", "32x24", "--frames", "2", "--aov", "beauty,depth", "--out", path("out")});
    EXPECT_EQ(r.exitCode, 0) << r.err;
    for (const char* f : {"beauty_0000.png", "beauty_0000.exr", "depth_0000.exr", "beauty_0001.png", "beauty_0001.exr",
                          "depth_0001.exr"})
        EXPECT_TRUE(fs::exists(path(std::string("out/") + f))) << f;
    EXPECT_EQ(outputFiles().size(), 6u) << "only the requested files, no temporaries";
    EXPECT_NE(r.out.find("shadow_map"), std::string::npos) << "the timing table lists the passes:\n" << r.out;
    EXPECT_EQ(r.err.find("error"), std::string::npos) << r.err;
}

// Something the file holds that tavs does not render: one warning line naming the file and the element,
// and the frame still renders.
TEST_F(Cli, IgnoredFeatureWarnsOnOneLine) {
    const ProcessResult r = runProcess(
        renderBinary(), {path("numeric_scene_name.gltf"), "--size", "16x16", "--out", path("out"), "--quiet"});
    EXPECT_EQ(r.exitCode, 0) << r.err;
    // The warning line, then the device line the context prints.
    const std::string warning = "tavs-render: warning: " + path("numeric_scene_name.gltf") +
                                ": scenes[0].name: expected a string, got number; the name is ignored\n";
    EXPECT_EQ(r.err.substr(0, warning.size()), warning) << r.err;
    EXPECT_EQ(r.err.find("warning", warning.size()), std::string::npos) << "one warning line only:\n" << r.err;
    EXPECT_TRUE(fs::exists(path("out/beauty_0000.png")));
}

TEST_F(Cli, StrictTurnsTheWarningIntoTheError) {
    const ProcessResult r = runProcess(
        renderBinary(), {path("numeric_scene_name.gltf"), "--size", "16x16", "--out", path("out"), "--strict"});
    EXPECT_EQ(r.exitCode, 2) << r.err;
    EXPECT_EQ(r.err, "tavs-render: error: " + path("numeric_scene_name.gltf") +
                         ": scenes[0].name: expected a string, got number; the name is ignored (--strict)\n");
}

TEST_F(Cli, DefaultSceneHasNoWarnings) {
    const ProcessResult r =
        runProcess(renderBinary(), {"--size", "16x16", "--out", path("out"), "--quiet", "--strict"});
    EXPECT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(r.err.find("warning"), std::string::npos) << r.err;
}

TEST_F(Cli, HelpExitsZero) {
    const ProcessResult r = runProcess(renderBinary(), {"--help"});
    EXPECT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.out.find("--size"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("--strict"), std::string::npos) << r.out;
    EXPECT_FALSE(fs::exists(path("out")));
}

}  // namespace
}  // namespace tavs::test
