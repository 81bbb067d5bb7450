# Installs the build into WORK_DIR/prefix, checks what was installed, then configures, builds and runs
# the consumer against it (see CMakeLists.txt).
include(${CMAKE_CURRENT_LIST_DIR}/install_package.cmake)

# The public headers and the package config are there; no internal header is.
foreach(f include/tavs/tavs.h include/tavs/version.h)
  if(NOT EXISTS ${prefix}/${f})
    message(FATAL_ERROR "not installed: ${f}")
  endif()
endforeach()
file(GLOB_RECURSE config ${prefix}/*/tavsConfig.cmake)
file(GLOB_RECURSE version ${prefix}/*/tavsConfigVersion.cmake)
if(NOT config OR NOT version)
  message(FATAL_ERROR "tavsConfig.cmake / tavsConfigVersion.cmake not installed")
endif()
file(GLOB_RECURSE headers RELATIVE ${prefix}/include ${prefix}/include/*)
foreach(h IN LISTS headers)
  if(NOT h MATCHES "^tavs/[a-z_]+\\.h$")
    message(FATAL_ERROR "unexpected installed header: include/${h}")
  endif()
endforeach()

run("consumer configure" ${CMAKE_COMMAND} -S ${CONSUMER_DIR} -B ${WORK_DIR}/build -G ${GENERATOR}
    -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_CXX_COMPILER=${CXX_COMPILER} -DCMAKE_BUILD_TYPE=Release)
run("consumer build" ${CMAKE_COMMAND} --build ${WORK_DIR}/build)
run("consumer run" ${WORK_DIR}/build/tavs_consumer)
expect_consumer_ok("${last_output}")
