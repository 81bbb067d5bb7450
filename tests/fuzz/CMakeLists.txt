# The loader fuzzer (libFuzzer): configured only by -DTAVS_FUZZ=ON with clang, in its own build folder
# (see README.md, Tests). Two ctest cases: the committed seed corpus replayed once, and a bounded
# 60 s fuzzing run that starts from it. New inputs go to the build folder, never into the sources.
add_executable(tavs_fuzz_loader fuzz_loader.cpp)
target_link_libraries(tavs_fuzz_loader PRIVATE tavs_scene)
target_compile_options(tavs_fuzz_loader PRIVATE ${TAVS_WARNINGS})
target_link_options(tavs_fuzz_loader PRIVATE -fsanitize=fuzzer)

set(TAVS_FUZZ_CORPUS ${CMAKE_CURRENT_SOURCE_DIR}/corpus)
set(TAVS_FUZZ_WORK ${CMAKE_CURRENT_BINARY_DIR}/work-corpus)
set(TAVS_FUZZ_ARTIFACTS ${CMAKE_CURRENT_BINARY_DIR}/artifacts)
file(MAKE_DIRECTORY ${TAVS_FUZZ_WORK} ${TAVS_FUZZ_ARTIFACTS})
# -rss_limit_mb / -timeout: a file that makes the loader allocate gigabytes or spin is a finding too.
set(TAVS_FUZZ_FLAGS -rss_limit_mb=2048 -timeout=10 -dict=${CMAKE_CURRENT_SOURCE_DIR}/gltf.dict
    -artifact_prefix=${TAVS_FUZZ_ARTIFACTS}/)

add_test(NAME fuzz.corpus_replay COMMAND tavs_fuzz_loader ${TAVS_FUZZ_FLAGS} -runs=0 ${TAVS_FUZZ_CORPUS})
set(TAVS_FUZZ_SECONDS 60 CACHE STRING "Length of the bounded fuzzing run (fuzz.run) in seconds")
add_test(NAME fuzz.run COMMAND tavs_fuzz_loader ${TAVS_FUZZ_FLAGS} -max_total_time=${TAVS_FUZZ_SECONDS}
         -print_final_stats=1 ${TAVS_FUZZ_WORK} ${TAVS_FUZZ_CORPUS})
math(EXPR TAVS_FUZZ_TIMEOUT "${TAVS_FUZZ_SECONDS} + 120")
set_tests_properties(fuzz.run PROPERTIES TIMEOUT ${TAVS_FUZZ_TIMEOUT})
# Leak checking stays on, with the suppressions of the sanitizer stage (modules tavs does not build).
set_tests_properties(
  fuzz.corpus_replay fuzz.run
  PROPERTIES ENVIRONMENT
             "UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1;LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/tools/sanitize/lsan.supp:print_suppressions=0")
