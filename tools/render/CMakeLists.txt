add_executable(tavs-render main.cpp renderdoc_capture.cpp)
# renderdoc_app.h (Debian librenderdoc-dev) is only a header: RenderDoc is looked up with dlopen at run
# time, and only when it is already loaded (--capture-frame).
find_path(TAVS_RENDERDOC_INCLUDE renderdoc_app.h REQUIRED)
target_include_directories(tavs-render PRIVATE ${TAVS_RENDERDOC_INCLUDE})
target_link_libraries(tavs-render PRIVATE tavs_tool_common ${CMAKE_DL_LIBS})
target_compile_options(tavs-render PRIVATE ${TAVS_WARNINGS})
install(TARGETS tavs-render RUNTIME DESTINATION bin)
