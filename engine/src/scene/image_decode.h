// Decodes a PNG or JPEG image held in memory (glTF images: a file's bytes, a data: URI's payload or a
// GLB bufferView) into 8-bit RGBA through OpenImageIO. The format is recognised by its signature, not
// by a name or a MIME type.
#pragma once
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace tavs::scene {

struct DecodedImage {
    uint32_t width = 0, height = 0;
    std::vector<uint8_t> rgba;  // row 0 at the top; grey is replicated, a missing alpha is 255
};

// "image/png" or "image/jpeg" from the bytes' signature; empty when they are neither.
std::string imageMimeType(const unsigned char* data, size_t size);

// The image, or std::nullopt with `error` set to one line saying why it could not be decoded
// (not PNG/JPEG, truncated, corrupt, empty, or larger than maxDimension on a side).
std::optional<DecodedImage> decodeImage(const unsigned char* data, size_t size, uint32_t maxDimension,
                                        std::string& error);

}  // namespace tavs::scene
