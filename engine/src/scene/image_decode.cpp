#include "scene/image_decode.h"

#include <cstring>

#include <fmt/format.h>
#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include "scene/diagnostics.h"

namespace tavs::scene {

std::string imageMimeType(const unsigned char* data, size_t size) {
    static constexpr unsigned char kPng[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    if (size >= sizeof(kPng) && std::memcmp(data, kPng, sizeof(kPng)) == 0) return "image/png";
    if (size >= 3 && data[0] == 0xff && data[1] == 0xd8 && data[2] == 0xff) return "image/jpeg";
    return {};
}

std::optional<DecodedImage> decodeImage(const unsigned char* data, size_t size, uint32_t maxDimension,
                                        std::string& error) {
    const std::string mime = imageMimeType(data, size);
    if (mime.empty()) {
        error = "not a PNG or JPEG image";
        return std::nullopt;
    }
    const char* format = mime == "image/png" ? "png" : "jpeg";
    OIIO::Filesystem::IOMemReader proxy(data, size);
    OIIO::ImageSpec config;
    // glTF colours are not premultiplied; OpenImageIO would otherwise associate a PNG's alpha.
    config.attribute("oiio:UnassociatedAlpha", 1);
    auto in = OIIO::ImageInput::create(format);
    if (!in || !in->supports("ioproxy") || !in->set_ioproxy(&proxy)) {
        error = fmt::format("OpenImageIO cannot read {} from memory", format);
        return std::nullopt;
    }
    OIIO::ImageSpec opened;
    if (!in->open(mime == "image/png" ? "memory.png" : "memory.jpg", opened, config)) {
        error = oneLine(fmt::format("undecodable {}: {}", mime, in->geterror()));
        return std::nullopt;
    }
    const OIIO::ImageSpec& spec = in->spec();
    if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0 || spec.depth != 1) {
        error =
            fmt::format("{} has no 2D pixels ({} x {}, {} channels)", mime, spec.width, spec.height, spec.nchannels);
        return std::nullopt;
    }
    if (uint32_t(spec.width) > maxDimension || uint32_t(spec.height) > maxDimension) {
        error = fmt::format("{} x {} exceeds the {} texels per side tavs reads", spec.width, spec.height, maxDimension);
        return std::nullopt;
    }
    const int channels = spec.nchannels;
    const size_t pixels = size_t(spec.width) * size_t(spec.height);
    std::vector<uint8_t> raw(pixels * size_t(channels));
    if (!in->read_image(0, 0, 0, channels, OIIO::TypeDesc::UINT8, raw.data())) {
        error = oneLine(fmt::format("undecodable {}: {}", mime, in->geterror()));
        return std::nullopt;
    }
    in->close();
    DecodedImage out;
    out.width = uint32_t(spec.width);
    out.height = uint32_t(spec.height);
    out.rgba.resize(pixels * 4);
    for (size_t i = 0; i < pixels; ++i) {
        const uint8_t* s = &raw[i * size_t(channels)];
        uint8_t* d = &out.rgba[i * 4];
        if (channels <= 2) {  // grey (+ alpha)
            d[0] = d[1] = d[2] = s[0];
            d[3] = channels == 2 ? s[1] : 255;
        } else {
            d[0] = s[0];
            d[1] = s[1];
            d[2] = s[2];
            d[3] = channels >= 4 ? s[3] : 255;
        }
    }
    return out;
}

}  // namespace tavs::scene
