// tavs-profile: `tavs-profile SCENE ...` profiles one configuration; `tavs-profile sweep SCENE ...`
// measures run time against error over a grid. (A scene file literally named "sweep": pass ./sweep.)
#include <cstring>
#include <string>

#include "tools/common/cli_options.h"
#include "tools/profile/commands.h"

int main(int argc, char** argv) {
    try {
        if (argc > 1 && std::strcmp(argv[1], "sweep") == 0) {
            std::string name = "tavs-profile sweep";
            argv[1] = name.data();
            return tavs::profile::sweepCommand(argc - 1, argv + 1);
        }
        return tavs::profile::profileCommand(argc, argv);
    } catch (const std::exception& e) {
        return tavs::tools::reportError("tavs-profile", e);
    }
}
