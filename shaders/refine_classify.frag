#version 460
// Reduced-resolution marching: marks in a stencil (this light's bit) pixels by the refine cells
// (refine_cells.comp: 1 where a footprint is marched again at full resolution): kRefineMarkCells those of
// marked cells, what march_refine marches; kRefineMarkUnrefined those of the others (the temporal method
// clears their bit). Unmarked pixels discard, so only marked ones write the stencil.
#extension GL_GOOGLE_include_directive : require
#include "common/shared_types.h"
#include "common/lowres.glsl"

layout(set = 0, binding = kBindingRefineCells) uniform sampler2D refineCells;
layout(push_constant) uniform Push { LowresPush push; };

void main() {
    LowresFootprint fp = lowresFootprint(ivec2(gl_FragCoord.xy), int(push.scale), ivec2(push.width, push.height));
    bool marked = texelFetch(refineCells, fp.b[0] + fp.b[3], 0).r > 0.0;
    if (marked == (push.mode == kRefineMarkUnrefined)) discard;
}
