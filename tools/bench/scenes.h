// Benchmark scenes for the temporal method (after the paper's Table 1): the bundled box room, its
// spot light, camera and fog (assets/default_scene.glb), with its moving torus removed and ONE moving
// model put in instead. Everything is built in code at start-up (no extra assets): the bunny comes from
// the bundled file, the other models are procedural. Motion is glTF-style animation channels.
#pragma once
#include <string>
#include <vector>

#include "scene/scene.h"

namespace tavs::bench {

struct BenchScene {
    std::string name;
    std::string description;
    scene::Scene scene;
    size_t moverTriangles = 0;  // triangles of the moving meshes
};

// Known names: bunny, knot, fan, walker, ball (a small sphere low in the beam), default (the bundled scene itself: static bunny, moving torus),
// and slab:<half-width> (a square slab of that half-width in
// metres drifting under the light, used to sweep the mask coverage for the threshold measurement).
std::vector<std::string> knownSceneNames();
// Builds the named scene on top of the room of `roomFile` (default_scene.glb). Throws BadInput.
BenchScene makeBenchScene(const std::string& name, const std::string& roomFile);

}  // namespace tavs::bench
