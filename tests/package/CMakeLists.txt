# package.*: `cmake --install` of this build into a temporary prefix, then a tiny external project
# (consumer/) configured with find_package(tavs CONFIG REQUIRED) against it, built and run. Needs the
# tavs target built (ctest after a full build); no network, no GPU (the consumer creates nothing).
add_test(NAME package.FindPackageConsumer
  COMMAND ${CMAKE_COMMAND}
    -DTAVS_BUILD_DIR=${PROJECT_BINARY_DIR}
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/work
    -DCONSUMER_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
    -DGENERATOR=${CMAKE_GENERATOR}
    -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/run_package_test.cmake)
set_tests_properties(package.FindPackageConsumer PROPERTIES TIMEOUT 300 LABELS package)

# package.PkgConfigConsumer: the same consumer built with plain `c++ $(pkg-config --cflags --libs tavs)`
# against the installed lib/pkgconfig/tavs.pc, and run.
find_program(TAVS_PKG_CONFIG NAMES pkg-config pkgconf REQUIRED)
add_test(NAME package.PkgConfigConsumer
  COMMAND ${CMAKE_COMMAND}
    -DTAVS_BUILD_DIR=${PROJECT_BINARY_DIR}
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/work-pkg-config
    -DCONSUMER_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
    -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
    -DPKG_CONFIG=${TAVS_PKG_CONFIG}
    -DEXPECTED_VERSION=${PROJECT_VERSION}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/run_pkg_config_test.cmake)
set_tests_properties(package.PkgConfigConsumer PROPERTIES TIMEOUT 300 LABELS package)
