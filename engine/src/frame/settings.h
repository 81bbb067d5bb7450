// Quality settings the passes and the renderer share: the shadow map's size and bias, the surface
// shading, and the scatter method. Plain values, compared whole by the temporal method's history key.
#pragma once
#include <cstdint>

#include <glm/glm.hpp>

namespace tavs::frame {

struct ShadowMapSettings {
    uint32_t size = 1024;
    float biasConstant = 1.25f;  // in units of the depth format's minimum resolvable difference
    // PCF radius r reads (r + 1/2) texels along x and y (bilinear 2x2 compare), where a receiving plane's
    // depth changes by up to 2 (r + 1/2) m, m the slope Vulkan's factor scales: 3 m for r = 1, plus margin.
    float biasSlope = 4.0f;
    // Stored depths lie no nearer the light than the geometry while the biases push them away.
    bool depthBounded() const { return biasConstant >= 0.0f && biasSlope >= 0.0f; }
    friend bool operator==(const ShadowMapSettings&, const ShadowMapSettings&) = default;
};

struct SurfaceSettings {
    glm::vec3 ambient{0.02f};
    int pcfRadius = 1;
    uint32_t shadowMapSize = 1024;
};

// full: march every pixel; hybrid: shadow-volume bounded marching every frame; temporal: hybrid on the
// first frame, then only the pixels of the motion mask (Lin et al. 2013), the rest reused exactly.
enum class ScatterMethod : uint32_t { Full = 0, Hybrid = 1, Temporal = 2 };

// How the marcher visits the cells (steps) a method marches (docs/scattering.md): plain samples every one;
// minmax decides runs of cells lit or dark through the shadow map's min/max pyramid and samples only the
// rest. Both give the same sum up to float rounding.
enum class MarchMode : uint32_t { Plain = 0, Minmax = 1 };

// Reduced-resolution marching (docs/scattering.md, "Reduced-resolution marching"): one pixel of each
// scale x scale block is marched, the rest upsampled by depth, and the pixels this rule marks marched again
// at full resolution (shaders/common/lowres.glsl, refine_cells.comp).
struct RefineRule {
    float depthTolerance = 0.05f;  // a footprint whose max / min camera distance exceeds 1 + this is a depth edge
    // Samples curving by more than this x their level mark a boundary (shaders/refine_cells.comp).
    float valueTolerance = 0.1f;
    // Cells whose curvature lies within this fraction below the value tolerance are marched too, and their
    // pixels blend the march with the upsample by a weight rising from 0 to 1 across the band, so the image
    // is a continuous function of the samples (a sample that moves by a rounding moves the image by about
    // as much, where a hard threshold could flip a cell).
    float blendBand = 0.25f;
    friend bool operator==(const RefineRule&, const RefineRule&) = default;
};

}  // namespace tavs::frame
