# The engine is built as one static library per module so each can be tested on its own:
#   tavs_core   (engine/src/core)  errors, maths shared with the shaders
#   tavs_graph  (engine/src/graph) frame graph, no device needed
#   tavs_scene  (engine/src/scene) glTF loading, validation, animation, adjacency
#   tavs_vk     (engine/src/vk)    Vulkan device, memory, pipelines, queries, the graph's Vulkan backend
#   tavs_io     (engine/src/io)    EXR / PNG files through OpenImageIO
#   tavs_engine (engine/src/render + ../passes) the passes and the renderer that wires them into a frame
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
target_link_libraries(tavs_scene PUBLIC tavs_core PRIVATE TinyGLTF::TinyGLTF nlohmann_json::nlohmann_json fmt::fmt)
tavs_module(tavs_vk ${CMAKE_CURRENT_SOURCE_DIR}/src/vk)
target_link_libraries(tavs_vk PUBLIC tavs_core tavs_graph PRIVATE fmt::fmt)

tavs_module(tavs_io ${CMAKE_CURRENT_SOURCE_DIR}/src/io)
target_link_libraries(tavs_io PUBLIC tavs_core PRIVATE OpenImageIO::OpenImageIO OpenImageIO::OpenImageIO_Util)

file(GLOB_RECURSE TAVS_ENGINE_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/src/render/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/src/api/*.cpp ${PROJECT_SOURCE_DIR}/passes/*.cpp)
if(TAVS_ENGINE_SOURCES)
  add_library(tavs_engine STATIC ${TAVS_ENGINE_SOURCES})
  target_compile_options(tavs_engine PRIVATE ${TAVS_WARNINGS})
  target_link_libraries(tavs_engine PUBLIC tavs_core tavs_graph tavs_scene tavs_vk PRIVATE tavs_shaders fmt::fmt)
else()
  add_library(tavs_engine INTERFACE)
  target_link_libraries(tavs_engine INTERFACE tavs_core tavs_graph tavs_scene tavs_vk)
endif()
add_library(tavs::engine ALIAS tavs_engine)
