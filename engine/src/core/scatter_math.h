// C++ face of the scattering maths: the very text of shaders/common/scatter_math.glsl, compiled as C++
// (float, glm) inside namespace tavs::sm, so the engine, the tools and the tests evaluate exactly the
// formulas the shaders do. The GLSL file documents the method, the sign conventions and the guards.
//
//   tavs::sm::SmSpotRay r = tavs::sm::smSpotRaySetup(o, w, light, tHit);
//   glm::vec3 L = tavs::sm::smSpotSegment(r, light, medium, t0, t1);
//
// Only the common subset of GLSL and C++ may be used in the .glsl; the macros below bridge the rest:
//   SM_FN        "inline" (one definition in every translation unit)
//   SM_INOUT(T)  "T&"     (GLSL "inout T")
//   SM_ROLLED    nothing  (GLSL "[[dont_unroll]]", which only matters to a shader compiler)
#pragma once

#include <glm/glm.hpp>

namespace tavs::sm {
using namespace glm;  // vec3, dot, cross, clamp, exp, atan(y, x), fma, ... with their GLSL meaning

#define SM_CPP 1
#define SM_FN inline
#define SM_INOUT(T) T&
#define SM_ROLLED
#include "shaders/common/scatter_math.glsl"
#undef SM_ROLLED
#undef SM_INOUT
#undef SM_FN
#undef SM_CPP

}  // namespace tavs::sm
