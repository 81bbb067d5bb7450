# Installs the build into WORK_DIR/prefix and builds the consumer (consumer/main.cpp) with nothing but
# `c++ $(pkg-config --cflags --libs tavs)` against the installed tavs.pc, then runs it.
include(${CMAKE_CURRENT_LIST_DIR}/install_package.cmake)

file(GLOB_RECURSE pc ${prefix}/*/pkgconfig/tavs.pc)
list(LENGTH pc n)
if(NOT n EQUAL 1)
  message(FATAL_ERROR "expected one installed tavs.pc, found: ${pc}")
endif()
get_filename_component(pcdir ${pc} DIRECTORY)
file(GLOB_RECURSE config ${prefix}/*/cmake/tavs/tavsConfig.cmake)
get_filename_component(configdir ${config} DIRECTORY)
get_filename_component(configlib ${configdir}/../.. ABSOLUTE)
get_filename_component(pclib ${pcdir}/.. ABSOLUTE)
if(NOT pclib STREQUAL configlib)
  message(FATAL_ERROR "tavs.pc (${pcdir}) is not beside the CMake package (${configdir})")
endif()

set(env ${CMAKE_COMMAND} -E env PKG_CONFIG_PATH=${pcdir})
run("pkg-config --modversion" ${env} ${PKG_CONFIG} --modversion tavs)
string(STRIP "${last_output}" version)
if(NOT version STREQUAL EXPECTED_VERSION)
  message(FATAL_ERROR "pkg-config says tavs ${version}, the build is ${EXPECTED_VERSION}")
endif()
run("c++ with pkg-config" ${env} sh -c
    "\"${CXX_COMPILER}\" -std=c++20 -Wall -Wextra -Wpedantic -Werror \"${CONSUMER_DIR}/main.cpp\" -o \"${WORK_DIR}/tavs_consumer\" $(\"${PKG_CONFIG}\" --cflags --libs tavs)")
# The .pc gives no rpath (a system install needs none); the loader is pointed at the prefix instead.
run("consumer run" ${CMAKE_COMMAND} -E env LD_LIBRARY_PATH=${pclib} ${WORK_DIR}/tavs_consumer)
expect_consumer_ok("${last_output}")
