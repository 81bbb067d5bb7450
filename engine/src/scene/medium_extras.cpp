#include "scene/medium_extras.h"

#include <cfloat>
#include <cmath>

#include <fmt/format.h>

#include "scene/diagnostics.h"

namespace tavs::scene {
namespace {

using nlohmann::json;

glm::vec3 coefficient(const json& v, const std::string& file, const std::string& element) {
    double c[3] = {0, 0, 0};
    if (v.is_number()) {
        c[0] = c[1] = c[2] = v.get<double>();
    } else if (v.is_array() && v.size() == 3 && v[0].is_number() && v[1].is_number() && v[2].is_number()) {
        for (size_t i = 0; i < 3; ++i) c[i] = v[i].get<double>();
    } else {
        failInput(file, element,
                  fmt::format("expected a number or an array of 3 numbers, got {}",
                              v.is_array() ? fmt::format("an array of {}", v.size()) : v.type_name()));
    }
    // Range-check in double: converting an out-of-range double to float is undefined behaviour.
    for (double x : c)
        if (!std::isfinite(x) || x < 0.0 || x > double(FLT_MAX))
            failInput(file, element, "coefficients must be finite and non-negative");
    return glm::vec3(float(c[0]), float(c[1]), float(c[2]));
}

}  // namespace

std::optional<Medium> parseMediumExtras(const json& extras, const std::string& file, const std::string& element) {
    if (!extras.is_object()) return std::nullopt;
    auto tavs = extras.find("tavs");
    if (tavs == extras.end()) return std::nullopt;
    const std::string tpath = element + ".tavs";
    if (!tavs->is_object()) failInput(file, tpath, fmt::format("expected an object, got {}", tavs->type_name()));
    auto med = tavs->find("medium");
    if (med == tavs->end()) return std::nullopt;
    const std::string mpath = tpath + ".medium";
    if (!med->is_object()) failInput(file, mpath, fmt::format("expected an object, got {}", med->type_name()));

    Medium medium;
    medium.fromFile = true;
    for (auto it = med->begin(); it != med->end(); ++it) {
        const std::string field = mpath + "." + it.key();
        if (it.key() == "sigma_a") {
            medium.sigmaA = coefficient(it.value(), file, field);
        } else if (it.key() == "sigma_s") {
            medium.sigmaS = coefficient(it.value(), file, field);
        } else if (it.key() == "g") {
            if (!it.value().is_number())
                failInput(file, field, fmt::format("expected a number, got {}", it.value().type_name()));
            const double g = it.value().get<double>();
            // |g| -> 1 makes Henyey-Greenstein a delta peak: (-1, 1) strictly.
            if (!(g > -1.0 && g < 1.0)) failInput(file, field, fmt::format("{} is not in (-1, 1)", g));
            medium.g = static_cast<float>(g);
        } else {
            failInput(file, field, "unknown property (expected sigma_a, sigma_s, g)");
        }
    }
    return medium;
}

}  // namespace tavs::scene
