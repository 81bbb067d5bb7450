#include "screenshot.h"

#include <stdexcept>
#include <vector>

#include <OpenImageIO/imageio.h>

namespace view {

void writeScreenshot(const host::Device& device, const host::Image& display, const host::Image& radiance,
                     const std::string& path) {
    const bool exr = path.size() >= 4 && path.compare(path.size() - 4, 4, ".exr") == 0;
    const host::Image& image = exr ? radiance : display;
    std::vector<uint8_t> rgb8;
    std::vector<float> rgb;
    if (exr) {
        const std::vector<float> rgba =
            host::readRgba32f(device, image.image, image.width, image.height, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                              VK_PIPELINE_STAGE_2_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_READ_BIT);
        rgb.resize(size_t(image.width) * image.height * 3);
        for (size_t i = 0; i < size_t(image.width) * image.height; ++i)
            for (size_t c = 0; c < 3; ++c) rgb[3 * i + c] = rgba[4 * i + c];
    } else {
        const std::vector<uint8_t> rgba =
            host::readImage(device, image.image, image.width, image.height, 4, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                            VK_PIPELINE_STAGE_2_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_READ_BIT);
        rgb8.resize(size_t(image.width) * image.height * 3);
        for (size_t i = 0; i < size_t(image.width) * image.height; ++i)
            for (size_t c = 0; c < 3; ++c) rgb8[3 * i + c] = rgba[4 * i + c];
    }
    auto out = OIIO::ImageOutput::create(path);
    if (!out) throw std::runtime_error("cannot write " + path + ": " + OIIO::geterror());
    OIIO::ImageSpec spec(int(image.width), int(image.height), 3, exr ? OIIO::TypeDesc::FLOAT : OIIO::TypeDesc::UINT8);
    if (exr) spec.attribute("compression", "zip");
    const bool ok = out->open(path, spec) &&
                    out->write_image(exr ? OIIO::TypeDesc::FLOAT : OIIO::TypeDesc::UINT8,
                                     exr ? static_cast<const void*>(rgb.data()) : rgb8.data()) &&
                    out->close();
    if (!ok) throw std::runtime_error("cannot write " + path + ": " + out->geterror());
}

}  // namespace view
