#include "scene/diagnostics.h"

#include <algorithm>

namespace tavs::scene {

std::string oneLine(std::string_view text, size_t maxLength) {
    std::string out;
    out.reserve(std::min(text.size(), maxLength + 3));
    bool pendingSeparator = false;
    for (char c : text) {
        if (c == '\n' || c == '\r' || c == '\t') {
            pendingSeparator = !out.empty();
            continue;
        }
        if (pendingSeparator) {
            out += "; ";
            pendingSeparator = false;
        }
        // Control characters (e.g. from binary garbage) would break the single-line promise too.
        out += (static_cast<unsigned char>(c) < 0x20) ? '?' : c;
        if (out.size() >= maxLength) {
            out += "...";
            break;
        }
    }
    return out;
}

void failInput(const std::string& file, const std::string& element, const std::string& what) {
    std::string message = oneLine(file, 200) + ": ";
    if (!element.empty()) message += oneLine(element, 200) + ": ";
    message += oneLine(what, 400);
    throwBadInput(message);
}

}  // namespace tavs::scene
