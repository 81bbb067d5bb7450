// main() of every test binary: runs on lavapipe with the Khronos validation layer and synchronization
// validation on (the engine's messenger counts errors; GpuTest fails a test on any). Set here rather
// than through ctest's ENVIRONMENT property because gtest_discover_tests passes only the first entry of
// a list there. Values already in the environment win, so a developer can point at another driver.
#include <cstdlib>

#include <gtest/gtest.h>

namespace {
void setDefault(const char* name, const char* value) { setenv(name, value, 0); }
}  // namespace

int main(int argc, char** argv) {
    setDefault("VK_DRIVER_FILES", "/usr/share/vulkan/icd.d/lvp_icd.x86_64.json");
    setDefault("VK_ICD_FILENAMES", "/usr/share/vulkan/icd.d/lvp_icd.x86_64.json");
    setDefault("VK_INSTANCE_LAYERS", "VK_LAYER_KHRONOS_validation");
    setDefault("VK_LAYER_ENABLES", "VK_VALIDATION_FEATURE_ENABLE_SYNCHRONIZATION_VALIDATION_EXT");
    setDefault("TAVS_VALIDATION", "1");
    setDefault("LP_NUM_THREADS", "2");
    setDefault("TAVS_SOURCE_DIR", TAVS_TEST_SOURCE_DIR);
    setDefault("TAVS_BINARY_DIR", TAVS_TEST_BINARY_DIR);
    ::testing::InitGoogleTest(&argc, argv);
    return RUN_ALL_TESTS();
}
