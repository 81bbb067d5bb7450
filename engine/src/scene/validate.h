// Validation of hostile glTF input, in two stages, both throwing tavs::Error(BadInput) with
// "<file>: <element>: <what>":
//   validateJson  - on the raw JSON, before tinygltf sees it: the glTF version and required
//                   extensions first, then types and shapes of every property we consume (tinygltf silently drops optional properties of the wrong type), index
//                   ranges, nesting depth, and that each buffer's bytes exist with the declared length.
//   validateModel - on the parsed tinygltf::Model: byte ranges of accessors/views/buffers (overflow-safe),
//                   component types per attribute, the node graph, animation samplers, finiteness.
#pragma once
#include <nlohmann/json.hpp>

namespace tinygltf {
class Model;
}

namespace tavs::scene {

struct GltfSource;

void validateJson(const nlohmann::json& root, const GltfSource& src);

// Part of validateJson, run first: asset.version / asset.minVersion (glTF 2.x only) and
// extensionsRequired (only extensions tavs implements). Expects their JSON types already checked.
void validateAssetHeader(const nlohmann::json& root, const GltfSource& src);

// `sceneIndex` is the scene that will be loaded (glTF `scene`, or 0).
void validateModel(const tinygltf::Model& model, const GltfSource& src, int sceneIndex);

}  // namespace tavs::scene
