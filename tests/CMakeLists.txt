find_package(GTest CONFIG REQUIRED)
include(GoogleTest)

# Every test that touches Vulkan runs on lavapipe with the Khronos validation layer and
# synchronization validation on; the engine's debug messenger counts errors and the tests fail on any.
# The shared main(): sets the lavapipe + validation environment (support/test_main.cpp).
add_library(tavs_test_main STATIC support/test_main.cpp)
target_link_libraries(tavs_test_main PUBLIC GTest::gtest)
target_compile_definitions(tavs_test_main PRIVATE TAVS_TEST_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  TAVS_TEST_BINARY_DIR="${PROJECT_BINARY_DIR}")

# One gtest binary per test directory, linked against the modules it tests.
# SUITES: one ctest case per gtest suite (`<folder>.<Suite>`, tools/cmake/GtestSuites.cmake), so the tests
# of a suite share one process: its start-up and its Vulkan device are paid once per suite, not once per
# test. Without it each TEST is its own case (`<folder>.<Suite>.<Test>`), for folders whose tests run
# processes of their own or are long sweeps that ctest -j should spread.
# COST n: ctest's scheduling weight per test. A clean clone has no timing history, and ctest -j starts
# the heaviest cases first only if told, so the long sweeps do not run last on one core.
function(tavs_test_dir dir)
  cmake_parse_arguments(PARSE_ARGV 1 arg "SUITES" "COST" "")
  set(cost ${arg_COST})
  if(NOT cost)
    set(cost 0)
  endif()
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.cpp)
  if(NOT sources)
    return()
  endif()
  set(target tavs_${dir}_tests)
  add_executable(${target} ${sources})
  target_link_libraries(${target} PRIVATE tavs_test_main ${arg_UNPARSED_ARGUMENTS})
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_options(${target} PRIVATE ${TAVS_WARNINGS})
  if(NOT arg_SUITES)
    gtest_discover_tests(${target}
      TEST_PREFIX "${dir}."
      DISCOVERY_TIMEOUT 60
      PROPERTIES TIMEOUT 900 COST ${cost})
    return()
  endif()
  set(cases ${CMAKE_CURRENT_BINARY_DIR}/${target}_suites.cmake)
  add_custom_command(TARGET ${target} POST_BUILD
    COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:${target}> -DOUT=${cases} -DPREFIX=${dir}.
      -DWORKDIR=${CMAKE_CURRENT_BINARY_DIR} -DTIMEOUT=900 -DWEIGHT=${cost}
      -P ${PROJECT_SOURCE_DIR}/tools/cmake/GtestSuites.cmake
    BYPRODUCTS ${cases} VERBATIM)
  set(include ${CMAKE_CURRENT_BINARY_DIR}/${target}_suites_include.cmake)
  file(WRITE ${include} "if(EXISTS [=[${cases}]=])
  include([=[${cases}]=])
else()
"
    "  add_test([=[${dir}.NOT_BUILT]=] [=[${target}_NOT_BUILT]=])
endif()
")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${include})
endfunction()

tavs_test_dir(graph SUITES COST 1 tavs_graph)
# Double-precision reference integrator (tests/support), the truth the maths and render tests compare to.
add_library(tavs_reference STATIC support/reference_integrator.cpp)
target_include_directories(tavs_reference PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tavs_reference PUBLIC tavs_core)
target_compile_options(tavs_reference PRIVATE ${TAVS_WARNINGS})

tavs_test_dir(math SUITES COST 1 tavs_core tavs_reference)
if(TARGET tavs_math_tests)  # the GLSL-compiles test runs glslangValidator on a shader including common/
  target_compile_definitions(tavs_math_tests PRIVATE TAVS_GLSLANG_VALIDATOR="${GLSLANG_VALIDATOR}"
                             TAVS_SHADER_DIR="${PROJECT_SOURCE_DIR}/shaders")
endif()
tavs_test_dir(scene SUITES COST 1 tavs_scene TinyGLTF::TinyGLTF nlohmann_json::nlohmann_json OpenImageIO::OpenImageIO
  OpenImageIO::OpenImageIO_Util)
# Support for tests that render on lavapipe.
add_library(tavs_gpu_test_support STATIC support/gpu_test.cpp)
target_link_libraries(tavs_gpu_test_support PUBLIC tavs_engine tavs_io GTest::gtest)
target_include_directories(tavs_gpu_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(tavs_gpu_test_support PRIVATE TAVS_TEST_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_compile_options(tavs_gpu_test_support PRIVATE ${TAVS_WARNINGS})

tavs_test_dir(render SUITES COST 10 tavs_gpu_test_support OpenImageIO::OpenImageIO nlohmann_json::nlohmann_json)
tavs_test_dir(profile SUITES COST 10 tavs_gpu_test_support tavs_profile_lib)
tavs_test_dir(stress SUITES COST 10 tavs_gpu_test_support tavs_reference OpenImageIO::OpenImageIO OpenImageIO::OpenImageIO_Util)
tavs_test_dir(scatter SUITES COST 10 tavs_gpu_test_support tavs_reference)
tavs_test_dir(badinput tavs_gpu_test_support)
if(TARGET tavs-render)
  add_dependencies(tavs_badinput_tests tavs-render)  # the CLI tests run the built tool
endif()
tavs_test_dir(temporal SUITES COST 10 tavs_gpu_test_support)
if(TARGET tavs_profile_tests AND TARGET tavs-profile)  # the CLI tests run the built binary
  add_dependencies(tavs_profile_tests tavs-profile)
endif()

# The public API as a host engine uses it (tools/example_host: own device, own depth pre-pass, only
# tavs/tavs.h), compared against the engine's own render; error paths; and the installed package.
if(NOT TARGET tavs_host_kit)
  add_subdirectory(${PROJECT_SOURCE_DIR}/tools/example_host ${PROJECT_BINARY_DIR}/tools/example_host)
endif()
tavs_test_dir(api SUITES COST 10 tavs_host_kit tavs_gpu_test_support OpenImageIO::OpenImageIO nlohmann_json::nlohmann_json)
if(TARGET tavs-view)
  add_dependencies(tavs_api_tests tavs-view)  # the viewer test runs the built binary under xvfb-run
  target_compile_definitions(tavs_api_tests PRIVATE TAVS_VIEW_EXE="$<TARGET_FILE:tavs-view>")
endif()
add_dependencies(tavs_api_tests tavs-example-host)  # the CLI test runs the built binary
target_compile_definitions(tavs_api_tests PRIVATE TAVS_EXAMPLE_HOST_EXE="$<TARGET_FILE:tavs-example-host>")
# Allocation-failure injection (support/vk_fault_injector: a test-only interposer on the device's entry
# points), several passes on one device, and the bounded soak.
add_library(tavs_fault_injector STATIC support/vk_fault_injector.cpp)
target_include_directories(tavs_fault_injector PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tavs_fault_injector PUBLIC Vulkan::Vulkan)
target_compile_options(tavs_fault_injector PRIVATE ${TAVS_WARNINGS})
set_target_properties(tavs_fault_injector PROPERTIES POSITION_INDEPENDENT_CODE ON)  # also inside the layer below
tavs_test_dir(hardening COST 1000 tavs_fault_injector tavs_host_kit tavs_gpu_test_support)
target_sources(tavs_hardening_tests PRIVATE api/host_support.cpp)  # the example host's device and scene
# The injector as a Vulkan layer, for tools swept as their own processes (RenderCliFaults runs
# tavs-render with it); its manifest lives in the build tree and is found through VK_ADD_LAYER_PATH.
add_library(VkLayer_tavs_fault MODULE support/vk_fault_layer.cpp)
target_link_libraries(VkLayer_tavs_fault PRIVATE tavs_fault_injector)
target_compile_options(VkLayer_tavs_fault PRIVATE ${TAVS_WARNINGS})
set(TAVS_FAULT_LAYER_DIR ${CMAKE_CURRENT_BINARY_DIR}/fault_layer)
file(GENERATE OUTPUT ${TAVS_FAULT_LAYER_DIR}/VkLayer_tavs_fault.json CONTENT [[{
  "file_format_version": "1.1.2",
  "layer": {
    "name": "VK_LAYER_TAVS_fault_injection",
    "type": "GLOBAL",
    "library_path": "$<TARGET_FILE:VkLayer_tavs_fault>",
    "api_version": "1.3.0",
    "implementation_version": "1",
    "description": "tavs test layer: fails the Nth fallible device call (TAVS_FAULT_LAYER_CALL)"
  }
}
]])
add_dependencies(tavs_hardening_tests VkLayer_tavs_fault)
if(TARGET tavs-render)
  add_dependencies(tavs_hardening_tests tavs-render)
endif()
target_compile_definitions(tavs_hardening_tests PRIVATE TAVS_FAULT_LAYER_DIR="${TAVS_FAULT_LAYER_DIR}")
if(TARGET tavs-bench-soak)  # the bounded soak: 300 frames, memory flat after warm-up, one process per configuration
  foreach(config full hybrid temporal host)
    add_test(NAME hardening.SoakMemoryIsFlat/${config}
      COMMAND tavs-bench-soak --only ${config} --frames 300 --report-every 100 --warmup 100 --size 64x48
              --max-growth-mb 2)
    set_tests_properties(hardening.SoakMemoryIsFlat/${config} PROPERTIES TIMEOUT 600 COST 1000
      ENVIRONMENT "VK_DRIVER_FILES=/usr/share/vulkan/icd.d/lvp_icd.x86_64.json;LP_NUM_THREADS=2;TAVS_VALIDATION=0")
  endforeach()
endif()
add_subdirectory(package)

# The layering rule (docs/design.md): the real tree passes the check the build runs, and a tree with
# upward includes is rejected with each offending file and include named.
add_test(NAME layers.SourceTreeIsLayered
  COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -P ${PROJECT_SOURCE_DIR}/tools/cmake/CheckLayers.cmake)
add_test(NAME layers.UpwardIncludesAreRejected
  COMMAND ${CMAKE_COMMAND} -DROOT=${CMAKE_CURRENT_SOURCE_DIR}/layers/upward -P ${PROJECT_SOURCE_DIR}/tools/cmake/CheckLayers.cmake)
# The message appears only when the check fails: both offenders, each with the include it must not make.
set_tests_properties(layers.UpwardIncludesAreRejected PROPERTIES PASS_REGULAR_EXPRESSION
  "engine/src/frame/bad_frame.h \\(layer frame\\) includes \"passes/scatter_pass.h\".*passes/bad_pass.cpp \\(layer passes\\) includes \"render/renderer.h\"")
