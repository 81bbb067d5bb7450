// tavs-bench-soak: renders thousands of frames of the default scene (its animated object moves every
// frame) with each method on the tool path (Renderer on tavs's own device) and with the temporal method
// on the host API path (the example host), and reports at intervals the process's resident memory, the
// peak of the heap in use (malloc's own count over every arena, mmapped blocks included) and the Vulkan
// device memory tavs holds, counted by an interposer on the device's vkAllocateMemory / vkFreeMemory (the
// same hook a host or a test can use). After --warmup frames, each configuration's Vulkan memory must not
// grow and its heap peak over the last interval must not exceed that over the first interval by more
// than --max-growth-mb: otherwise the tool exits 1. RSS is printed but not bounded: it also counts pages
// of memory allocated long before that a later frame touches for the first time (on lavapipe device
// memory is host memory) and the allocator's free lists, so it can rise while the heap and the Vulkan
// memory stay put. Prints markdown. docs/hardening.md has a long run.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <malloc.h>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "core/error.h"
#include "host_renderer.h"
#include "render/renderer.h"
#include "scene/defaults.h"
#include "scene/gltf_loader.h"
#include "vk/command_runner.h"
#include "vk/context.h"

namespace {

// ---- Device memory held through the interposed entry points ----
PFN_vkGetDeviceProcAddr g_realGetDeviceProcAddr = &vkGetDeviceProcAddr;
PFN_vkAllocateMemory g_realAllocate = nullptr;
PFN_vkFreeMemory g_realFree = nullptr;
std::map<VkDeviceMemory, VkDeviceSize> g_allocations;
VkDeviceSize g_deviceBytes = 0;

VKAPI_ATTR VkResult VKAPI_CALL countedAllocate(VkDevice d, const VkMemoryAllocateInfo* info,
                                               const VkAllocationCallbacks* a, VkDeviceMemory* out) {
    const VkResult r = g_realAllocate(d, info, a, out);
    if (r == VK_SUCCESS) {
        g_allocations[*out] = info->allocationSize;
        g_deviceBytes += info->allocationSize;
    }
    return r;
}

VKAPI_ATTR void VKAPI_CALL countedFree(VkDevice d, VkDeviceMemory m, const VkAllocationCallbacks* a) {
    if (auto it = g_allocations.find(m); it != g_allocations.end()) {
        g_deviceBytes -= it->second;
        g_allocations.erase(it);
    }
    g_realFree(d, m, a);
}

VKAPI_ATTR PFN_vkVoidFunction VKAPI_CALL countingGetDeviceProcAddr(VkDevice device, const char* name) {
    if (std::strcmp(name, "vkAllocateMemory") == 0) {
        g_realAllocate = reinterpret_cast<PFN_vkAllocateMemory>(g_realGetDeviceProcAddr(device, name));
        return reinterpret_cast<PFN_vkVoidFunction>(&countedAllocate);
    }
    if (std::strcmp(name, "vkFreeMemory") == 0) {
        g_realFree = reinterpret_cast<PFN_vkFreeMemory>(g_realGetDeviceProcAddr(device, name));
        return reinterpret_cast<PFN_vkVoidFunction>(&countedFree);
    }
    return g_realGetDeviceProcAddr(device, name);
}

double rssMb() {
    std::ifstream f("/proc/self/status");
    std::string line;
    while (std::getline(f, line))
        if (line.rfind("VmRSS:", 0) == 0) return std::atof(line.c_str() + 6) / 1024.0;
    return 0.0;
}

// Bytes malloc has handed out and not had back, over every arena (mallinfo2 sums them), mmapped blocks included.
double heapMb() {
    const struct mallinfo2 m = mallinfo2();
    return double(m.uordblks + m.hblkhd) / (1024.0 * 1024.0);
}

double deviceMb() { return double(g_deviceBytes) / (1024.0 * 1024.0); }

struct Options {
    int frames = 10000;
    int reportEvery = 1000;
    int warmup = 100;
    uint32_t width = 256, height = 256;
    double maxGrowthMb = 2.0;
    std::string scene = TAVS_DEFAULT_SCENE;
    std::string only;  // one configuration by name (empty: all)
};

struct Summary {
    std::string name;
    double rssAtWarmup = 0, rssEnd = 0, deviceAtWarmup = 0, deviceEnd = 0;
    // The heap's peak over the first report interval after warm-up and over the last one. A frame's heap
    // moves by a megabyte or two with what its command buffers hold (lavapipe records commands into
    // malloc'd memory), so single samples jitter; the peak of an interval only rises if memory is kept.
    double heapPeakFirst = 0, heapPeakLast = 0;
};

// Runs `frame(k)` for every frame, printing a row every reportEvery frames; returns the summary.
template <class Frame>
Summary soak(const std::string& name, const Options& o, Frame&& frame) {
    Summary s{name};
    const auto start = std::chrono::steady_clock::now();
    double heapPeak = 0;
    for (int k = 0; k < o.frames; ++k) {
        frame(k);
        const int done = k + 1;
        heapPeak = std::max(heapPeak, heapMb());
        if (done == o.warmup) {
            s.rssAtWarmup = rssMb();
            s.deviceAtWarmup = deviceMb();
            heapPeak = 0;
        }
        const bool report = done % o.reportEvery == 0 || done == o.frames;
        if (report) {
            const double sec = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
            std::printf("| %s | %d | %.1f | %.1f | %.1f | %.0f |\n", name.c_str(), done, rssMb(), heapPeak, deviceMb(),
                        sec);
            std::fflush(stdout);
        }
        if (report && done > o.warmup) {
            if (s.heapPeakFirst == 0) s.heapPeakFirst = heapPeak;
            s.heapPeakLast = heapPeak;
            heapPeak = 0;
        }
    }
    s.rssEnd = rssMb();
    s.deviceEnd = deviceMb();
    return s;
}

Summary soakTool(const Options& o, tavs::frame::ScatterMethod method, const char* name) {
    tavs::vk::HeadlessOptions ho;
    ho.quiet = true;
    ho.getDeviceProcAddr = &countingGetDeviceProcAddr;
    g_realGetDeviceProcAddr = &vkGetDeviceProcAddr;
    auto ctx = tavs::vk::Context::createHeadless(ho);
    tavs::scene::Scene scene = tavs::scene::loadScene(o.scene);
    tavs::scene::applyDefaults(scene);
    tavs::render::RendererSettings rs;
    rs.width = o.width;
    rs.height = o.height;
    rs.method = method;
    rs.framesInFlight = 2;
    Summary s;
    {
        tavs::vk::CommandRunner runner(*ctx, rs.framesInFlight);
        tavs::render::Renderer renderer(*ctx, rs);
        renderer.setScene(scene);
        s = soak(name, o, [&](int k) {
            VkCommandBuffer cmd = runner.begin(uint64_t(k));
            tavs::render::FrameRequest req;
            req.time = double(k) / 30.0;
            renderer.record(cmd, uint64_t(k), req);
            runner.submit();
        });
        runner.waitIdle();
    }
    return s;
}

Summary soakHost(const Options& o) {
    host::DeviceOptions dopt;
    host::Device device(dopt);
    const host::Scene scene = host::loadScene(o.scene);
    host::HostOptions ho;
    ho.width = o.width;
    ho.height = o.height;
    ho.settings.method = tavs::Method::Temporal;
    ho.shadow = host::ShadowSource::Tavs;
    g_realGetDeviceProcAddr = device.hostDevice(ho.framesInFlight).getDeviceProcAddr;
    ho.getDeviceProcAddr = &countingGetDeviceProcAddr;
    host::ExampleHost app(device, scene, ho);
    return soak("host temporal", o, [&](int k) {
        if (app.frame(double(k) / 30.0) != tavs::Status::Ok) throw std::runtime_error("host frame failed");
    });
}

bool parse(int argc, char** argv, Options& o) {
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        const char* v = i + 1 < argc ? argv[i + 1] : nullptr;
        if (a == "--help" || a == "-h") return false;
        if (!v) {
            std::fprintf(stderr, "tavs-bench-soak: %s needs a value\n", a.c_str());
            return false;
        }
        ++i;
        if (a == "--frames")
            o.frames = std::atoi(v);
        else if (a == "--report-every")
            o.reportEvery = std::atoi(v);
        else if (a == "--warmup")
            o.warmup = std::atoi(v);
        else if (a == "--max-growth-mb")
            o.maxGrowthMb = std::atof(v);
        else if (a == "--scene")
            o.scene = v;
        else if (a == "--only") {
            o.only = v;
            if (o.only != "full" && o.only != "hybrid" && o.only != "temporal" && o.only != "host") {
                std::fprintf(stderr, "tavs-bench-soak: --only must be full, hybrid, temporal or host\n");
                return false;
            }
        } else if (a == "--size") {
            if (std::sscanf(v, "%ux%u", &o.width, &o.height) != 2 || !o.width || !o.height) {
                std::fprintf(stderr, "tavs-bench-soak: --size must be WxH\n");
                return false;
            }
        } else {
            std::fprintf(stderr, "tavs-bench-soak: unknown option %s\n", a.c_str());
            return false;
        }
    }
    if (o.reportEvery < 1 || o.warmup < 1 || o.frames < o.warmup + 2 * o.reportEvery) {
        std::fprintf(stderr,
                     "tavs-bench-soak: need report-every >= 1, warmup >= 1 and frames >= warmup + 2 report-every "
                     "(the first and the last interval after warm-up are compared)\n");
        return false;
    }
    return true;
}

}  // namespace

int main(int argc, char** argv) {
    Options o;
    if (!parse(argc, argv, o)) {
        std::fprintf(stderr,
                     "usage: tavs-bench-soak [--frames N=10000] [--report-every N=1000] [--warmup N=100] "
                     "[--size WxH=256x256] [--max-growth-mb MB=2] [--scene FILE] "
                     "[--only full|hybrid|temporal|host]\n");
        return 2;
    }
    try {
        std::printf(
            "| configuration | frames | RSS (MB) | heap peak (MB) | Vulkan memory (MB) | seconds |\n"
            "|---|---|---|---|---|---|\n");
        std::vector<Summary> all;
        auto wanted = [&](const char* name) { return o.only.empty() || o.only == name; };
        if (wanted("full")) all.push_back(soakTool(o, tavs::frame::ScatterMethod::Full, "full"));
        if (wanted("hybrid")) all.push_back(soakTool(o, tavs::frame::ScatterMethod::Hybrid, "hybrid"));
        if (wanted("temporal")) all.push_back(soakTool(o, tavs::frame::ScatterMethod::Temporal, "temporal"));
        if (wanted("host")) all.push_back(soakHost(o));
        int failures = 0;
        std::printf("\nafter %d warm-up frames, to frame %d:\n", o.warmup, o.frames);
        for (const Summary& s : all) {
            const double heap = s.heapPeakLast - s.heapPeakFirst, dev = s.deviceEnd - s.deviceAtWarmup;
            const bool ok = heap <= o.maxGrowthMb && dev <= 0.0;
            std::printf(
                "  %-14s heap peak %.1f -> %.1f MB (%+.2f), Vulkan memory %.1f -> %.1f MB (%+.2f), RSS %.1f -> %.1f MB "
                "(%+.2f)%s\n",
                s.name.c_str(), s.heapPeakFirst, s.heapPeakLast, heap, s.deviceAtWarmup, s.deviceEnd, dev,
                s.rssAtWarmup, s.rssEnd, s.rssEnd - s.rssAtWarmup, ok ? "" : "  GROWS");
            failures += ok ? 0 : 1;
        }
        if (failures) {
            std::fprintf(stderr,
                         "tavs-bench-soak: memory grew after warm-up (bound: heap peak +%.1f MB, Vulkan memory +0)\n",
                         o.maxGrowthMb);
            return 1;
        }
        return 0;
    } catch (const tavs::Error& e) {
        std::fprintf(stderr, "tavs-bench-soak: %s\n", e.what());
        return 1;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "tavs-bench-soak: %s\n", e.what());
        return 1;
    }
}
