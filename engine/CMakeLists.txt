# The engine is built as one static library per layer, lowest first; a layer links only the layers below
# it, and tools/cmake/CheckLayers.cmake (run by the build) fails on an include that points up a layer:
#   tavs_core   (engine/src/core)   errors, maths shared with the shaders
#   tavs_graph  (engine/src/graph)  frame graph, no device needed
#   tavs_vk     (engine/src/vk)     Vulkan device, memory, pipelines, queries, the graph's Vulkan backend
#   tavs_scene  (engine/src/scene)  glTF loading, validation, animation, adjacency, texture decoding
#                                   (PNG / JPEG from memory through OpenImageIO)
#   tavs_io     (engine/src/io)     EXR / PNG files through OpenImageIO (tools and tests only)
#   tavs_frame  (engine/src/frame)  per-frame data the passes consume: camera/light state, uniforms, the
#                                   GPU scene, caster analysis, the host shadow map, the shared settings
#   tavs_passes (passes/)           one file pair per pass
#   tavs_render (engine/src/render) orchestration: the renderer and the temporal method
#   tavs        (engine/src/api)    the public API (engine/include/tavs/*.h) as a shared library: what hosts
#                                   link (tavs::tavs, installed with a CMake package config, see below)
# tavs_engine is everything below the API, for the tools and tests.
function(tavs_module name dir)
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${dir}/*.cpp)
  if(sources)
    add_library(${name} STATIC ${sources})
  else()
    add_library(${name} INTERFACE)
  endif()
  get_target_property(type ${name} TYPE)
  if(type STREQUAL "INTERFACE_LIBRARY")
    set(scope INTERFACE)
  else()
    set(scope PUBLIC)
    target_compile_options(${name} PRIVATE ${TAVS_WARNINGS})
  endif()
  target_include_directories(${name} ${scope}
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/src>
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
    $<INSTALL_INTERFACE:include>)
  target_compile_definitions(${name} ${scope} GLM_FORCE_DEPTH_ZERO_TO_ONE GLM_FORCE_RADIANS GLM_ENABLE_EXPERIMENTAL)
  target_link_libraries(${name} ${scope} Vulkan::Vulkan glm::glm Threads::Threads)
endfunction()

tavs_module(tavs_core ${CMAKE_CURRENT_SOURCE_DIR}/src/core)
tavs_module(tavs_graph ${CMAKE_CURRENT_SOURCE_DIR}/src/graph)
target_link_libraries(tavs_graph PUBLIC tavs_core)
tavs_module(tavs_scene ${CMAKE_CURRENT_SOURCE_DIR}/src/scene)
target_link_libraries(tavs_scene PUBLIC tavs_core PRIVATE TinyGLTF::TinyGLTF nlohmann_json::nlohmann_json fmt::fmt
  OpenImageIO::OpenImageIO OpenImageIO::OpenImageIO_Util)
tavs_module(tavs_vk ${CMAKE_CURRENT_SOURCE_DIR}/src/vk)
target_link_libraries(tavs_vk PUBLIC tavs_core tavs_graph PRIVATE fmt::fmt)

tavs_module(tavs_io ${CMAKE_CURRENT_SOURCE_DIR}/src/io)
target_link_libraries(tavs_io PUBLIC tavs_core PRIVATE OpenImageIO::OpenImageIO OpenImageIO::OpenImageIO_Util)

tavs_module(tavs_frame ${CMAKE_CURRENT_SOURCE_DIR}/src/frame)
target_link_libraries(tavs_frame PUBLIC tavs_core tavs_graph tavs_vk tavs_scene)
tavs_module(tavs_passes ${PROJECT_SOURCE_DIR}/passes)
target_link_libraries(tavs_passes PUBLIC tavs_frame PRIVATE tavs_shaders)
tavs_module(tavs_render ${CMAKE_CURRENT_SOURCE_DIR}/src/render)
target_link_libraries(tavs_render PUBLIC tavs_passes PRIVATE fmt::fmt)

add_library(tavs_engine INTERFACE)
target_link_libraries(tavs_engine INTERFACE tavs_render)
add_library(tavs::engine ALIAS tavs_engine)

# The layering rule, checked on every build (a stamp that depends on every engine source and header).
file(GLOB_RECURSE TAVS_LAYERED_FILES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/src/*.h ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/src/*.inl
  ${CMAKE_CURRENT_SOURCE_DIR}/include/*.h ${PROJECT_SOURCE_DIR}/passes/*.h ${PROJECT_SOURCE_DIR}/passes/*.cpp
  ${PROJECT_SOURCE_DIR}/shaders/common/*.h)
set(TAVS_LAYERS_STAMP ${CMAKE_CURRENT_BINARY_DIR}/layers.checked)
add_custom_command(OUTPUT ${TAVS_LAYERS_STAMP}
  COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -DSTAMP=${TAVS_LAYERS_STAMP}
          -P ${PROJECT_SOURCE_DIR}/tools/cmake/CheckLayers.cmake
  DEPENDS ${TAVS_LAYERED_FILES} ${PROJECT_SOURCE_DIR}/tools/cmake/CheckLayers.cmake
  COMMENT "Checking the engine's layering" VERBATIM)
add_custom_target(tavs_check_layers ALL DEPENDS ${TAVS_LAYERS_STAMP})
foreach(layer tavs_graph tavs_vk tavs_scene tavs_io tavs_frame tavs_passes tavs_render)
  add_dependencies(${layer} tavs_check_layers)
endforeach()

# The public library: engine/src/api over the static modules, linked into one shared object whose only
# public include directory is engine/include and whose only public dependency is Vulkan. The modules
# (and their private dependencies: fmt, tinygltf, ...) are linked in privately, and a version script
# exports only the tavs:: API functions, so a host's own copies of glm / fmt / ... never clash with ours
# and the installed package needs no internal headers or libraries. tavs_io (OpenImageIO) is not part of it.
file(GLOB TAVS_API_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/api/*.cpp)
add_library(tavs SHARED ${TAVS_API_SOURCES})
add_library(tavs::tavs ALIAS tavs)
target_compile_options(tavs PRIVATE ${TAVS_WARNINGS})
target_include_directories(tavs PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(tavs PUBLIC Vulkan::Vulkan PRIVATE tavs_engine)
set(TAVS_EXPORT_MAP ${CMAKE_CURRENT_BINARY_DIR}/tavs.map)
file(WRITE ${TAVS_EXPORT_MAP} [=[{
  global:
    extern "C++" {
      "tavs::statusName(tavs::Status)";
      tavs::createPass*;
      tavs::requiredDeviceFeatures*;
      tavs::checkDeviceSupport*;
    };
  local: *;
};
]=])
target_link_options(tavs PRIVATE "LINKER:--version-script=${TAVS_EXPORT_MAP}" "LINKER:--no-undefined")
set_target_properties(tavs PROPERTIES
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}
  LINK_DEPENDS ${TAVS_EXPORT_MAP}
  EXPORT_NAME tavs)

# Install: headers, the library and the package config (find_package(tavs CONFIG) -> tavs::tavs), all in
# the install component `tavs` (`cmake --install build --component tavs` installs just the package).
install(TARGETS tavs EXPORT tavsTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT tavs
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT tavs
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT tavs
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/include/tavs DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
  COMPONENT tavs FILES_MATCHING PATTERN "*.h")
set(TAVS_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/tavs)
install(EXPORT tavsTargets NAMESPACE tavs:: DESTINATION ${TAVS_CMAKE_DIR} COMPONENT tavs)
configure_package_config_file(${PROJECT_SOURCE_DIR}/tools/cmake/tavsConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/tavsConfig.cmake INSTALL_DESTINATION ${TAVS_CMAKE_DIR})
# 0.x: the library accepts headers of its major version and an older or equal minor (createPass checks
# the same at run time); SameMajorVersion lets find_package(tavs 0.1) find 0.1.x and newer 0.y.
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/tavsConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/tavsConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/tavsConfigVersion.cmake
  DESTINATION ${TAVS_CMAKE_DIR} COMPONENT tavs)
# The same library for builds without CMake: lib/pkgconfig/tavs.pc (`c++ $(pkg-config --cflags --libs tavs)`).
file(RELATIVE_PATH TAVS_PC_PREFIX_FROM_PCDIR /${CMAKE_INSTALL_LIBDIR}/pkgconfig /)
string(REGEX REPLACE "/$" "" TAVS_PC_PREFIX_FROM_PCDIR "${TAVS_PC_PREFIX_FROM_PCDIR}")
configure_file(${PROJECT_SOURCE_DIR}/tools/cmake/tavs.pc.in ${CMAKE_CURRENT_BINARY_DIR}/tavs.pc @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/tavs.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig COMPONENT tavs)
