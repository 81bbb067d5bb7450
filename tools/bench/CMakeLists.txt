# tavs-bench-temporal: the temporal method's benchmark (docs/temporal.md has the table and how to reproduce it).
add_executable(tavs-bench-temporal main.cpp scenes.cpp)
target_link_libraries(tavs-bench-temporal PRIVATE tavs_tool_common)
target_compile_options(tavs-bench-temporal PRIVATE ${TAVS_WARNINGS})

# tavs-bench-register: registerMesh's cost against the number of meshes (docs/integration.md has the table).
add_executable(tavs-bench-register register_main.cpp)
target_link_libraries(tavs-bench-register PRIVATE tavs_host_kit)
target_compile_options(tavs-bench-register PRIVATE ${TAVS_WARNINGS})
