# graspling::core — physics-agnostic: never includes an engine header.
#
# The core is built in layers (docs/architecture.md): each is an object library with its own
# include root (<layer>/include/graspling/<layer>/) that links only the layers it may use, so
# a header of a layer above, or of a layer beside it that it does not use, is not found and
# the build fails. graspling_core is the layers' objects in one library.

# graspling/version.hpp, from the project version: the one place the version is written.
set(GRASPLING_GENERATED_INCLUDE ${PROJECT_BINARY_DIR}/generated/include)
configure_file(${PROJECT_SOURCE_DIR}/cmake/version.hpp.in
               ${GRASPLING_GENERATED_INCLUDE}/graspling/version.hpp @ONLY)

set(GRASPLING_LAYERS "")
# graspling_layer(<name> [USES <lower layer>...]): the object library graspling_<name> from
# <name>/src/*.cpp, its headers in <name>/include, its private headers in <name>/src.
function(graspling_layer name)
  cmake_parse_arguments(PARSE_ARGV 1 L "" "" "USES")
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${name}/src/*.cpp)
  add_library(graspling_${name} OBJECT ${sources})
  target_include_directories(graspling_${name}
    PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/${name}/include>
    PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/${name}/src)
  target_link_libraries(graspling_${name} PUBLIC Eigen3::Eigen)
  foreach(lower ${L_USES})
    target_link_libraries(graspling_${name} PUBLIC graspling_${lower})
  endforeach()
  target_compile_features(graspling_${name} PUBLIC cxx_std_20)
  if(GRASPLING_FUZZ)
    # A fuzz build (fuzz/README.md) compiles the core with clang and the sanitizers in CI
    # (scripts/test.sh): the heaviest headers, precompiled once per layer, save build time.
    target_precompile_headers(graspling_${name} PRIVATE <Eigen/Core> <Eigen/Geometry>
                              <algorithm> <functional> <map> <memory> <string> <vector>)
  endif()
  set(GRASPLING_LAYERS ${GRASPLING_LAYERS} ${name} PARENT_SCOPE)
endfunction()

# Lowest first. Each layer names every layer it includes from (common is below all).
graspling_layer(common)
graspling_layer(physics USES common)
graspling_layer(body USES physics common)
graspling_layer(control USES body physics common)
graspling_layer(touch USES control body physics common)
graspling_layer(vision USES physics common)
graspling_layer(learn USES common)
graspling_layer(scene USES body physics common)
graspling_layer(experiment USES touch control vision learn scene body physics common)

target_include_directories(graspling_common PUBLIC $<BUILD_INTERFACE:${GRASPLING_GENERATED_INCLUDE}>)
target_link_libraries(graspling_common PUBLIC ${CMAKE_DL_LIBS})
# assimp reads target meshes (scene/src/mesh.cpp); private: no assimp type in a public header.
find_package(assimp REQUIRED)
target_link_libraries(graspling_scene PRIVATE assimp::assimp)
# nlohmann/json reads config files and writes reports (experiment/); header-only and private.
find_package(nlohmann_json 3.10 REQUIRED)
target_link_libraries(graspling_experiment PRIVATE nlohmann_json::nlohmann_json)
if(GRASPLING_FUZZ)
  target_precompile_headers(graspling_experiment PRIVATE <nlohmann/json.hpp>)
  # The mesh loader runs fuzz/'s uninstrumented reader in its reader process.
  target_compile_definitions(graspling_scene
                             PRIVATE GRASPLING_FUZZ_MESH_READER="$<TARGET_FILE:fuzz_mesh_reader>")
endif()

add_library(graspling_core)
add_library(graspling::core ALIAS graspling_core)
set_target_properties(graspling_core PROPERTIES EXPORT_NAME core OUTPUT_NAME graspling_core)
set(layer_includes "")
foreach(layer ${GRASPLING_LAYERS})
  target_sources(graspling_core PRIVATE $<TARGET_OBJECTS:graspling_${layer}>)
  list(APPEND layer_includes $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/${layer}/include>)
endforeach()
target_include_directories(graspling_core PUBLIC ${layer_includes}
  $<BUILD_INTERFACE:${GRASPLING_GENERATED_INCLUDE}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(graspling_core PUBLIC Eigen3::Eigen PRIVATE ${CMAKE_DL_LIBS} assimp::assimp)
target_compile_features(graspling_core PUBLIC cxx_std_20)
set(GRASPLING_LAYERS ${GRASPLING_LAYERS} PARENT_SCOPE)
if(NOT SKBUILD)
  install(TARGETS graspling_core EXPORT grasplingTargets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
  foreach(layer ${GRASPLING_LAYERS})
    install(DIRECTORY ${layer}/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  endforeach()
  install(FILES ${GRASPLING_GENERATED_INCLUDE}/graspling/version.hpp
          DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/graspling)
endif()
