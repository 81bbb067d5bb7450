#include "host_args.h"

#include <cstdio>

namespace host {

std::optional<tavs::Method> methodFromName(const std::string& name) {
    if (name == "full") return tavs::Method::Full;
    if (name == "hybrid") return tavs::Method::Hybrid;
    if (name == "temporal") return tavs::Method::Temporal;
    return std::nullopt;
}

const char* methodName(tavs::Method method) {
    return method == tavs::Method::Full ? "full" : method == tavs::Method::Hybrid ? "hybrid" : "temporal";
}

bool parseSize(const char* text, uint32_t& width, uint32_t& height) {
    unsigned w = 0, h = 0;
    char extra = 0;
    if (std::sscanf(text, "%ux%u%c", &w, &h, &extra) != 2 || w == 0 || h == 0) return false;
    width = w;
    height = h;
    return true;
}

}  // namespace host
