// What a glTF file holds that tavs does not render, found on the raw JSON after validation (validate.h)
// proved its shape: unsupported extensions, material features beyond the base colour and alpha mask
// (textures other than baseColorTexture, alphaMode BLEND, emission, KHR_materials_*), vertex colours, morph targets and their weights animations,
// skins, scenes other than the loaded one, and wrong-typed properties that rendering does not need
// (a non-string name, a texture reference that names no texture). Cameras and lights beyond the
// rendered ones are the loader's to report (it decides which ones render).
#pragma once
#include <nlohmann/json.hpp>

#include "scene/diagnostics.h"

namespace tavs::scene {

// The extensions tavs renders; any other one in extensionsRequired refuses the file.
bool extensionSupported(const std::string& name);

// `sceneIndex` is the scene that will be loaded (-1: none, every root node).
void listIgnoredFeatures(const nlohmann::json& root, int sceneIndex, WarningList& warnings);

}  // namespace tavs::scene
