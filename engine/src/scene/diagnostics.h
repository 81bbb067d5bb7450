// One place that formats load errors: "<file>: <element>: <what>", always a single line (newlines
// from third-party messages are folded, very long ones are cut) so CLIs and logs stay grep-able.
#pragma once
#include <string>
#include <string_view>

#include "core/error.h"

namespace tavs::scene {

// Folds newlines/tabs into "; " and cuts the text to `maxLength` characters (tinygltf, for example,
// echoes whole base64 data URIs into its messages).
std::string oneLine(std::string_view text, size_t maxLength = 300);

// Throws tavs::Error(BadInput) with "<file>: <element>: <what>" (element may be empty).
[[noreturn]] void failInput(const std::string& file, const std::string& element, const std::string& what);

}  // namespace tavs::scene
