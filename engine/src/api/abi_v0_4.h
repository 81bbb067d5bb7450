// The 0.2 - 0.4 layouts of the structs FrameInputs changed in 0.5 (Light gained `range`, FrameInputs its
// additional lights): a host built against such a header passes these, and record() reads them as such
// (HostDevice::headerVersion). The other members' types are unchanged since 0.2.
#pragma once
#include <cstddef>
#include <cstdint>

#include "tavs/tavs.h"

namespace tavs::abi_v0_4 {

struct Light {
    LightType type;
    float position[3];
    float direction[3];
    float color[3];
    float intensity;
    float innerConeAngle;
    float outerConeAngle;
};

struct FrameInputs {
    DepthInput depth;
    const ShadowMapInput* shadowMap;
    Camera camera;
    Light light;
    Medium medium;
    const Instance* instances;
    uint32_t instanceCount;
    bool reset;
};

// What the 0.4 header gave on the 64-bit targets tavs ships for (x86-64 and AArch64, LP64).
static_assert(sizeof(void*) != 8 || sizeof(Light) == 52, "abi_v0_4::Light must be the 0.4 layout");
static_assert(sizeof(void*) != 8 ||
                  (sizeof(FrameInputs) == 288 && offsetof(FrameInputs, shadowMap) == 48 &&
                   offsetof(FrameInputs, camera) == 56 && offsetof(FrameInputs, light) == 188 &&
                   offsetof(FrameInputs, medium) == 240 && offsetof(FrameInputs, instances) == 272 &&
                   offsetof(FrameInputs, instanceCount) == 280 && offsetof(FrameInputs, reset) == 284),
              "abi_v0_4::FrameInputs must be the 0.4 layout");

// The 0.5 struct with the 0.4 one's values: one light, of infinite range.
inline tavs::FrameInputs upgraded(const FrameInputs& old) {
    tavs::FrameInputs in;
    in.depth = old.depth;
    in.shadowMap = old.shadowMap;
    in.camera = old.camera;
    in.light.type = old.light.type;
    for (int k = 0; k < 3; ++k) {
        in.light.position[k] = old.light.position[k];
        in.light.direction[k] = old.light.direction[k];
        in.light.color[k] = old.light.color[k];
    }
    in.light.intensity = old.light.intensity;
    in.light.innerConeAngle = old.light.innerConeAngle;
    in.light.outerConeAngle = old.light.outerConeAngle;
    in.medium = old.medium;
    in.instances = old.instances;
    in.instanceCount = old.instanceCount;
    in.reset = old.reset;
    return in;
}

}  // namespace tavs::abi_v0_4
