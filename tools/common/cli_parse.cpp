#include "tools/common/cli_parse.h"

#include <cstdio>

namespace tavs::tools {

std::optional<int> parseOrExit(CLI::App& app, int argc, char** argv, const char* tool) {
    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        std::fprintf(stderr, "%s: error: %s\n", tool, e.what());
        return 2;
    }
    return std::nullopt;
}

}  // namespace tavs::tools
