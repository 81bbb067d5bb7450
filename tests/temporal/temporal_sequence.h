// Renders an animated scene's frames t = k / 30 with one renderer (history carried from frame to frame)
// and keeps each frame's scatter, mask, surface and distance AOVs and the temporal decision. Shared by
// the temporal tests.
#pragma once
#include <string>
#include <vector>

#include "render/renderer.h"
#include "support/gpu_test.h"
#include "support/image_diff.h"
#include "vk/command_runner.h"

namespace tavs::test {

struct Sequence {
    std::vector<std::vector<float>> scatter, mask, surface, distance;
    std::vector<render::TemporalDecision> decisions;
    std::vector<std::vector<std::string>> plans;  // the passes each frame ran
};

inline Sequence renderSequence(const scene::Scene& scene, frame::ScatterMethod method, int frames, uint32_t size,
                               uint32_t steps, uint32_t shadowMapSize, int pcfRadius = 1,
                               frame::MarchMode march = frame::MarchMode::Plain,
                               const render::TemporalSettings& temporal = {}, uint32_t marchScale = 1) {
    render::RendererSettings settings;
    settings.width = settings.height = size;
    settings.method = method;
    settings.steps = steps;
    settings.shadow.size = shadowMapSize;
    settings.surface.pcfRadius = pcfRadius;
    settings.march = march;
    settings.temporal = temporal;
    settings.marchScale = marchScale;
    TestRenderer run(scene, settings);
    render::Renderer& renderer = run.renderer();
    Sequence out;
    for (int k = 0; k < frames; ++k) {
        run.frame(uint64_t(k),
                  animationFrame(k, 30.0,
                                 {render::Aov::Scatter, render::Aov::Mask, render::Aov::Surface, render::Aov::Depth}));
        out.scatter.push_back(renderer.readAov(render::Aov::Scatter, uint64_t(k)));
        out.mask.push_back(renderer.readAov(render::Aov::Mask, uint64_t(k)));
        out.surface.push_back(renderer.readAov(render::Aov::Surface, uint64_t(k)));
        out.distance.push_back(renderer.readAov(render::Aov::Depth, uint64_t(k)));
        out.decisions.push_back(renderer.lastTemporal());
        out.plans.emplace_back();
        for (const auto& p : renderer.lastPlan().passes) out.plans.back().push_back(p.name);
    }
    return out;
}

}  // namespace tavs::test
