// requiredDeviceFeatures() and checkDeviceSupport(): the vk layer's list of requirements, for a host.
#include <string>

#include "api/guarded.h"
#include "core/error.h"
#include "tavs/tavs.h"
#include "vk/context.h"
#include "vk/dispatch.h"

namespace tavs {

void requiredDeviceFeatures(RequiredDeviceFeatures* out) {
    if (!out) return;
    vk::requiredFeatures(out->features2, out->v12, out->v13);
    out->extensions = vk::kRequiredDeviceExtensions;
    out->extensionCount = vk::kRequiredDeviceExtensionCount;
}

Status checkDeviceSupport(VkInstance instance, VkPhysicalDevice physicalDevice,
                          PFN_vkGetInstanceProcAddr getInstanceProcAddr, LogCallback log, void* logUser) {
    const Logger logger(log, logUser);
    return guarded(logger, [&] {
        if (!instance || !physicalDevice || !getInstanceProcAddr)
            throwBadInput("checkDeviceSupport: instance, physical device and getInstanceProcAddr are required");
        vk::Dispatch d{};
        d.loadInstance(getInstanceProcAddr, instance);
        std::string missing;
        vk::Context::checkRequirements(d, physicalDevice, &missing);
        if (missing.empty()) return;
        VkPhysicalDeviceProperties props{};
        d.vkGetPhysicalDeviceProperties(physicalDevice, &props);
        throwUnsupported(std::string("tavs: ") + props.deviceName + " lacks " + missing);
    });
}

}  // namespace tavs
