#include "view_args.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "host_args.h"

namespace view {
namespace {

constexpr const char* kUsage =
    "usage: tavs-view [--scene FILE.glb] [--size WxH] [--method full|hybrid|temporal] [--validation] "
    "[--show-mask] [--show beauty|scatter|surface] [--exposure X] [--frames N --screenshot FILE.png|FILE.exr]";

bool endsWith(const std::string& s, const std::string& tail) {
    return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

std::nullopt_t fail(const std::string& what) {
    std::fprintf(stderr, "tavs-view: error: %s\n%s\n", what.c_str(), kUsage);
    return std::nullopt;
}

}  // namespace

std::optional<ViewArgs> parseViewArgs(int argc, char** argv, const std::string& defaultScene) {
    ViewArgs a;
    a.scene = defaultScene;
    for (int i = 1; i < argc; ++i) {
        const std::string flag = argv[i];
        const bool takesValue = flag == "--scene" || flag == "--screenshot" || flag == "--frames" || flag == "--size" ||
                                flag == "--method" || flag == "--show" || flag == "--exposure";
        if (takesValue && i + 1 >= argc) return fail(flag + ": missing value");
        const std::string value = takesValue ? argv[++i] : "";
        if (flag == "--scene") {
            a.scene = value;
        } else if (flag == "--screenshot") {
            if (!endsWith(value, ".png") && !endsWith(value, ".exr"))
                return fail("--screenshot: '" + value + "' must end in .png or .exr");
            a.screenshot = value;
        } else if (flag == "--frames") {
            char* end = nullptr;
            errno = 0;
            const long n = std::strtol(value.c_str(), &end, 10);
            if (end == value.c_str() || *end || errno || n < 1 || n > 1000000)
                return fail("--frames: '" + value + "' is not a number between 1 and 1000000");
            a.frames = int(n);
        } else if (flag == "--size") {
            if (!host::parseSize(value.c_str(), a.width, a.height) || a.width > 16384 || a.height > 16384)
                return fail("--size: '" + value + "' is not WxH with 1 <= W, H <= 16384");
        } else if (flag == "--method") {
            const auto m = host::methodFromName(value);
            if (!m) return fail("--method: unknown '" + value + "' (full, hybrid or temporal)");
            a.method = *m;
        } else if (flag == "--show") {
            if (value == "beauty")
                a.mode = ViewMode::Beauty;
            else if (value == "scatter")
                a.mode = ViewMode::Scatter;
            else if (value == "surface")
                a.mode = ViewMode::Surface;
            else
                return fail("--show: unknown '" + value + "' (beauty, scatter or surface)");
        } else if (flag == "--exposure") {
            char* end = nullptr;
            const float x = std::strtof(value.c_str(), &end);
            if (end == value.c_str() || *end || !std::isfinite(x) || !(x > 0.0f))
                return fail("--exposure: '" + value + "' is not a number > 0");
            a.exposure = x;
        } else if (flag == "--validation") {
            a.validation = true;
        } else if (flag == "--show-mask") {
            a.showMask = true;
        } else {
            return fail("unknown argument '" + flag + "'");
        }
    }
    if (!a.screenshot.empty() && a.frames == 0) return fail("--screenshot needs --frames N");
    return a;
}

}  // namespace view
