// Reads a .gltf or .glb file into memory and splits a GLB into its JSON and BIN chunks, validating the
// container (glTF 2.0 spec, section 4.4 "GLB File Format Specification") before anything parses it:
// tinygltf's own GLB reader trusts the chunk lengths more than it should.
#pragma once
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace tavs::scene {

struct GltfSource {
    std::string path;                  // as given by the caller, used in every message
    std::string baseDir;               // directory external URIs resolve against
    bool binary = false;               // GLB container
    std::vector<unsigned char> bytes;  // the whole file
    std::string_view json;             // the JSON text (whole file for .gltf, chunk 0 for .glb)
    size_t binOffset = 0;              // GLB BIN chunk payload within `bytes` (binSize == 0: none)
    size_t binSize = 0;
};

// Throws tavs::Error(BadInput) naming the file for a missing/unreadable/empty file or a broken GLB.
GltfSource readGltfSource(const std::string& path);

// The same from bytes already in memory: `path` names them in messages and, with the bytes' magic,
// decides GLB or JSON; external URIs resolve against `baseDir`.
GltfSource gltfSourceFromBytes(const std::string& path, std::vector<unsigned char> bytes, const std::string& baseDir);

}  // namespace tavs::scene
