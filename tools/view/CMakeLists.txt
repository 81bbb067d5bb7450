# tavs-view: the interactive viewer (GLFW 3.3), a host of the public API like tools/example_host, whose
# kit (scene loading, device, depth pre-pass, shadow map, the frame loop) it builds on (tools/CMakeLists.txt adds
# example_host before view).
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
  find_package(glfw3 3.3 CONFIG REQUIRED)
  find_package(OpenImageIO CONFIG REQUIRED)
  file(GLOB TAVS_VIEW_SHADERS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/shaders/*.vert ${CMAKE_CURRENT_SOURCE_DIR}/shaders/*.frag
       ${CMAKE_CURRENT_SOURCE_DIR}/shaders/*.comp)
  tavs_embed_shaders(tavs_view_shaders INCLUDE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/shaders SOURCES ${TAVS_VIEW_SHADERS})
  file(GLOB TAVS_VIEW_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
  add_executable(tavs-view ${TAVS_VIEW_SOURCES})
  target_link_libraries(tavs-view PRIVATE tavs_host_kit glfw tavs_view_shaders OpenImageIO::OpenImageIO)
  target_compile_options(tavs-view PRIVATE ${TAVS_WARNINGS})
  target_compile_definitions(tavs-view PRIVATE TAVS_DEFAULT_SCENE="${PROJECT_SOURCE_DIR}/assets/default_scene.glb")
endif()
