#version 460
// Shadow volumes, the bounds' widening, for casters with long edges in the shadow map: up to 32 pieces per
// edge, one per invocation (common/shadow_volume_slab_gs.glsl).
#extension GL_GOOGLE_include_directive : require
#include "common/frame.glsl"
#include "common/shadow_minmax.glsl"
#include "common/silhouette.glsl"
#define SLAB_PIECES 32
#include "common/shadow_volume_slab_gs.glsl"
