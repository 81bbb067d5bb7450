find_package(GTest CONFIG REQUIRED)
include(GoogleTest)

# Every test that touches Vulkan runs on lavapipe with the Khronos validation layer and
# synchronization validation on; the engine's debug messenger counts errors and the tests fail on any.
set(TAVS_TEST_ENV
  "VK_DRIVER_FILES=/usr/share/vulkan/icd.d/lvp_icd.x86_64.json"
  "VK_ICD_FILENAMES=/usr/share/vulkan/icd.d/lvp_icd.x86_64.json"
  "VK_INSTANCE_LAYERS=VK_LAYER_KHRONOS_validation"
  "VK_LAYER_ENABLES=VK_VALIDATION_FEATURE_ENABLE_SYNCHRONIZATION_VALIDATION_EXT"
  "TAVS_VALIDATION=1"
  "LP_NUM_THREADS=2"
  "TAVS_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
  "TAVS_BINARY_DIR=${PROJECT_BINARY_DIR}")

# One gtest binary per test directory, linked against the modules it tests; each TEST is a ctest case.
function(tavs_test_dir dir)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.cpp)
  if(NOT sources)
    return()
  endif()
  set(target tavs_${dir}_tests)
  add_executable(${target} ${sources})
  target_link_libraries(${target} PRIVATE GTest::gtest_main ${ARGN})
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_options(${target} PRIVATE ${TAVS_WARNINGS})
  gtest_discover_tests(${target}
    TEST_PREFIX "${dir}."
    DISCOVERY_TIMEOUT 60
    PROPERTIES ENVIRONMENT "${TAVS_TEST_ENV}" TIMEOUT 900)
endfunction()

tavs_test_dir(graph tavs_graph)
tavs_test_dir(math tavs_core)
tavs_test_dir(scene tavs_scene TinyGLTF::TinyGLTF nlohmann_json::nlohmann_json)
if(TARGET tavs_render_support)
  tavs_test_dir(render tavs_render_support)
  tavs_test_dir(stress tavs_render_support)
  tavs_test_dir(badinput tavs_render_support)
endif()
