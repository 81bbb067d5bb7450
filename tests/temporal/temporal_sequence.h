// Renders an animated scene's frames t = k / 30 with one renderer (history carried from frame to frame)
// and keeps each frame's scatter, mask, surface and distance AOVs and the temporal decision. Shared by the temporal tests.
#pragma once
#include <algorithm>
#include <cmath>
#include <vector>

#include "render/renderer.h"
#include "support/gpu_test.h"
#include "vk/command_runner.h"

namespace tavs::test {

struct Sequence {
    std::vector<std::vector<float>> scatter, mask, surface, distance;
    std::vector<render::TemporalDecision> decisions;
};

// The largest RGB difference between two RGBA images and the reference's RGB peak.
struct ImageDiff {
    float worst = 0.0f, peak = 0.0f;
};
inline ImageDiff diffAgainst(const std::vector<float>& got, const std::vector<float>& reference) {
    ImageDiff d;
    for (size_t i = 0; i < reference.size(); ++i) {
        if (i % 4 == 3) continue;
        d.peak = std::max(d.peak, reference[i]);
        d.worst = std::max(d.worst, std::abs(got[i] - reference[i]));
    }
    return d;
}

inline Sequence renderSequence(const scene::Scene& scene, frame::ScatterMethod method, int frames, uint32_t size, uint32_t steps,
                               uint32_t shadowMapSize, int pcfRadius = 1) {
    auto& ctx = gpuContext();
    render::RendererSettings settings;
    settings.width = settings.height = size;
    settings.method = method;
    settings.steps = steps;
    settings.shadow.size = shadowMapSize;
    settings.surface.pcfRadius = pcfRadius;
    vk::CommandRunner runner(ctx, 1);
    render::Renderer renderer(ctx, settings);
    renderer.setScene(scene);
    Sequence out;
    for (int k = 0; k < frames; ++k) {
        render::FrameRequest req;
        req.time = double(k) / 30.0;
        req.readback = {render::Aov::Scatter, render::Aov::Mask, render::Aov::Surface, render::Aov::Depth};
        VkCommandBuffer cmd = runner.begin(uint64_t(k));
        renderer.record(cmd, uint64_t(k), req);
        runner.submit();
        runner.waitIdle();
        out.scatter.push_back(renderer.readAov(render::Aov::Scatter, uint64_t(k)));
        out.mask.push_back(renderer.readAov(render::Aov::Mask, uint64_t(k)));
        out.surface.push_back(renderer.readAov(render::Aov::Surface, uint64_t(k)));
        out.distance.push_back(renderer.readAov(render::Aov::Depth, uint64_t(k)));
        out.decisions.push_back(renderer.lastTemporal());
    }
    return out;
}

}  // namespace tavs::test
