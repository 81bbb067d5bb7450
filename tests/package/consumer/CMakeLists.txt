# A host project that knows nothing of the tavs source tree: only the installed package.
cmake_minimum_required(VERSION 3.25)
project(tavs_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(tavs 0.2 CONFIG REQUIRED)
add_executable(tavs_consumer main.cpp)
target_link_libraries(tavs_consumer PRIVATE tavs::tavs)
target_compile_options(tavs_consumer PRIVATE -Wall -Wextra -Wpedantic -Werror)
