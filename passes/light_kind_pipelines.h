// One pipeline per light kind (gpu::kLightSpot, kLightDirectional, kLightPoint: the fragment shader's
// specialization constant 1, shaders/common/light_kind.glsl), each built the first time a frame needs it.
// A SIMD software rasteriser runs both sides of every branch, uniform or not, so a shader specialised to
// its light's kind does not pay for the other kinds' lookups.
#pragma once
#include <array>
#include <cstdint>

#include "passes/pass_frame.h"

namespace tavs::passes {

inline constexpr uint32_t kLightKinds = 3;

// "_spot", "_directional" or "_point": the variant's pipeline name suffix.
const char* lightKindSuffix(uint32_t kind);
// The light kind of the frame's light (spot where there is none: nothing is lit then).
uint32_t lightKindOf(const PassFrame& frame);

class LightKindPipelines {
public:
    LightKindPipelines() = default;
    // desc.fragConstants gets the kind as constant 1 (constant 0 kept, or 0).
    LightKindPipelines(const vk::Context& ctx, vk::GraphicsPipelineDesc desc);
    bool valid() const { return ctx_ != nullptr; }
    const vk::Pipeline& get(uint32_t kind) const;

private:
    const vk::Context* ctx_ = nullptr;
    vk::GraphicsPipelineDesc desc_;
    mutable std::array<vk::Pipeline, kLightKinds> pipelines_;
};

}  // namespace tavs::passes
