cmake_minimum_required(VERSION 3.25)
project(tavs VERSION 0.3.0 LANGUAGES C CXX)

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

# Install / package config helpers (the rules are in engine/CMakeLists.txt: the tavs::tavs package).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(TAVS_WARNINGS -Wall -Wextra -Wpedantic -Wshadow=local -Wno-missing-field-initializers)
if(TAVS_WERROR)
  list(APPEND TAVS_WARNINGS -Werror)
endif()

include(tools/cmake/EmbedShaders.cmake)
add_subdirectory(shaders)
add_subdirectory(engine)
if(TAVS_BUILD_TOOLS)
  add_subdirectory(tools)
endif()
if(TAVS_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
