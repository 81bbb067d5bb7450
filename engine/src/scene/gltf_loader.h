// glTF 2.0 (.gltf / .glb) -> Scene. Everything is validated first (validate.h); any problem throws
// tavs::Error(BadInput) with a one-line "<file>: <element>: <what>" message. After loading, missing
// camera / light / medium are filled by applyDefaults (defaults.h).
//
// Supported: triangle lists, strips and fans (strips/fans are converted to lists), indexed (u8/u16/u32)
// or not; POSITION (float VEC3), NORMAL (float VEC3, generated area-weighted when absent); node
// hierarchy with TRS or matrix; the first perspective camera on a node of the loaded scene (lowest node
// index) and its first kMaxLights KHR_lights_punctual spot, point or directional lights (node order), each
// attached to its node (they follow its animation: Scene::cameraAt / lightAt); T/R/S animations with STEP, LINEAR and CUBICSPLINE;
// the medium from scene (or root) extras.tavs.medium (medium_extras.h).
// Refused with a clear message: glTF other than 2.x (or minVersion above 2.0), required extensions
// other than KHR_lights_punctual, points/lines, sparse accessors, index accessors without a
// bufferView, misaligned accessors, transform entries beyond 1e15, cameras and lights whose world
// matrix is not invertible, orthographic cameras. Accessors without a bufferView read
// as zeros (spec 3.6.2.3). Not rendered, each reported in Scene::warnings (ignored_features.h): other
// cameras, lights beyond kMaxLights, materials beyond baseColorFactor, textures, skins, morph targets and "weights"
// animation channels, unsupported extensions; their references are still range-checked.
#pragma once
#include <string>
#include <vector>

#include "scene/scene.h"

namespace tavs::scene {

Scene loadScene(const std::string& path);

// The same from a file's bytes in memory (the fuzzer's entry point): `name` stands for the file in
// messages and, with the bytes' magic, decides GLB or JSON; external URIs resolve against `baseDir`.
Scene loadScene(std::vector<unsigned char> bytes, const std::string& name, const std::string& baseDir);

}  // namespace tavs::scene
