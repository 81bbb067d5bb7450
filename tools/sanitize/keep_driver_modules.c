// Preloaded by run_ctest.sh in the sanitizer stage. The Vulkan loader dlcloses the driver (lavapipe, and
// LLVM with it) and the validation layer when the instance goes, before LeakSanitizer reports at exit;
// a leak allocated inside an unmapped module shows as "<unknown module>" and no suppression can name
// it. Opening both once more with RTLD_NODELETE keeps them mapped to the end, so lsan.supp matches
// them by module. RTLD_LOCAL: their symbols must not interpose the loader's vk* entry points.
#define _GNU_SOURCE
#include <dlfcn.h>

__attribute__((constructor)) static void keepDriverModules(void) {
    dlopen("libvulkan_lvp.so", RTLD_NOW | RTLD_LOCAL | RTLD_NODELETE);
    dlopen("libVkLayer_khronos_validation.so", RTLD_NOW | RTLD_LOCAL | RTLD_NODELETE);
}
