// One place that formats load errors: "<file>: <element>: <what>", always a single line (newlines
// from third-party messages are folded, very long ones are cut) so CLIs and logs stay grep-able.
#pragma once
#include <string>
#include <string_view>
#include <vector>

#include "core/error.h"
#include "scene/scene.h"

namespace tavs::scene {

// Folds newlines/tabs into "; " and cuts the text to `maxLength` characters (tinygltf, for example,
// echoes whole base64 data URIs into its messages).
std::string oneLine(std::string_view text, size_t maxLength = 300);

// Throws tavs::Error(BadInput) with "<file>: <element>: <what>" (element may be empty).
[[noreturn]] void failInput(const std::string& file, const std::string& element, const std::string& what);

// "<file>: <element>: <message>", one line, as failInput formats an error.
std::string formatWarning(const std::string& file, const Warning& warning);

// The loader's warnings in the order they were found. One message for many elements (a texture on
// every material) is one warning that names the first element and counts the others.
class WarningList {
public:
    void add(const std::string& element, const std::string& message);
    std::vector<Warning> take();

private:
    struct Entry {
        Warning warning;
        size_t more = 0;
    };
    std::vector<Entry> entries_;
};

}  // namespace tavs::scene
