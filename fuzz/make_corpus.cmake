# Copies the repository's inputs into the fuzzers' seed corpus, one folder per target, each file
# named after its path (cmake -DSOURCE_DIR=... -DCORPUS_DIR=... -P make_corpus.cmake).
function(seed target)
  file(MAKE_DIRECTORY "${CORPUS_DIR}/${target}")
  foreach(file IN LISTS ARGN)
    file(RELATIVE_PATH rel "${SOURCE_DIR}" "${file}")
    string(REPLACE "/" "_" name "${rel}")
    file(COPY_FILE "${file}" "${CORPUS_DIR}/${target}/${name}" ONLY_IF_DIFFERENT)
  endforeach()
endfunction()

file(GLOB_RECURSE scenes "${SOURCE_DIR}/data/*.yaml" "${SOURCE_DIR}/tests/data/*.yaml"
     "${SOURCE_DIR}/bench/*.yaml")
file(GLOB case_scenes "${SOURCE_DIR}/verification/cases/*/*.yaml")
list(FILTER case_scenes EXCLUDE REGEX "/case\\.yaml$")
file(GLOB cases "${SOURCE_DIR}/verification/cases/*/case.yaml")
file(GLOB_RECURSE particles "${SOURCE_DIR}/fuzz/seeds/particles/*" "${SOURCE_DIR}/tests/data/*.xyzr")
seed(fuzz_scene ${scenes} ${case_scenes})
seed(fuzz_case_config ${cases})
seed(fuzz_particle_file ${particles})
