# tavs-profile: the library holds everything but main(), so the tests can drive the frame loop and the
# statistics in-process as well as run the binary.
file(GLOB TAVS_PROFILE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM TAVS_PROFILE_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
# Cairo draws the sweep plot (PNG and SVG); Debian ships no CMake config for it, only pkg-config.
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
add_library(tavs_profile_lib STATIC ${TAVS_PROFILE_SOURCES})
target_link_libraries(tavs_profile_lib PUBLIC tavs_tool_common nlohmann_json::nlohmann_json
                      PRIVATE OpenImageIO::OpenImageIO OpenImageIO::OpenImageIO_Util PkgConfig::CAIRO)
target_compile_definitions(tavs_profile_lib PUBLIC TAVS_VERSION="${PROJECT_VERSION}")
target_compile_options(tavs_profile_lib PRIVATE ${TAVS_WARNINGS})

add_executable(tavs-profile main.cpp)
target_link_libraries(tavs-profile PRIVATE tavs_profile_lib)
target_compile_options(tavs-profile PRIVATE ${TAVS_WARNINGS})
install(TARGETS tavs-profile RUNTIME DESTINATION bin)
