#version 460
// The temporal method at a reduced march scale: marks in a stencil (this light's bit, LowresPush::mode) the
// refined pixels without a kept marched value that did not move: their cell is marked now and not in the
// cells the history was refined by, and the motion mask does not hold them (the moved refined pixels are
// marched apart, with their shadow volumes). The rest discard.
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
    if (texelFetch(refineCells, cell, 0).r < 0.5 || texelFetch(previousRefineCells, cell, 0).r >= 0.5 ||
        (texelFetch(motionMask, p, 0).r & push.mode) != 0u)
        discard;
}
