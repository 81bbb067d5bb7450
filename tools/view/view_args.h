// tavs-view's command line. Bad arguments give one line naming the problem (and the usage) and exit 2.
#pragma once
#include <cstdint>
#include <optional>
#include <string>

#include "compose_pass.h"
#include "tavs/tavs.h"

namespace view {

struct ViewArgs {
    std::string scene;       // default: the bundled default scene
    std::string screenshot;  // .png: the displayed image; .exr: the linear radiance (RGB float)
    uint32_t width = 640, height = 480;
    int frames = 0;  // 0: until the window closes
    bool validation = false, showMask = false;
    ViewMode mode = ViewMode::Beauty;
    float exposure = 1.0f;
    tavs::Method method = tavs::Method::Temporal;
};

// The arguments, or nullopt after printing the error and the usage to stderr.
std::optional<ViewArgs> parseViewArgs(int argc, char** argv, const std::string& defaultScene);

}  // namespace view
