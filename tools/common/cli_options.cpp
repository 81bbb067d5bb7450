#include "tools/common/cli_options.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "core/error.h"
#include "scene/defaults.h"
#include "scene/diagnostics.h"
#include "scene/gltf_loader.h"

#ifndef TAVS_SOURCE_DIR
#define TAVS_SOURCE_DIR "."
#endif

namespace tavs::tools {

void addSceneOptions(CLI::App& app, SceneOptions& o) {
    app.add_option("scene", o.scenePath,
                   "glTF 2.0 scene (.gltf or .glb); default: the bundled box room with the bunny");
    app.add_option("--size", o.size, "image size WxH")->capture_default_str();
    app.add_option("--sigma-a", o.sigmaA, "absorption coefficient per scene unit: x or r,g,b (overrides the scene)");
    app.add_option("--sigma-s", o.sigmaS, "scattering coefficient per scene unit: x or r,g,b (overrides the scene)");
    app.add_option("--g", o.g, "Henyey-Greenstein asymmetry in (-1, 1) (overrides the scene)");
    app.add_option("--shadow-map", o.shadowMapSize, "shadow map resolution (texels per side, 16..16384)")
        ->capture_default_str();
    app.add_option("--pcf", o.pcfRadius, "PCF kernel radius in texels (0..4): (2r+1)^2 comparison taps")
        ->capture_default_str();
    app.add_option("--bias", o.biasConstant, "shadow map constant depth bias (depth-format units)")
        ->capture_default_str();
    app.add_option("--slope-bias", o.biasSlope, "shadow map slope-scaled depth bias")->capture_default_str();
    app.add_option("--ambient", o.ambient, "ambient radiance on surfaces")->capture_default_str();
    app.add_option(
           "--method", o.method,
           "in-scatter method: full (march every pixel), hybrid (shadow volumes bound the marching) or temporal "
           "(hybrid, then re-marching only the pixels moving objects can change)")
        ->capture_default_str();
    app.add_option("--refresh", o.refresh, "temporal method only: force a full frame every N frames (0 = never)");
    app.add_option("--differential", o.differential,
                   "temporal method only: on (default) corrects masked pixels whose ray did not change by the cells "
                   "whose shadow lookups changed; off marches them whole (the same image up to rounding)");
    app.add_option("--steps", o.steps, "marching steps per marched interval (1..4096)")->capture_default_str();
    app.add_flag("--strict", o.strict,
                 "fail (exit 2) when the scene holds anything tavs does not render, instead of warning");
    app.add_option("--light", o.light,
                   "render only light N of the scene (0-based, in node order; the default scene has light 0 only)");
    app.add_option("--march", o.march,
                   "how the marched steps are visited: plain (sample every step) or minmax (decide runs of steps lit "
                   "or dark through the shadow map's min/max pyramid, sample the rest); the same image either way")
        ->capture_default_str();
    app.add_option("--scale", o.scale,
                   "march one pixel per SxS block (1, 2 or 4), upsample by depth and re-march at full resolution the "
                   "pixels at depth edges and shadow boundaries; 1 marches every pixel")
        ->capture_default_str();
}

std::string defaultScenePath() {
    namespace fs = std::filesystem;
    const fs::path candidates[] = {fs::path(TAVS_SOURCE_DIR) / "assets" / "default_scene.glb",
                                   fs::path("/usr/local/share/tavs/default_scene.glb"),
                                   fs::path("/usr/share/tavs/default_scene.glb")};
    for (const auto& c : candidates)
        if (fs::exists(c)) return c.string();
    return candidates[0].string();
}

void parseSize(const std::string& text, uint32_t& w, uint32_t& h) {
    unsigned long a = 0, b = 0;
    char x = 0, extra = 0;
    if (std::sscanf(text.c_str(), "%lu%c%lu%c", &a, &x, &b, &extra) != 3 || (x != 'x' && x != 'X') || a == 0 ||
        b == 0 || a > 16384 || b > 16384)
        throwBadInput("--size: expected WxH with 1 <= W, H <= 16384, got '" + text + "'");
    w = uint32_t(a);
    h = uint32_t(b);
}

glm::vec3 parseRgb(const std::string& text, const char* option) {
    std::vector<float> v;
    std::stringstream ss(text);
    std::string item;
    while (std::getline(ss, item, ',')) {
        try {
            size_t used = 0;
            float f = std::stof(item, &used);
            if (used != item.size()) throw std::invalid_argument(item);
            v.push_back(f);
        } catch (const std::exception&) {
            throwBadInput(std::string(option) + ": '" + text + "' is not a number or r,g,b");
        }
    }
    if (v.size() != 1 && v.size() != 3)
        throwBadInput(std::string(option) + ": expected x or r,g,b, got '" + text + "'");
    glm::vec3 c = v.size() == 1 ? glm::vec3(v[0]) : glm::vec3(v[0], v[1], v[2]);
    for (int i = 0; i < 3; ++i)
        if (!std::isfinite(c[i]) || c[i] < 0.0f)
            throwBadInput(std::string(option) + ": must be finite and >= 0, got '" + text + "'");
    return c;
}

scene::Scene loadSceneWithOverrides(const SceneOptions& o, const char* tool) {
    scene::Scene s = scene::loadScene(o.scenePath.empty() ? defaultScenePath() : o.scenePath);
    if (o.strict && !s.warnings.empty()) {
        // One error line: the first warning, and how many more there are.
        const size_t more = s.warnings.size() - 1;
        throwBadInput(scene::formatWarning(s.sourcePath, s.warnings[0]) + " (--strict" +
                      (more ? "; " + std::to_string(more) + (more == 1 ? " more warning)" : " more warnings)") : ")"));
    }
    for (const scene::Warning& w : s.warnings)
        std::fprintf(stderr, "%s: warning: %s\n", tool, scene::formatWarning(s.sourcePath, w).c_str());
    scene::applyDefaults(s);
    if (o.light) {
        if (s.lights.empty()) throwBadInput("--light: the scene has no light");
        if (*o.light < 0 || size_t(*o.light) >= s.lights.size())
            throwBadInput("--light: the scene has " + std::to_string(s.lights.size()) +
                          (s.lights.size() == 1 ? " light" : " lights") + " (0-based: 0.." +
                          std::to_string(s.lights.size() - 1) + "), not " + std::to_string(*o.light));
        s.lights = {s.lights[size_t(*o.light)]};
    }
    if (!o.sigmaA.empty()) s.medium.sigmaA = parseRgb(o.sigmaA, "--sigma-a");
    if (!o.sigmaS.empty()) s.medium.sigmaS = parseRgb(o.sigmaS, "--sigma-s");
    if (o.g) {
        if (!std::isfinite(*o.g) || *o.g <= -1.0f || *o.g >= 1.0f) throwBadInput("--g: must be in (-1, 1)");
        s.medium.g = *o.g;
    }
    return s;
}

render::RendererSettings rendererSettings(const SceneOptions& o) {
    render::RendererSettings r;
    parseSize(o.size, r.width, r.height);
    if (o.shadowMapSize < 16 || o.shadowMapSize > 16384) throwBadInput("--shadow-map: must be between 16 and 16384");
    if (o.pcfRadius < 0 || o.pcfRadius > 4) throwBadInput("--pcf: must be between 0 and 4");
    if (!std::isfinite(o.biasConstant) || !std::isfinite(o.biasSlope) || o.biasConstant < 0 || o.biasSlope < 0)
        throwBadInput("--bias/--slope-bias: must be finite and >= 0");
    if (!std::isfinite(o.ambient) || o.ambient < 0) throwBadInput("--ambient: must be finite and >= 0");
    checkMethodName(o.method, "--method");
    r.method = *scatterMethodFromName(o.method);
    if (o.refresh) {
        if (o.method != "temporal") throwBadInput("--refresh: applies to --method temporal only");
        if (*o.refresh > 100000) throwBadInput("--refresh: must be between 0 and 100000");
        r.temporal.refresh = *o.refresh;
    }
    if (o.differential) {
        if (o.method != "temporal") throwBadInput("--differential: applies to --method temporal only");
        r.temporal.differential = parseOnOff(*o.differential, "--differential");
    }
    if (o.steps < 1 || o.steps > 4096) throwBadInput("--steps: must be between 1 and 4096");
    r.steps = o.steps;
    const auto march = marchModeFromName(o.march);
    if (!march) throwBadInput("--march: must be plain or minmax, not '" + o.march + "'");
    r.march = *march;
    r.marchScale = checkedMarchScale(o.scale, "--scale");
    r.shadow.size = o.shadowMapSize;
    r.shadow.biasConstant = o.biasConstant;
    r.shadow.biasSlope = o.biasSlope;
    r.surface.pcfRadius = o.pcfRadius;
    r.surface.ambient = glm::vec3(o.ambient);
    return r;
}

std::optional<frame::MarchMode> marchModeFromName(const std::string& name) {
    if (name == "plain") return frame::MarchMode::Plain;
    if (name == "minmax") return frame::MarchMode::Minmax;
    return std::nullopt;
}

const char* marchModeName(frame::MarchMode m) { return m == frame::MarchMode::Minmax ? "minmax" : "plain"; }

std::optional<frame::ScatterMethod> scatterMethodFromName(const std::string& name) {
    if (name == "full") return frame::ScatterMethod::Full;
    if (name == "hybrid") return frame::ScatterMethod::Hybrid;
    if (name == "temporal") return frame::ScatterMethod::Temporal;
    return std::nullopt;
}

void checkMethodName(const std::string& name, const char* option) {
    if (!scatterMethodFromName(name))
        throwBadInput(std::string(option) + ": expected full, hybrid or temporal, got '" + name + "'");
}

bool parseOnOff(const std::string& value, const char* option) {
    if (value != "on" && value != "off")
        throwBadInput(std::string(option) + ": must be on or off, got '" + value + "'");
    return value == "on";
}

uint32_t checkedMarchScale(uint32_t scale, const char* option) {
    if (scale != 1 && scale != 2 && scale != 4)
        throwBadInput(std::string(option) + ": must be 1, 2 or 4, not " + std::to_string(scale));
    return scale;
}

int reportError(const char* tool, const std::exception& e) {
    int code = 1;
    if (const auto* te = dynamic_cast<const tavs::Error*>(&e)) code = te->kind() == ErrorKind::BadInput ? 2 : 1;
    std::string msg = e.what();
    for (char& c : msg)
        if (c == '\n' || c == '\r') c = ' ';
    std::fprintf(stderr, "%s: error: %s\n", tool, msg.c_str());
    return code;
}

}  // namespace tavs::tools
