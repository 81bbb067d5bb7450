// Options shared by tavs-render and tavs-profile: scene, size, medium overrides, shadow settings.
// Parsing is CLI11's; the values are validated here so both tools reject the same bad input the same way.
#pragma once
#include <optional>
#include <string>

#include <CLI/CLI.hpp>
#include <glm/glm.hpp>

#include "render/renderer.h"
#include "scene/scene.h"

namespace tavs::tools {

struct SceneOptions {
    std::string scenePath;  // empty = the bundled default scene
    std::string size = "512x512";
    std::string sigmaA, sigmaS;  // "x" or "r,g,b"
    std::optional<float> g;
    uint32_t shadowMapSize = 1024;
    int pcfRadius = 1;
    float biasConstant = 1.25f, biasSlope = 4.0f;  // as frame::ShadowMapSettings
    float ambient = 0.02f;
    std::string method = "hybrid";
    uint32_t steps = 64;
    std::string march = "plain";
    uint32_t scale = 1;                       // reduced-resolution marching: 1, 2 or 4 (RendererSettings::marchScale)
    std::optional<uint32_t> refresh;          // temporal method: a full frame every N frames (0 = never)
    std::optional<std::string> differential;  // temporal method: "on" / "off" (TemporalSettings::differential)
    bool strict = false;       // a scene warning (something the file holds that tavs ignores) is an error
    std::optional<int> light;  // render only this light (0-based index into the scene's lights)
};

void addSceneOptions(CLI::App& app, SceneOptions& o);
std::string defaultScenePath();
// Loads the scene (or the default), applies defaults and the medium overrides. Prints each of the
// scene's warnings as one line "<tool>: warning: <file>: <element>: <what>" on stderr; with --strict
// a warning throws BadInput instead (exit 2, the first warning as the one error line). With --light N only
// the scene's light N is kept (BadInput when there is no light N). Throws tavs::Error.
scene::Scene loadSceneWithOverrides(const SceneOptions& o, const char* tool);
// The one place method names map to the renderer (--method, tavs-profile sweep's --methods).
render::RendererSettings rendererSettings(const SceneOptions& o);
// "plain" | "minmax"; nullopt for anything else.
std::optional<frame::MarchMode> marchModeFromName(const std::string& name);
const char* marchModeName(frame::MarchMode m);
// "full" | "hybrid" | "temporal"; nullopt for anything else.
std::optional<frame::ScatterMethod> scatterMethodFromName(const std::string& name);
// Throws BadInput naming `option` for unknown names.
void checkMethodName(const std::string& name, const char* option);
// "on" -> true, "off" -> false; throws BadInput naming `option` for anything else.
bool parseOnOff(const std::string& value, const char* option);
// 1, 2 or 4 (RendererSettings::marchScale); throws BadInput naming `option` for anything else.
uint32_t checkedMarchScale(uint32_t scale, const char* option);
// "512x384" -> (512, 384); throws BadInput naming the option.
void parseSize(const std::string& text, uint32_t& w, uint32_t& h);
glm::vec3 parseRgb(const std::string& text, const char* option);

// Maps an exception to the tools' exit codes: 2 bad input, 1 runtime/Vulkan failure. Prints one line.
int reportError(const char* tool, const std::exception& e);

}  // namespace tavs::tools
