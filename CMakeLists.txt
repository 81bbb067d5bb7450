cmake_minimum_required(VERSION 3.25)
project(tavs VERSION 0.7.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(TAVS_BUILD_TESTS "Build the test suite" ON)
option(TAVS_BUILD_TOOLS "Build tavs-render, tavs-profile and tavs-view" ON)
option(TAVS_WERROR "Treat warnings as errors" OFF)

# Threads before glslang (its config needs Threads::Threads).
find_package(Threads REQUIRED)
find_package(Vulkan REQUIRED)
find_package(glm CONFIG REQUIRED)
find_package(TinyGLTF CONFIG REQUIRED)
find_package(nlohmann_json CONFIG REQUIRED)
find_package(fmt CONFIG REQUIRED)
find_package(OpenImageIO CONFIG REQUIRED)
include(tools/cmake/FixImportedIncludes.cmake)
tavs_strip_missing_include_dirs(OpenImageIO::OpenImageIO)
tavs_strip_missing_include_dirs(OpenImageIO::OpenImageIO_Util)

find_program(GLSLANG_VALIDATOR glslangValidator REQUIRED)
find_program(SPIRV_VAL spirv-val REQUIRED)  # every compiled shader is validated at build time

# Install / package config helpers (the rules are in engine/CMakeLists.txt: the tavs::tavs package).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

option(TAVS_FUZZ "Build only the loader fuzzer and its tests (clang + libFuzzer, own build folder)" OFF)
set(TAVS_SANITIZE_FLAGS "${TAVS_SANITIZE}")
if(TAVS_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "TAVS_FUZZ=ON needs clang: -DCMAKE_C_COMPILER=clang-14 -DCMAKE_CXX_COMPILER=clang++-14")
  endif()
  if(NOT TAVS_SANITIZE_FLAGS)
    set(TAVS_SANITIZE_FLAGS address,undefined)
  endif()
  # Coverage instrumentation on every target, so the fuzzer sees the loader's branches; any
  # sanitizer report stops the run (it is a finding).
  string(APPEND TAVS_SANITIZE_FLAGS ",fuzzer-no-link")
  add_compile_options(-fno-sanitize-recover=all)
endif()

# Sanitizers on every target, e.g. -DTAVS_SANITIZE=address,undefined (in its own build folder; the
# runtime options and the LeakSanitizer suppressions are in tools/sanitize/).
set(TAVS_SANITIZE "" CACHE STRING "Comma-separated -fsanitize= list for every target (empty: none)")
if(TAVS_SANITIZE_FLAGS)
  add_compile_options(-fsanitize=${TAVS_SANITIZE_FLAGS} -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${TAVS_SANITIZE_FLAGS})
endif()

# -Wshadow=local is GCC only (clang builds the fuzzer).
set(TAVS_WARNINGS -Wall -Wextra -Wpedantic $<$<CXX_COMPILER_ID:GNU>:-Wshadow=local> -Wno-missing-field-initializers)
if(TAVS_WERROR)
  list(APPEND TAVS_WARNINGS -Werror)
endif()

include(tools/cmake/EmbedShaders.cmake)
add_subdirectory(shaders)
add_subdirectory(engine)
if(TAVS_FUZZ)
  enable_testing()
  add_subdirectory(tests/fuzz)
  return()
endif()
if(TAVS_BUILD_TOOLS)
  add_subdirectory(tools)
endif()
if(TAVS_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
