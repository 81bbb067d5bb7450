# tavs-bench-temporal: the temporal method's benchmark (docs/temporal.md has the table and how to reproduce it).
add_executable(tavs-bench-temporal main.cpp scenes.cpp)
target_link_libraries(tavs-bench-temporal PRIVATE tavs_tool_common)
target_compile_options(tavs-bench-temporal PRIVATE ${TAVS_WARNINGS})

# tavs-bench-register: registerMesh's cost against the number of meshes (docs/integration.md has the table).
add_executable(tavs-bench-register register_main.cpp)
target_link_libraries(tavs-bench-register PRIVATE tavs_host_kit)
target_compile_options(tavs-bench-register PRIVATE ${TAVS_WARNINGS})

# tavs-bench-soak: thousands of frames per method (tool path) and on the host API path, with RSS and
# Vulkan memory at intervals (docs/hardening.md has a long run; a short one is a ctest).
add_executable(tavs-bench-soak soak_main.cpp)
target_link_libraries(tavs-bench-soak PRIVATE tavs_tool_common tavs_host_kit)
target_compile_definitions(tavs-bench-soak PRIVATE TAVS_DEFAULT_SCENE="${PROJECT_SOURCE_DIR}/assets/default_scene.glb")
target_compile_options(tavs-bench-soak PRIVATE ${TAVS_WARNINGS})
