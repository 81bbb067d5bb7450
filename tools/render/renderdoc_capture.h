// --capture-frame K: a RenderDoc capture of one frame through RenderDoc's in-application API. The API is
// looked up only when the process already runs under RenderDoc (librenderdoc.so loaded by its Vulkan
// layer, e.g. `renderdoccmd capture ...`); tavs never loads RenderDoc itself.
#pragma once
#include <memory>
#include <string>

#include <vulkan/vulkan.h>

namespace tavs::tools {

class RenderDocCapture {
public:
    // nullptr when the process is not running under RenderDoc.
    static std::unique_ptr<RenderDocCapture> attach(VkInstance instance);
    // The line to print when attach() failed: how to launch the program under RenderDoc.
    static std::string launchHint(const char* program);

    void begin();  // before recording the frame
    bool end();    // after its submission completed; false if RenderDoc wrote no capture

private:
    struct Api;
    RenderDocCapture(const Api* api, VkInstance instance) : api_(api), instance_(instance) {}
    const Api* api_;
    VkInstance instance_;
};

}  // namespace tavs::tools
