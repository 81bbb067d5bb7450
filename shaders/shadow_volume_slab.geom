#version 460
// Shadow volumes, the bounds' widening, for casters whose edges are short in the shadow map: one piece per
// edge (common/shadow_volume_slab_gs.glsl).
#extension GL_GOOGLE_include_directive : require
#include "common/frame.glsl"
#include "common/shadow_minmax.glsl"
#include "common/silhouette.glsl"
#define SLAB_PIECES 1
#include "common/shadow_volume_slab_gs.glsl"
