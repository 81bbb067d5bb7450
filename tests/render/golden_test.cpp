// Golden images of the bundled default scene (assets/default_scene.glb, 256x256), compared with
// OpenImageIO's ImageBufAlgo::compare against tests/golden/<name>.exr under the tolerances in
// tests/golden/<name>.json:
//   {"failthresh": absolute per-channel difference above which a pixel may fail,
//    "failrelative": relative difference (to the mean of both values) above which it may fail (both must
//                    be exceeded: OIIO's compare semantics; optional, default 0),
//    "failpercent": the most pixels (in %) allowed to fail,
//    "warnthresh" (+ optional "warnrelative"): the same for warnings, reported but never failed,
//    "why": what bounds these numbers}
// Goldens are stored as half-float EXR (zip): 124 KB instead of 750 KB for float, whose noisy low
// mantissa bits do not compress. Half rounds to 2^-11 = 4.9e-4 relative, so failrelative must stay
// well above that; actual and difference images of a failure are written as full float.
// On failure the actual image and |actual - golden| are written under $TAVS_BINARY_DIR/golden_failures/.
// A missing golden fails. TAVS_UPDATE_GOLDENS=1 writes a missing or failing golden (and a default
// tolerance file if there is none) and still fails, so an update is never an accidentally green run.
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/gpu_test.h"

namespace tavs::test {
namespace {

namespace fs = std::filesystem;

struct Tolerance {
    double failthresh = 0.0, failrelative = 0.0, failpercent = 0.0, warnthresh = 0.0, warnrelative = 0.0;
    std::string why;
};

constexpr const char* kDefaultWhy =
    "The golden is half float: 4.9e-4 relative rounding, so failrelative 2e-3 has 4x headroom over storage; "
    "lavapipe with the same Mesa/LLVM renders bit-identically (render.Frame.RendersAreDeterministic) and another "
    "CPU's or LLVM's fp32 rounding / FMA contraction moves values by ~1e-6 relative, far below it. failthresh "
    "1e-5 only keeps near-black noise out (the scene's darkest value is ~6e-3). failpercent 0.1% (65 of 65536 "
    "pixels) allows shadow-map, silhouette and shadow edges where one rounding difference flips a rasterisation "
    "or depth-compare decision. A missing factor, a moved shadow or camera changes thousands of pixels by more. "
    "warnrelative 6e-4 flags anything beyond half's rounding.";

std::optional<Tolerance> readTolerance(const fs::path& path) {
    std::ifstream in(path);
    if (!in) return std::nullopt;
    const auto j = nlohmann::json::parse(in);
    Tolerance t;
    t.failthresh = j.at("failthresh").get<double>();
    t.failrelative = j.value("failrelative", 0.0);
    t.failpercent = j.at("failpercent").get<double>();
    t.warnthresh = j.at("warnthresh").get<double>();
    t.warnrelative = j.value("warnrelative", 0.0);
    t.why = j.at("why").get<std::string>();
    return t;
}

void writeTolerance(const fs::path& path, const Tolerance& t) {
    nlohmann::ordered_json j;
    j["failthresh"] = t.failthresh;
    j["failrelative"] = t.failrelative;
    j["failpercent"] = t.failpercent;
    j["warnthresh"] = t.warnthresh;
    j["warnrelative"] = t.warnrelative;
    j["why"] = t.why;
    std::ofstream(path) << j.dump(2) << "\n";
}

// RGB float of the RGBA render, row 0 at the top (EXR's first scanline).
OIIO::ImageBuf toImage(const std::vector<float>& rgba, uint32_t w, uint32_t h) {
    OIIO::ImageBuf img(OIIO::ImageSpec(int(w), int(h), 3, OIIO::TypeDesc::FLOAT));
    std::vector<float> rgb(size_t(w) * h * 3);
    for (size_t i = 0; i < size_t(w) * h; ++i)
        for (int c = 0; c < 3; ++c) rgb[3 * i + size_t(c)] = rgba[4 * i + size_t(c)];
    img.set_pixels(OIIO::ROI(0, int(w), 0, int(h), 0, 1, 0, 3), OIIO::TypeDesc::FLOAT, rgb.data());
    return img;
}

bool writeExr(OIIO::ImageBuf img, const fs::path& path, OIIO::TypeDesc type) {
    img.specmod().attribute("compression", "zip");
    return img.write(path.string(), type);
}

fs::path failureDir() {
    const char* bin = std::getenv("TAVS_BINARY_DIR");
    fs::path dir = fs::path(bin ? bin : ".") / "golden_failures";
    fs::create_directories(dir);
    return dir;
}

void checkGolden(const std::string& name, const std::vector<float>& rgba, uint32_t w, uint32_t h) {
    const fs::path golden = sourcePath("tests/golden/" + name + ".exr"),
                   tolPath = sourcePath("tests/golden/" + name + ".json");
    const bool update = std::getenv("TAVS_UPDATE_GOLDENS") && std::string(std::getenv("TAVS_UPDATE_GOLDENS")) == "1";
    const OIIO::ImageBuf actual = toImage(rgba, w, h);
    auto writeGolden = [&](const char* reason) {
        fs::create_directories(golden.parent_path());
        ASSERT_TRUE(writeExr(actual, golden, OIIO::TypeDesc::HALF)) << "cannot write " << golden;
        if (!fs::exists(tolPath)) writeTolerance(tolPath, {1e-5, 2e-3, 0.1, 1e-5, 6e-4, kDefaultWhy});
        ADD_FAILURE()
            << name << ": " << reason << "; TAVS_UPDATE_GOLDENS=1 wrote " << golden
            << ". Check the image, commit it and rerun without TAVS_UPDATE_GOLDENS (this run fails on purpose).";
    };

    if (!fs::exists(golden)) {
        if (update) return writeGolden("no golden");
        FAIL() << "missing golden " << golden << " (run this test with TAVS_UPDATE_GOLDENS=1 to create it)";
    }
    const auto tol = readTolerance(tolPath);
    ASSERT_TRUE(tol) << "missing tolerance file " << tolPath;
    OIIO::ImageBuf expected(golden.string());
    ASSERT_TRUE(expected.read(0, 0, true, OIIO::TypeDesc::FLOAT)) << expected.geterror();
    ASSERT_EQ(expected.spec().width, int(w));
    ASSERT_EQ(expected.spec().height, int(h));
    ASSERT_EQ(expected.spec().nchannels, 3);

    const auto r = OIIO::ImageBufAlgo::compare(actual, expected, float(tol->failthresh), float(tol->warnthresh),
                                               float(tol->failrelative), float(tol->warnrelative));
    // r.error is also set when pixels merely fail; a real error leaves nothing counted.
    ASSERT_FALSE(r.error && r.nfail == 0 && r.nwarn == 0) << "compare failed: " << OIIO::geterror();
    const double pixels = double(w) * h, failPct = 100.0 * double(r.nfail) / pixels;
    std::printf(
        "golden %s: mean error %.3g, max %.3g at (%d,%d) channel %d; %llu pixels warn, %llu (%.4f%%) fail "
        "(> %.g and > %.g relative; allowed %.4f%%)\n",
        name.c_str(), r.meanerror, r.maxerror, r.maxx, r.maxy, r.maxc, (unsigned long long)r.nwarn,
        (unsigned long long)r.nfail, failPct, tol->failthresh, tol->failrelative, tol->failpercent);
    if (failPct <= tol->failpercent) return;
    if (update) return writeGolden("differs from the golden");
    const fs::path dir = failureDir();
    const fs::path actualPath = dir / (name + "_actual.exr"), diffPath = dir / (name + "_diff.exr");
    writeExr(actual, actualPath, OIIO::TypeDesc::FLOAT);
    writeExr(OIIO::ImageBufAlgo::absdiff(actual, expected), diffPath, OIIO::TypeDesc::FLOAT);
    ADD_FAILURE() << name << ": " << r.nfail << " pixels (" << failPct << "%) differ by more than " << tol->failthresh
                  << " and " << tol->failrelative << " relative (allowed " << tol->failpercent << "%); max error "
                  << r.maxerror << " at (" << r.maxx << "," << r.maxy << "). Wrote " << actualPath << " and "
                  << diffPath << ". Tolerance: " << tol->why;
}

class Golden : public GpuTest, public ::testing::WithParamInterface<int> {};

// Frame k of the default scene at 30 fps (t = k / 30 s; frame 10 has the torus a third of a second
// along its orbit), rendered after frames 0..k-1 so any history the renderer keeps is exercised.
TEST_P(Golden, DefaultScene) {
    const int frame = GetParam();
    render::RendererSettings settings;
    settings.width = settings.height = 256;
    const RenderResult r = renderScene(bundledScene("assets/default_scene.glb"), settings, frame + 1, 30.0);
    char name[32];
    std::snprintf(name, sizeof name, "default_f%04d", frame);
    checkGolden(name, r.beauty, r.width, r.height);
}

INSTANTIATE_TEST_SUITE_P(Frames, Golden, ::testing::Values(0, 10),
                         [](const ::testing::TestParamInfo<int>& p) { return "Frame" + std::to_string(p.param); });

}  // namespace
}  // namespace tavs::test
