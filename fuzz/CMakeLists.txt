# The libFuzzer targets (GRASPLING_FUZZ=ON; README.md here says what each fuzzes).
# scripts/fuzz.sh configures this build in build/fuzz and runs them on corpus/<name>/.
find_package(nlohmann_json 3.10 REQUIRED)
find_package(assimp REQUIRED)

set(GRASPLING_FUZZERS config checkpoint network mesh)
foreach(name ${GRASPLING_FUZZERS})
  add_executable(fuzz_${name} fuzz_${name}.cpp)
  target_link_libraries(fuzz_${name} PRIVATE graspling::core nlohmann_json::nlohmann_json)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  list(APPEND GRASPLING_FUZZER_TARGETS fuzz_${name})
endforeach()

# The mesh loader's reader process, built without the fuzz build's sanitizers and coverage
# (scene/mesh.cpp runs it in the process it forks): it is crash-isolated, so instrumenting it
# finds nothing, and under AddressSanitizer it was the mesh fuzzer's cost.
add_executable(fuzz_mesh_reader mesh_reader.cpp ${PROJECT_SOURCE_DIR}/core/scene/src/mesh.cpp)
# Left out of the build's own options (graspling_apply_build_options, CMakeLists.txt).
set_property(TARGET fuzz_mesh_reader PROPERTY GRASPLING_NO_BUILD_OPTIONS TRUE)
target_include_directories(fuzz_mesh_reader PRIVATE ${PROJECT_SOURCE_DIR}/core/scene/include
                                                    ${PROJECT_SOURCE_DIR}/core/scene/src
                                                    ${PROJECT_SOURCE_DIR}/core/physics/include
                                                    ${PROJECT_SOURCE_DIR}/core/common/include)
target_compile_features(fuzz_mesh_reader PRIVATE cxx_std_20)
target_link_libraries(fuzz_mesh_reader PRIVATE Eigen3::Eigen assimp::assimp)
add_dependencies(fuzz_mesh fuzz_mesh_reader)
list(APPEND GRASPLING_FUZZER_TARGETS fuzz_mesh_reader)

# Writes the generated seed inputs of corpus/ (networks, states, checkpoints, the default
# config, the edge cases) and config.dict: make_corpus <fuzz folder>.
add_executable(make_corpus make_corpus.cpp)
target_link_libraries(make_corpus PRIVATE graspling::core nlohmann_json::nlohmann_json)

add_custom_target(fuzzers DEPENDS ${GRASPLING_FUZZER_TARGETS} make_corpus)
