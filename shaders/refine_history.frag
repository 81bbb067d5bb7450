#version 460
// The temporal method at a reduced march scale: marks in a stencil (this light's bit) refined pixels by what
// the history holds for them (docs/temporal.md, "At a reduced march scale"). A refined pixel (its cell's
// weight > 0) keeps its march where its cell had a weight in the kept cells and the motion mask does not hold
// it. A moved one (the mask has this light's bit) is marched whole with its volumes where the mask also has a
// footprint bit (its ray may have changed: "whole"), else corrected differentially if its cell was kept.
// kRefineMarkNewCells marks the rest, marched whole without volumes; kRefineMarkUnkept marks the pixels the
// moved set must lose. The others discard.
#extension GL_GOOGLE_include_directive : require
#include "common/shared_types.h"
#include "common/lowres.glsl"

layout(set = 0, binding = kBindingRefineCells) uniform sampler2D refineCells;
layout(set = 0, binding = kBindingPreviousRefineCells) uniform sampler2D previousRefineCells;
layout(set = 0, binding = kBindingMotionMask) uniform usampler2D motionMask;
layout(push_constant) uniform Push { LowresPush push; };

void main() {
    ivec2 p = ivec2(gl_FragCoord.xy);
    LowresFootprint fp = lowresFootprint(p, int(push.scale), ivec2(push.width, push.height));
    ivec2 cell = fp.b[0] + fp.b[3];
    bool refined = texelFetch(refineCells, cell, 0).r > 0.0;
    bool kept = texelFetch(previousRefineCells, cell, 0).r > 0.0;
    uint m = texelFetch(motionMask, p, 0).r;
    bool moved = (m & (push.bits & 0xffu)) != 0u, whole = (m & (push.bits >> 8)) != 0u;
    bool mark = push.mode == kRefineMarkNewCells ? refined && !kept && !(moved && whole) : !(refined && (kept || whole));
    if (!mark) discard;
}
