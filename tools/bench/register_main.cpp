// tavs-bench-register: how the cost of tavs::VolumetricPass::registerMesh grows with the number of meshes
// already registered. Registers N small meshes (a 24-vertex cube each) on a fresh pass for each N and
// prints the total and per-mesh time; a registration that re-uploaded every earlier mesh would show a
// per-mesh time growing with N. Public API only, on the example host's device.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include "host_vulkan.h"
#include "tavs/tavs.h"

namespace {

struct CubeMesh {
    std::vector<float> positions;
    std::vector<uint32_t> indices;
};

CubeMesh cube() {
    CubeMesh m;
    for (int f = 0; f < 6; ++f) {
        const int axis = f / 2;
        const float side = (f & 1) ? -0.5f : 0.5f;
        const uint32_t base = uint32_t(m.positions.size() / 3);
        for (int c = 0; c < 4; ++c) {
            float p[3];
            p[axis] = side;
            p[(axis + 1) % 3] = (c & 1) ? 0.5f : -0.5f;
            p[(axis + 2) % 3] = (c & 2) ? 0.5f : -0.5f;
            m.positions.insert(m.positions.end(), p, p + 3);
        }
        m.indices.insert(m.indices.end(), {base, base + 1, base + 3, base, base + 3, base + 2});
    }
    return m;
}

}  // namespace

int main(int argc, char** argv) {
    std::vector<uint32_t> counts = {250, 500, 1000, 2000, 4000};
    if (argc > 1) {
        counts.clear();
        for (int i = 1; i < argc; ++i) counts.push_back(uint32_t(std::strtoul(argv[i], nullptr, 10)));
    }
    try {
        host::Device device(host::DeviceOptions{});
        const CubeMesh mesh = cube();
        const tavs::MeshDesc desc{mesh.positions.data(), uint32_t(mesh.positions.size() / 3), mesh.indices.data(),
                                  uint32_t(mesh.indices.size())};
        std::printf("device: %s\n%8s %12s %14s\n", device.deviceName().c_str(), "meshes", "total ms", "us per mesh");
        for (uint32_t n : counts) {
            tavs::Settings settings;
            settings.width = 64;
            settings.height = 64;
            std::unique_ptr<tavs::VolumetricPass> pass;
            if (tavs::createPass(device.hostDevice(2), settings, &pass) != tavs::Status::Ok) {
                std::fprintf(stderr, "tavs-bench-register: createPass failed\n");
                return 1;
            }
            const auto t0 = std::chrono::steady_clock::now();
            for (uint32_t i = 0; i < n; ++i) {
                tavs::MeshId id = 0;
                if (pass->registerMesh(desc, &id) != tavs::Status::Ok) {
                    std::fprintf(stderr, "tavs-bench-register: registerMesh %u failed\n", i);
                    return 1;
                }
            }
            const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
            std::printf("%8u %12.1f %14.1f\n", n, ms, 1000.0 * ms / double(n));
        }
    } catch (const std::exception& e) {
        std::fprintf(stderr, "tavs-bench-register: %s\n", e.what());
        return 1;
    }
    return 0;
}
