// The tools' one way of running CLI11 on the command line, so every tool answers --help and bad
// arguments alike.
#pragma once
#include <optional>

#include <CLI/CLI.hpp>

namespace tavs::tools {

// Parses argv into `app`. Returns the exit code when the tool should stop: 0 after printing --help,
// 2 after printing "<tool>: error: <what>" on stderr for a bad argument; nullopt to go on.
std::optional<int> parseOrExit(CLI::App& app, int argc, char** argv, const char* tool);

}  // namespace tavs::tools
