// --screenshot: the viewer's last frame as a file, written as tavs-render writes its images: a .png of
// the displayed (tonemapped) image, or a .exr of the linear radiance (RGB float, row 0 at the top).
#pragma once
#include <string>

#include "host_vulkan.h"

namespace view {

// display: RGBA8, radiance: RGBA32F, both in TRANSFER_SRC_OPTIMAL after the frame's compose pass; waits
// for the device. Throws std::runtime_error naming the file when it cannot be written.
void writeScreenshot(const host::Device& device, const host::Image& display, const host::Image& radiance,
                     const std::string& path);

}  // namespace view
