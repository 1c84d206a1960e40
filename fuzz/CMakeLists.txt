# libFuzzer targets (doc/reliability.md). Built by the `fuzz` preset (clang, VDEM_FUZZ=ON, the
# whole project instrumented with -fsanitize=fuzzer-no-link,address,undefined); run by
# tools/fuzz.sh.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "VDEM_FUZZ needs clang (libFuzzer): configure with the `fuzz` preset")
endif()

add_library(vdem_fuzz_common STATIC fuzz_common.cpp)
target_link_libraries(vdem_fuzz_common PUBLIC yaml-cpp)

foreach(target fuzz_scene fuzz_particle_file fuzz_case_config)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE vdem_fuzz_common)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
target_link_libraries(fuzz_scene PRIVATE vdem::framework)
target_link_libraries(fuzz_particle_file PRIVATE vdem::framework)
target_link_libraries(fuzz_case_config PRIVATE vdem::verification)

# The seed corpus, copied at build time from the repository's own inputs (not kept in the
# repository): every scene YAML for fuzz_scene, every case.yaml for fuzz_case_config, the
# particle files for fuzz_particle_file (with the few small seeds in fuzz/seeds/particles).
add_custom_target(fuzz_corpus ALL
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -DCORPUS_DIR=${CMAKE_CURRENT_BINARY_DIR}/corpus -P ${CMAKE_CURRENT_SOURCE_DIR}/make_corpus.cmake
  COMMENT "Seed corpus for the fuzz targets in ${CMAKE_CURRENT_BINARY_DIR}/corpus"
  VERBATIM)
