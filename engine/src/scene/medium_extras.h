// The participating medium stored in glTF `extras` (glTF has no standard property for it):
//   "extras": {"tavs": {"medium": {"sigma_a": s | [r, g, b], "sigma_s": s | [r, g, b], "g": g}}}
// Read from the raw JSON rather than tinygltf::Value, which drops nulls and empty containers and
// truncates integers, so a wrong type would go unnoticed.
#pragma once
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "scene/scene.h"

namespace tavs::scene {

// `extras` is any JSON value (extras are free-form; only extras.tavs is ours). `element` names it in
// messages (e.g. "scenes[0].extras"). Returns nothing when there is no extras.tavs.medium; throws
// BadInput for a wrong type, a negative or non-finite coefficient, |g| >= 1 or an unknown field.
std::optional<Medium> parseMediumExtras(const nlohmann::json& extras, const std::string& file,
                                        const std::string& element);

}  // namespace tavs::scene
