#version 460
// Reduced-resolution marching: marks in the stencil (this light's bit) the pixels march_refine marches at
// full resolution, those whose footprint refine_cells.comp gave a weight. Unmarked pixels discard, so only
// marked ones write the stencil.
#extension GL_GOOGLE_include_directive : require
#include "common/shared_types.h"
#include "common/lowres.glsl"

layout(set = 0, binding = kBindingRefineCells) uniform sampler2D refineCells;
layout(push_constant) uniform Push { LowresPush push; };

void main() {
    LowresFootprint fp = lowresFootprint(ivec2(gl_FragCoord.xy), int(push.scale), ivec2(push.width, push.height));
    if (texelFetch(refineCells, fp.b[0] + fp.b[3], 0).r <= 0.0) discard;
}
