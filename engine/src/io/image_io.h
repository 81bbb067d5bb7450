// Image files: linear float EXR (measurement) and tonemapped 8-bit PNG (viewing), through OpenImageIO.
// Writes are atomic: a temporary file in the same folder, renamed into place, so a failed or
// interrupted run never leaves a half-written image.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace tavs::io {

struct ImageRgba {
    uint32_t width = 0, height = 0;
    std::vector<float> pixels;  // RGBA, row 0 at the top
};

void writeExr(const std::string& path, const ImageRgba& image);  // RGB float (alpha dropped)
// Exposure-scaled ACES-fitted tonemap, then sRGB encode.
void writePng(const std::string& path, const ImageRgba& image, float exposure = 1.0f);
ImageRgba readImage(const std::string& path);  // any format OIIO reads, as RGBA float
void writeTextAtomic(const std::string& path, const std::string& text);

// sRGB-encoded tonemapped value of one linear channel (shared with tests).
float tonemapChannel(float linear, float exposure);

}  // namespace tavs::io
