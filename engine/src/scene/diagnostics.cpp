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

std::string formatWarning(const std::string& file, const Warning& warning) {
    std::string line = oneLine(file, 200) + ": ";
    if (!warning.element.empty()) line += oneLine(warning.element, 200) + ": ";
    return line + oneLine(warning.message, 400);
}

void WarningList::add(const std::string& element, const std::string& message) {
    for (Entry& e : entries_)
        if (e.warning.message == message) {
            ++e.more;
            return;
        }
    entries_.push_back({{oneLine(element, 200), oneLine(message, 400)}, 0});
}

std::vector<Warning> WarningList::take() {
    std::vector<Warning> out;
    out.reserve(entries_.size());
    for (Entry& e : entries_) {
        if (e.more > 0)
            e.warning.message +=
                " (and " + std::to_string(e.more) + (e.more == 1 ? " more element)" : " more elements)");
        out.push_back(std::move(e.warning));
    }
    entries_.clear();
    return out;
}

}  // namespace tavs::scene
