# graspling::core — physics-agnostic: never includes an engine header.
file(GLOB_RECURSE GRASPLING_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(graspling_core ${GRASPLING_CORE_SOURCES})
# assimp reads target meshes (scene/mesh.cpp); private: no assimp type in a public header.
find_package(assimp REQUIRED)
# nlohmann/json reads config files and writes reports (experiment/); header-only and private.
find_package(nlohmann_json 3.10 REQUIRED)
add_library(graspling::core ALIAS graspling_core)
set_target_properties(graspling_core PROPERTIES EXPORT_NAME core OUTPUT_NAME graspling_core)
# graspling/version.hpp, from the project version: the one place the version is written.
set(GRASPLING_GENERATED_INCLUDE ${PROJECT_BINARY_DIR}/generated/include)
configure_file(${PROJECT_SOURCE_DIR}/cmake/version.hpp.in
               ${GRASPLING_GENERATED_INCLUDE}/graspling/version.hpp @ONLY)
target_include_directories(graspling_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${GRASPLING_GENERATED_INCLUDE}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(graspling_core PUBLIC Eigen3::Eigen PRIVATE ${CMAKE_DL_LIBS} assimp::assimp
                                                             $<BUILD_INTERFACE:nlohmann_json::nlohmann_json>)
target_compile_features(graspling_core PUBLIC cxx_std_20)
if(NOT SKBUILD)
  install(TARGETS graspling_core EXPORT grasplingTargets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
endif()
if(GRASPLING_FUZZ)
  # The mesh loader runs fuzz/'s uninstrumented reader in its reader process.
  target_compile_definitions(graspling_core
                             PRIVATE GRASPLING_FUZZ_MESH_READER="$<TARGET_FILE:fuzz_mesh_reader>")
  # A fuzz build (fuzz/README.md) compiles the core with clang and the sanitizers in CI
  # (scripts/test.sh): the heaviest headers, precompiled once, save some 30 % of its build time.
  target_precompile_headers(graspling_core PRIVATE <Eigen/Core> <Eigen/Geometry>
                            <nlohmann/json.hpp> <algorithm> <functional> <map> <memory>
                            <string> <vector>)
endif()
