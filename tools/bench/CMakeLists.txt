# tavs-bench-temporal: the temporal method's benchmark (docs/temporal.md has the table and how to reproduce it).
add_executable(tavs-bench-temporal main.cpp scenes.cpp)
target_link_libraries(tavs-bench-temporal PRIVATE tavs_tool_common)
target_compile_options(tavs-bench-temporal PRIVATE ${TAVS_WARNINGS})
