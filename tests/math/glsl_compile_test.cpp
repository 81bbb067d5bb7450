// scatter_math.glsl is the same text as the C++ maths: make sure it still compiles as GLSL. A throwaway
// compute shader (written to a temporary directory, never into the repository) includes
// common/scatter_math.glsl and calls every function; glslangValidator must accept it for Vulkan 1.3.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

namespace {

const char* kShader = R"(#version 450
#extension GL_GOOGLE_include_directive : require
#include "common/scatter_math.glsl"
layout(local_size_x = 64) in;
layout(std430, binding = 0) buffer Out { vec4 data[]; };
void main() {
    float f = float(gl_GlobalInvocationID.x);
    SmMedium m; m.sigmaS = vec3(0.1f); m.sigmaT = vec3(0.2f, 0.3f, 0.4f); m.g = 0.5f;
    SmSpotLight l; l.position = vec3(0.0f, 2.0f, 0.0f); l.direction = vec3(0.0f, -1.0f, 0.0f);
    l.cosInner = 0.9f; l.cosOuter = 0.8f; l.intensity = 10.0f; l.color = vec3(1.0f); l.radius = 1e-4f; l.range = 0.0f;
    vec3 o = vec3(f, 0.0f, -5.0f); vec3 w = normalize(vec3(0.0f, 0.2f, 1.0f));
    SmSpotRay r = smSpotRaySetup(o, w, l, 20.0f);
    vec3 a = smSpotSegment(r, l, m, 0.0f, 20.0f) + smSpotLitSegment(o, w, l, m, 1.0f, 5.0f)
           + smSpotIntegrand(o, w, l, m, 3.0f) + smSpotPiece(r, m, 0.1f, 0.2f) + smSpotNode(r, m, 0.5f)
           + smSpotStep(r, l, m, 2.0f, 2.5f);
    SmDirLight dl; dl.direction = vec3(0.0f, -1.0f, 0.0f); dl.planePoint = vec3(0.0f, 10.0f, 0.0f);
    dl.intensity = 3.0f; dl.color = vec3(1.0f);
    a += smDirSegment(o, w, dl, m, 0.0f, 20.0f) + smDirIntegrand(o, w, dl, m, 2.0f);
    float t0 = 0.0f, t1 = 100.0f;
    bool hit = smClipRayToSpotCone(o, w, l.position, l.direction, l.cosOuter, t0, t1);
    float x = smHgPhase(f * 0.01f, m.g) + smSpotCone(0.85f, 0.9f, 0.8f) + smOneMinusExpOverX(f)
            + smHypot(f, 1.0f) + (hit ? t0 + t1 : 0.0f) + smSpotE(1.0f, f) + smSpotHgNext(1.0f, 0.9f, f);
    data[gl_GlobalInvocationID.x] = vec4(a, x) + vec4(smCrossAccurate(o, w), 0.0f) + vec4(smAnyPerpendicular(w), 0.0f);
}
)";

TEST(Glsl, ScatterMathCompilesForVulkan13) {
    std::filesystem::path dir = std::filesystem::temp_directory_path() / ("tavs_glsl_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    std::filesystem::path src = dir / "scatter_math_all.comp";
    std::ofstream(src) << kShader;
    std::string cmd = std::string("\"") + TAVS_GLSLANG_VALIDATOR + "\" -V --target-env vulkan1.3 -I\"" +
                      TAVS_SHADER_DIR + "\" -o \"" + (dir / "out.spv").string() + "\" \"" + src.string() + "\" > \"" +
                      (dir / "log.txt").string() + "\" 2>&1";
    int rc = std::system(cmd.c_str());
    std::ifstream logFile(dir / "log.txt");
    std::string log((std::istreambuf_iterator<char>(logFile)), std::istreambuf_iterator<char>());
    EXPECT_EQ(rc, 0) << log;
    std::filesystem::remove_all(dir);
}

}  // namespace
