// Test helper: PNG / JPEG files in memory (OpenImageIO), for glTF images built in code.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

namespace tavs::scene::test {

// `format` "png" or "jpeg"; `pixels` 8-bit, `channels` per texel, row 0 at the top.
inline std::vector<unsigned char> encodeImage(const std::string& format, int width, int height, int channels,
                                              const std::vector<uint8_t>& pixels) {
    std::vector<unsigned char> out;
    OIIO::Filesystem::IOVecOutput proxy(out);
    auto img = OIIO::ImageOutput::create(format);
    OIIO::ImageSpec spec(width, height, channels, OIIO::TypeDesc::UINT8);
    if (format == "png") spec.attribute("oiio:UnassociatedAlpha", 1);
    if (format == "jpeg") spec.attribute("CompressionQuality", 100);
    if (!img || !img->set_ioproxy(&proxy) || !img->open("memory." + format, spec) ||
        !img->write_image(OIIO::TypeDesc::UINT8, pixels.data()) || !img->close())
        return {};
    return out;
}

}  // namespace tavs::scene::test
