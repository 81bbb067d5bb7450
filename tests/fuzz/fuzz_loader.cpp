// libFuzzer target over the loader entry point tavs-render uses: bytes -> .gltf or .glb (by magic) ->
// container, JSON and model validation -> Scene, then the animation sampled at a few times. No
// device. Bad input must come back as one-line tavs::Error(BadInput); anything else (a crash, a
// sanitizer report, another exception, a multi-line message) is a finding.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <vector>

#include "core/error.h"
#include "scene/gltf_loader.h"
#include "scene/scene.h"

namespace {

// External URIs resolve here: a folder that holds nothing, so a fuzzed file can only name files
// that do not exist (or absolute paths, which the size check then refuses).
const char* kBaseDir = "/nonexistent-tavs-fuzz/";

[[noreturn]] void finding(const char* what, const std::string& detail) {
    std::fprintf(stderr, "tavs_fuzz_loader: %s: %s\n", what, detail.c_str());
    std::abort();
}

void exercise(const tavs::scene::Scene& scene) {
    // Times before, inside and far beyond any animation (which loops over its duration).
    for (double t : {0.0, 0.37, 1.0, 2.5, 1e4}) {
        const std::vector<glm::mat4> world = scene.worldTransforms(t);
        if (world.size() != scene.nodes.size()) finding("world transforms", "one per node expected");
    }
    (void)scene.hasMotion();
    (void)tavs::scene::drawItems(scene);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    std::vector<unsigned char> bytes(data, data + size);
    try {
        exercise(tavs::scene::loadScene(std::move(bytes), "fuzz.gltf", kBaseDir));
    } catch (const tavs::Error& e) {
        const std::string msg = e.what();
        if (e.kind() != tavs::ErrorKind::BadInput) finding("error of a kind other than BadInput", msg);
        if (msg.find('\n') != std::string::npos) finding("message is not one line", msg);
        if (msg.rfind("fuzz.gltf", 0) != 0) finding("message does not start with the file name", msg);
    } catch (const std::exception& e) {
        finding("exception other than tavs::Error", e.what());
    }
    return 0;
}
