# Command-line tools. Code shared between them lives in common/.
find_package(CLI11 CONFIG REQUIRED)
add_library(tavs_tool_common STATIC common/cli_options.cpp common/cli_parse.cpp common/timing_table.cpp)
target_link_libraries(tavs_tool_common PUBLIC tavs_engine tavs_io CLI11::CLI11)
target_include_directories(tavs_tool_common PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(tavs_tool_common PRIVATE TAVS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_compile_options(tavs_tool_common PRIVATE ${TAVS_WARNINGS})

foreach(tool render profile bench example_host view)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${tool}/CMakeLists.txt)
    add_subdirectory(${tool})
  endif()
endforeach()
