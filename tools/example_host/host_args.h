// Command-line values tavs-example-host and tavs-view read alike. Both parse their few flags by hand,
// so that a host of the public API needs no argument library.
#pragma once
#include <cstdint>
#include <optional>
#include <string>

#include "tavs/tavs.h"

namespace host {

std::optional<tavs::Method> methodFromName(const std::string& name);  // full | hybrid | temporal
const char* methodName(tavs::Method method);
// "WxH" with W, H > 0; false (sizes untouched) otherwise.
bool parseSize(const char* text, uint32_t& width, uint32_t& height);

}  // namespace host
