// Validation of the host's tavs::Settings against the ranges tavs/tavs.h documents (the renderer's own
// limits), before anything is created or changed.
#pragma once
#include "tavs/tavs.h"

namespace tavs {

// Throws BadInput naming the first field out of range.
void validateSettings(const Settings& s);

}  // namespace tavs
