#include "tools/render/renderdoc_capture.h"

#include <dlfcn.h>
#include <renderdoc_app.h>

namespace tavs::tools {

struct RenderDocCapture::Api : RENDERDOC_API_1_1_2 {};

std::unique_ptr<RenderDocCapture> RenderDocCapture::attach(VkInstance instance) {
    // RTLD_NOLOAD: only a library that is already in the process, i.e. RenderDoc injected its layer.
    void* lib = dlopen("librenderdoc.so", RTLD_NOW | RTLD_NOLOAD);
    if (!lib) return nullptr;
    auto getApi = reinterpret_cast<pRENDERDOC_GetAPI>(dlsym(lib, "RENDERDOC_GetAPI"));
    void* api = nullptr;
    if (!getApi || getApi(eRENDERDOC_API_Version_1_1_2, &api) != 1 || !api) return nullptr;
    return std::unique_ptr<RenderDocCapture>(new RenderDocCapture(static_cast<const Api*>(api), instance));
}

std::string RenderDocCapture::launchHint(const char* program) {
    return std::string(program) +
           ": --capture-frame needs RenderDoc; run it as `renderdoccmd capture -w -c out/capture " + program +
           " ... --capture-frame K` (writes out/capture_frameK.rdc); rendering without a capture";
}

void RenderDocCapture::begin() {
    // Headless: no window, so the capture is tied to the device through the instance's dispatch pointer.
    api_->StartFrameCapture(RENDERDOC_DEVICEPOINTER_FROM_VKINSTANCE(instance_), nullptr);
}

bool RenderDocCapture::end() {
    return api_->EndFrameCapture(RENDERDOC_DEVICEPOINTER_FROM_VKINSTANCE(instance_), nullptr) == 1;
}

}  // namespace tavs::tools
