# The libFuzzer targets (GRASPLING_FUZZ=ON; README.md here says what each fuzzes).
# scripts/fuzz.sh configures this build in build/fuzz and runs them on corpus/<name>/.
find_package(nlohmann_json 3.10 REQUIRED)

set(GRASPLING_FUZZERS config checkpoint network mesh)
foreach(name ${GRASPLING_FUZZERS})
  add_executable(fuzz_${name} fuzz_${name}.cpp)
  target_link_libraries(fuzz_${name} PRIVATE graspling::core nlohmann_json::nlohmann_json)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  list(APPEND GRASPLING_FUZZER_TARGETS fuzz_${name})
endforeach()

# Writes the generated seed inputs of corpus/ (networks, states, checkpoints, the default
# config, the edge cases) and config.dict: make_corpus <fuzz folder>.
add_executable(make_corpus make_corpus.cpp)
target_link_libraries(make_corpus PRIVATE graspling::core nlohmann_json::nlohmann_json)

add_custom_target(fuzzers DEPENDS ${GRASPLING_FUZZER_TARGETS} make_corpus)
