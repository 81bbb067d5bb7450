// Output-path helpers shared by both commands.
#pragma once
#include <string>

namespace tavs::profile {

// Creates the folder a file will be written to; BadInput naming the option if that fails. Called
// before any rendering, so a bad path fails in a second, not after the run.
void prepareOutputPath(const std::string& path, const char* option);

}  // namespace tavs::profile
