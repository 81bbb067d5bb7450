#include "passes/light_kind_pipelines.h"

#include "core/error.h"

namespace tavs::passes {

const char* lightKindSuffix(uint32_t kind) {
    return kind == gpu::kLightDirectional ? "_directional" : kind == gpu::kLightPoint ? "_point" : "_spot";
}

uint32_t lightKindOf(const PassFrame& frame) {
    return frame.light ? frame::gpuLightKind(frame.light->type) : gpu::kLightSpot;
}

LightKindPipelines::LightKindPipelines(const vk::Context& ctx, vk::GraphicsPipelineDesc desc)
    : ctx_(&ctx), desc_(std::move(desc)) {}

const vk::Pipeline& LightKindPipelines::get(uint32_t kind) const {
    if (!valid() || kind >= kLightKinds)
        throw Error(ErrorKind::Runtime, "light-kind pipelines: no pipeline for light kind " + std::to_string(kind));
    vk::Pipeline& p = pipelines_[kind];
    if (p.handle()) return p;
    vk::GraphicsPipelineDesc d = desc_;
    d.fragConstants.resize(2, 0u);
    d.fragConstants[1] = kind;
    d.name += lightKindSuffix(kind);
    p = vk::Pipeline(*ctx_, d);
    return p;
}

}  // namespace tavs::passes
