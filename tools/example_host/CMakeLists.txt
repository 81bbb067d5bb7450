# The example host (docs/integration.md): a host engine of its own that embeds tavs through the public
# API only. It links tavs::tavs (public headers: engine/include) and nothing else of the engine; its
# scene comes from tinygltf directly. tavs_host_kit is shared with tavs-view and the host tests.
if(TARGET tavs_host_kit)
  return()
endif()
file(GLOB TAVS_HOST_SHADERS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/shaders/*.vert ${CMAKE_CURRENT_SOURCE_DIR}/shaders/*.frag)
tavs_embed_shaders(tavs_host_shaders INCLUDE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/shaders SOURCES ${TAVS_HOST_SHADERS})

add_library(tavs_host_kit STATIC host_args.cpp host_scene.cpp host_vulkan.cpp host_pipeline.cpp host_renderer.cpp
            host_shadow_map.cpp)
target_include_directories(tavs_host_kit PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(tavs_host_kit PUBLIC GLM_FORCE_DEPTH_ZERO_TO_ONE GLM_FORCE_RADIANS)
target_link_libraries(tavs_host_kit PUBLIC tavs::tavs Vulkan::Vulkan glm::glm PRIVATE TinyGLTF::TinyGLTF tavs_host_shaders)
target_compile_options(tavs_host_kit PRIVATE ${TAVS_WARNINGS})

add_executable(tavs-example-host main.cpp)
target_link_libraries(tavs-example-host PRIVATE tavs_host_kit)
target_compile_definitions(tavs-example-host PRIVATE TAVS_DEFAULT_SCENE="${PROJECT_SOURCE_DIR}/assets/default_scene.glb")
target_compile_options(tavs-example-host PRIVATE ${TAVS_WARNINGS})
