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
# Double-precision reference integrator (tests/support), the truth the maths and render tests compare to.
add_library(tavs_reference STATIC support/reference_integrator.cpp)
target_include_directories(tavs_reference PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tavs_reference PUBLIC tavs_core)
target_compile_options(tavs_reference PRIVATE ${TAVS_WARNINGS})

tavs_test_dir(math tavs_core tavs_reference)
if(TARGET tavs_math_tests)  # the GLSL-compiles test runs glslangValidator on a shader including common/
  target_compile_definitions(tavs_math_tests PRIVATE TAVS_GLSLANG_VALIDATOR="${GLSLANG_VALIDATOR}"
                             TAVS_SHADER_DIR="${PROJECT_SOURCE_DIR}/shaders")
endif()
tavs_test_dir(scene tavs_scene TinyGLTF::TinyGLTF nlohmann_json::nlohmann_json)
# Support for tests that render on lavapipe.
add_library(tavs_gpu_test_support STATIC support/gpu_test.cpp)
target_link_libraries(tavs_gpu_test_support PUBLIC tavs_engine tavs_io GTest::gtest)
target_include_directories(tavs_gpu_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(tavs_gpu_test_support PRIVATE TAVS_TEST_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_compile_options(tavs_gpu_test_support PRIVATE ${TAVS_WARNINGS})

tavs_test_dir(render tavs_gpu_test_support)
tavs_test_dir(profile tavs_gpu_test_support tavs_profile_lib)
tavs_test_dir(stress tavs_gpu_test_support)
tavs_test_dir(badinput tavs_gpu_test_support)
tavs_test_dir(temporal tavs_gpu_test_support)
if(TARGET tavs_profile_tests AND TARGET tavs-profile)  # the CLI tests run the built binary
  add_dependencies(tavs_profile_tests tavs-profile)
endif()
