#include "api/settings_check.h"

#include <cmath>
#include <string>

#include "core/error.h"

namespace tavs {
namespace {

void checkRange(const char* field, uint32_t v, uint32_t lo, uint32_t hi) {
    if (v < lo || v > hi)
        throwBadInput(std::string("Settings.") + field + " must be " + std::to_string(lo) + ".." + std::to_string(hi) +
                      " (got " + std::to_string(v) + ")");
}

}  // namespace

void validateSettings(const Settings& s) {
    checkRange("width", s.width, 1, 16384);
    checkRange("height", s.height, 1, 16384);
    if (s.method != Method::Full && s.method != Method::Hybrid && s.method != Method::Temporal)
        throwBadInput("Settings.method must be Full, Hybrid or Temporal");
    checkRange("steps", s.steps, 1, 4096);
    if (s.march != March::Plain && s.march != March::Minmax) throwBadInput("Settings.march must be Plain or Minmax");
    if (s.marchScale != 1 && s.marchScale != 2 && s.marchScale != 4)
        throwBadInput("Settings.marchScale must be 1, 2 or 4 (got " + std::to_string(s.marchScale) + ")");
    if (!(s.maskThreshold >= 0.0f && s.maskThreshold <= 1.0f))
        throwBadInput("Settings.maskThreshold must be in [0, 1]");
    if (!(s.maskDilationTexels >= 1.5f && s.maskDilationTexels <= 64.0f))
        throwBadInput("Settings.maskDilationTexels must be in [1.5, 64] (bilinear lookups need sqrt(2))");
    checkRange("shadowMapSize", s.shadowMapSize, 16, 16384);
    if (!(s.shadowBiasConstant >= 0.0f) || !std::isfinite(s.shadowBiasConstant))
        throwBadInput("Settings.shadowBiasConstant must be finite and >= 0");
    if (!(s.shadowBiasSlope >= 0.0f) || !std::isfinite(s.shadowBiasSlope))
        throwBadInput("Settings.shadowBiasSlope must be finite and >= 0");
}

}  // namespace tavs
