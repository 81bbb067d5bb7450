# Shared by the package tests: run() fails the test with the command's output, and the build is
# installed (component tavs only: the tools' install rules need every tool built) into WORK_DIR/prefix.
file(REMOVE_RECURSE ${WORK_DIR})
set(prefix ${WORK_DIR}/prefix)

function(run what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${what} failed (${rc}):\n${out}\n${err}")
  endif()
  set(last_output "${out}" PARENT_SCOPE)
endfunction()

run("cmake --install" ${CMAKE_COMMAND} --install ${TAVS_BUILD_DIR} --prefix ${prefix} --component tavs)

# The consumer prints "tavs consumer: ok" when every check passed.
function(expect_consumer_ok output)
  message(STATUS "${output}")
  if(NOT output MATCHES "tavs consumer: ok")
    message(FATAL_ERROR "the consumer did not report ok")
  endif()
endfunction()
