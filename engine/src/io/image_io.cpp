#include "io/image_io.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imageio.h>

#include "core/error.h"

namespace tavs::io {
namespace fs = std::filesystem;
namespace {

std::string tempPathFor(const std::string& path) {
    fs::path p(path);
    // Keep the extension last: OIIO picks the writer from it.
    // (Appended piecewise: GCC 12's -Wrestrict misfires on "literal" + std::string&&.)
    std::string name = ".";
    name += p.stem().string();
    name += ".tmp";
    name += p.extension().string();
    return (p.parent_path() / name).string();
}

void commit(const std::string& tmp, const std::string& path) {
    std::error_code ec;
    fs::rename(tmp, path, ec);
    if (ec) {
        fs::remove(tmp, ec);
        throwRuntime("cannot move " + tmp + " to " + path + ": " + ec.message());
    }
}

void writeWith(const std::string& path, const OIIO::ImageSpec& spec, const void* data) {
    const std::string tmp = tempPathFor(path);
    auto out = OIIO::ImageOutput::create(path);
    if (!out) throwRuntime("cannot write " + path + ": " + OIIO::geterror());
    if (!out->open(tmp, spec) || !out->write_image(spec.format, data) || !out->close()) {
        std::string err = out->geterror();
        std::error_code ec;
        fs::remove(tmp, ec);
        throwRuntime("cannot write " + path + ": " + err);
    }
    commit(tmp, path);
}

}  // namespace

void writeExr(const std::string& path, const ImageRgba& image) {
    std::vector<float> rgb(size_t(image.width) * image.height * 3);
    for (size_t i = 0; i < size_t(image.width) * image.height; ++i)
        for (int c = 0; c < 3; ++c) rgb[3 * i + c] = image.pixels[4 * i + c];
    OIIO::ImageSpec spec(int(image.width), int(image.height), 3, OIIO::TypeDesc::FLOAT);
    spec.attribute("compression", "zip");
    writeWith(path, spec, rgb.data());
}

float tonemapChannel(float linear, float exposure) {
    float x = std::max(0.0f, linear * exposure);
    if (!std::isfinite(x)) x = 0.0f;
    // Narkowicz's ACES filmic fit.
    float y = (x * (2.51f * x + 0.03f)) / (x * (2.43f * x + 0.59f) + 0.14f);
    y = std::clamp(y, 0.0f, 1.0f);
    return y <= 0.0031308f ? 12.92f * y : 1.055f * std::pow(y, 1.0f / 2.4f) - 0.055f;
}

void writePng(const std::string& path, const ImageRgba& image, float exposure) {
    std::vector<uint8_t> rgb(size_t(image.width) * image.height * 3);
    for (size_t i = 0; i < size_t(image.width) * image.height; ++i)
        for (int c = 0; c < 3; ++c)
            rgb[3 * i + c] = uint8_t(std::lround(tonemapChannel(image.pixels[4 * i + c], exposure) * 255.0f));
    OIIO::ImageSpec spec(int(image.width), int(image.height), 3, OIIO::TypeDesc::UINT8);
    writeWith(path, spec, rgb.data());
}

ImageRgba readImage(const std::string& path) {
    auto in = OIIO::ImageInput::open(path);
    if (!in) throwBadInput("cannot read image " + path + ": " + OIIO::geterror());
    const OIIO::ImageSpec& spec = in->spec();
    ImageRgba img;
    img.width = uint32_t(spec.width);
    img.height = uint32_t(spec.height);
    std::vector<float> data(size_t(spec.width) * spec.height * spec.nchannels);
    if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, data.data()))
        throwBadInput("cannot read image " + path + ": " + in->geterror());
    img.pixels.assign(size_t(img.width) * img.height * 4, 1.0f);
    for (size_t i = 0; i < size_t(img.width) * img.height; ++i)
        for (int c = 0; c < 4; ++c) {
            int src = std::min(c, spec.nchannels - 1);
            if (c == 3 && spec.nchannels < 4) continue;
            img.pixels[4 * i + c] = data[i * spec.nchannels + src];
        }
    return img;
}

void writeTextAtomic(const std::string& path, const std::string& text) {
    const std::string tmp = tempPathFor(path);
    {
        std::ofstream f(tmp, std::ios::binary);
        if (!f) throwRuntime("cannot write " + path);
        f << text;
        if (!f.good()) throwRuntime("cannot write " + path);
    }
    commit(tmp, path);
}

}  // namespace tavs::io
