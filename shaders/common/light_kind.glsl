// Specialization constant 1 of the shaders that light with one light: its kind (kLightSpot,
// kLightDirectional, kLightPoint), one pipeline each (passes/light_kind_pipelines.h), so a shader evaluates
// only its own light's integral and lookup: a SIMD rasteriser runs both sides of a branch, uniform or not.
#ifndef TAVS_LIGHT_KIND_GLSL
#define TAVS_LIGHT_KIND_GLSL
#include "common/shared_types.h"

layout(constant_id = 1) const uint kLightKind = kLightSpot;

#endif
