add_executable(tavs-render main.cpp)
target_link_libraries(tavs-render PRIVATE tavs_tool_common)
target_compile_options(tavs-render PRIVATE ${TAVS_WARNINGS})
install(TARGETS tavs-render RUNTIME DESTINATION bin)
