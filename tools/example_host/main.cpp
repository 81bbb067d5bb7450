// tavs-example-host: a minimal host engine embedding tavs through its public API only (tavs/tavs.h).
// It owns the Vulkan instance and device, loads the scene itself (tinygltf), renders its own depth
// pre-pass, records tavs into its own command buffer, submits, and writes the scatter image it reads
// back as a PFM (portable float map, linear RGB). See docs/integration.md.
//
//   tavs-example-host [--scene FILE.glb] [--size WxH] [--frames N] [--fps F] [--method full|hybrid|temporal]
//                     [--shadow host|host-reversed-z|tavs] [--validation] [--out scatter.pfm]
// Every light of the scene (up to 8) goes to tavs. --shadow: the host renders the first light's shadow
// map itself and hands it to tavs (default; reversed-Z depth with host-reversed-z), or lets tavs render
// its own (tavs); tavs renders the other lights' maps.
#include <cstdio>
#include <cstring>
#include <exception>
#include <string>

#include "host_args.h"
#include "host_renderer.h"
#include "host_scene.h"

#ifndef TAVS_DEFAULT_SCENE
#define TAVS_DEFAULT_SCENE "assets/default_scene.glb"
#endif

namespace {

bool writePfm(const std::string& path, const std::vector<float>& rgba, uint32_t w, uint32_t h) {
    FILE* f = std::fopen(path.c_str(), "wb");
    if (!f) return false;
    std::fprintf(f, "PF\n%u %u\n-1.0\n", w, h);  // little-endian; PFM rows run bottom to top
    bool ok = true;
    for (uint32_t y = h; y-- > 0;)
        for (uint32_t x = 0; x < w; ++x)
            ok = ok && std::fwrite(&rgba[(size_t(y) * w + x) * 4], sizeof(float), 3, f) == 3;
    return std::fclose(f) == 0 && ok;
}

int usage() {
    std::fprintf(
        stderr,
        "usage: tavs-example-host [--scene FILE.glb] [--size WxH] [--frames N] [--fps F] "
        "[--method full|hybrid|temporal] [--shadow host|host-reversed-z|tavs] [--validation] [--out scatter.pfm]\n");
    return 2;
}

}  // namespace

int main(int argc, char** argv) {
    std::string scenePath = TAVS_DEFAULT_SCENE, out = "scatter.pfm";
    host::HostOptions options;
    options.settings.method = tavs::Method::Hybrid;
    int frames = 3;
    double fps = 30.0;
    bool validation = false;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        const bool more = i + 1 < argc;
        if (a == "--scene" && more)
            scenePath = argv[++i];
        else if (a == "--out" && more)
            out = argv[++i];
        else if (a == "--frames" && more)
            frames = std::atoi(argv[++i]);
        else if (a == "--fps" && more)
            fps = std::atof(argv[++i]);
        else if (a == "--validation")
            validation = true;
        else if (a == "--size" && more) {
            if (!host::parseSize(argv[++i], options.width, options.height)) return usage();
        } else if (a == "--method" && more) {
            const auto m = host::methodFromName(argv[++i]);
            if (!m) return usage();
            options.settings.method = *m;
        } else if (a == "--shadow" && more) {
            const std::string m = argv[++i];
            if (m == "host")
                options.shadow = host::ShadowSource::Host;
            else if (m == "host-reversed-z")
                options.shadow = host::ShadowSource::HostReversedZ;
            else if (m == "tavs")
                options.shadow = host::ShadowSource::Tavs;
            else
                return usage();
        } else
            return usage();
    }
    if (frames < 1 || !(fps > 0.0)) return usage();
    host::Scene scene;
    try {
        scene = host::loadScene(scenePath);
        for (const std::string& w : scene.warnings) std::fprintf(stderr, "tavs-example-host: warning: %s\n", w.c_str());
    } catch (const std::exception& e) {  // bad input: exit 2, like tavs-render
        std::fprintf(stderr, "tavs-example-host: error: %s\n", e.what());
        return 2;
    }
    try {
        host::DeviceOptions dopt;
        dopt.validation = validation;
        host::Device device(dopt);
        uint32_t errors = 0;
        {
            host::ExampleHost app(device, scene, options);
            for (int k = 0; k < frames; ++k) {
                const tavs::Status s = app.frame(double(k) / fps);
                if (s != tavs::Status::Ok) {
                    std::fprintf(stderr, "tavs-example-host: error: record: %s\n", tavs::statusName(s));
                    return 1;
                }
            }
            const std::vector<float> scatter = app.readScatter();
            if (!writePfm(out, scatter, options.width, options.height)) {
                std::fprintf(stderr, "tavs-example-host: error: cannot write %s\n", out.c_str());
                return 1;
            }
            tavs::PassTiming t[32];
            uint32_t n = 0;
            if (app.pass().lastTimings(t, 32, &n) == tavs::Status::Ok)
                for (uint32_t i = 0; i < n && i < 32; ++i)
                    std::printf("%-24s %8.3f ms\n", t[i].name, t[i].milliseconds);
        }
        errors = device.validationErrors();
        std::printf("%s: %d frames %ux%u on %s, scatter written to %s\n", argv[0], frames, options.width,
                    options.height, device.deviceName().c_str(), out.c_str());
        if (errors) {
            std::fprintf(stderr, "tavs-example-host: error: %u validation errors\n", errors);
            return 1;
        }
    } catch (const std::exception& e) {
        std::fprintf(stderr, "tavs-example-host: error: %s\n", e.what());
        return 1;
    }
    return 0;
}
