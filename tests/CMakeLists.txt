# One Catch2 executable per folder of tests (tests/core/<area>, tests/backends), so each
# area builds and runs on its own. Backend-parametrised tests run once per backend, as the
# ctest entries backend.<name>, selected through GRASPLING_TEST_BACKENDS.
find_package(Catch2 2 REQUIRED)

add_library(graspling_test_main OBJECT support/catch_main.cpp)
target_link_libraries(graspling_test_main PUBLIC Catch2::Catch2)

# Every backend the build found (backends/CMakeLists.txt), the plugin-only ones too (loaded
# from the plugin folder for their tests).
get_property(GRASPLING_TEST_BACKEND_NAMES GLOBAL PROPERTY GRASPLING_BACKENDS)
get_property(GRASPLING_TEST_PLUGIN_BACKENDS GLOBAL PROPERTY GRASPLING_PLUGIN_BACKENDS)

function(graspling_add_test_folder name dir per_backend)
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${dir}/*.cpp)
  if(NOT sources)
    return()
  endif()
  add_executable(tests_${name} ${sources} $<TARGET_OBJECTS:graspling_test_main>)
  target_include_directories(tests_${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(tests_${name} PRIVATE graspling::graspling Catch2::Catch2)
  target_compile_definitions(tests_${name} PRIVATE
    GRASPLING_TEST_PLUGIN_DIR="${CMAKE_BINARY_DIR}/plugins"
    GRASPLING_TEST_DATA_DIR="${CMAKE_SOURCE_DIR}/tests/data")
  # Tests that do not depend on a backend run once; in tests/backends, those tagged
  # [backend] run once per backend. Hidden probes ([.]) never run here: Catch2 v2 runs hidden
  # tests when a spec only excludes tags, so "~[.]" keeps them out.
  add_test(NAME ${name} COMMAND tests_${name} "~[backend]~[.]")
  set_tests_properties(${name} PROPERTIES SKIP_RETURN_CODE 4)
  if(NOT per_backend)
    return()
  endif()
  foreach(b ${GRASPLING_TEST_BACKEND_NAMES} ${GRASPLING_TEST_PLUGIN_BACKENDS})
    get_property(tags GLOBAL PROPERTY GRASPLING_BACKEND_TESTS_${b})
    add_test(NAME ${name}.${b} COMMAND tests_${name} "${tags}")
    set(env "GRASPLING_TEST_BACKENDS=${b}")
    if(b IN_LIST GRASPLING_TEST_PLUGIN_BACKENDS)
      list(APPEND env "GRASPLING_PLUGIN_PATH=${CMAKE_BINARY_DIR}/plugins")
    endif()
    set_tests_properties(${name}.${b} PROPERTIES ENVIRONMENT "${env}")
  endforeach()
endfunction()

file(GLOB areas LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}/core
     ${CMAKE_CURRENT_SOURCE_DIR}/core/*)
foreach(area ${areas})
  if(IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/core/${area})
    graspling_add_test_folder(${area} ${CMAKE_CURRENT_SOURCE_DIR}/core/${area} OFF)
  endif()
endforeach()
graspling_add_test_folder(backends ${CMAKE_CURRENT_SOURCE_DIR}/backends ON)

# A lint of the Bullet backend's sources: no default-constructed Bullet math value, which is
# uninitialised (tests/lint/bullet_default_constructed.cmake says why).
if(TARGET graspling_bullet)
  add_test(NAME lint.bullet_default_constructed
    COMMAND ${CMAKE_COMMAND} -DDIR=${CMAKE_SOURCE_DIR}/backends/bullet
            -P ${CMAKE_CURRENT_SOURCE_DIR}/lint/bullet_default_constructed.cmake)
endif()

# The core's layers may not include an engine header (the build cannot see it: Debian puts the
# engines' headers under /usr/include).
add_test(NAME lint.core_engine_free
  COMMAND ${CMAKE_COMMAND} -DDIR=${CMAKE_SOURCE_DIR}/core
          -P ${CMAKE_CURRENT_SOURCE_DIR}/lint/core_engine_free.cmake)

# The layers (core/CMakeLists.txt, docs/architecture.md): a source of a layer that includes a
# header of a layer it may not use does not build. Each probe is a one-line source of layer
# <layer> including <header>, an object library left out of the normal build; the test builds
# it (kind|layer|header). The forbidden ones pass only on the compiler's "not found" for that very header; the
# allowed ones (a layer including what it uses) must build, so the probes themselves work.
set(GRASPLING_LAYER_PROBES
  "forbidden|common|physics/world.hpp"
  "forbidden|physics|body/hand_arm.hpp"
  "forbidden|body|touch/touch_system.hpp"
  "forbidden|body|control/arm_controller.hpp"
  "forbidden|control|touch/grasp_reflex.hpp"
  "forbidden|vision|scene/target.hpp"
  "forbidden|learn|physics/world.hpp"
  "forbidden|scene|experiment/trial.hpp"
  "forbidden|touch|experiment/hand_gap.hpp"
  "allowed|touch|control/arm_controller.hpp"
  "allowed|learn|common/random.hpp"
  "allowed|experiment|scene/target.hpp")
set(probe_index 0)
foreach(probe ${GRASPLING_LAYER_PROBES})
  string(REPLACE "|" ";" fields "${probe}")
  list(GET fields 0 kind)
  list(GET fields 1 layer)
  list(GET fields 2 header)
  math(EXPR probe_index "${probe_index} + 1")
  set(target layer_probe_${probe_index}_${layer})
  set(source ${CMAKE_CURRENT_BINARY_DIR}/layer_probes/${target}.cpp)
  file(WRITE ${source} "// ${kind}: layer ${layer} includes ${header}\n#include \"graspling/${header}\"\n")
  add_library(${target} OBJECT EXCLUDE_FROM_ALL ${source})
  target_link_libraries(${target} PRIVATE graspling_${layer})
  string(REPLACE "/" "." name "${header}")
  add_test(NAME layers.${kind}.${layer}.${name}
    COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target ${target})
  if(kind STREQUAL "forbidden")
    string(REPLACE "." "\\." header_re "${header}")
    set_tests_properties(layers.${kind}.${layer}.${name} PROPERTIES
      PASS_REGULAR_EXPRESSION "graspling/${header_re}: No such file")
  endif()
  set_tests_properties(layers.${kind}.${layer}.${name} PROPERTIES RUN_SERIAL TRUE LABELS layers)
endforeach()

# graspling added to another project as a subdirectory leaves that project's settings alone
# (a configure only, in a few seconds).
set(subproject_dir ${CMAKE_CURRENT_BINARY_DIR}/subproject_consumer)
add_test(NAME subproject_consumer
  COMMAND sh -c "rm -rf '${subproject_dir}' && '${CMAKE_COMMAND}' -S '${CMAKE_CURRENT_SOURCE_DIR}/consumer/subproject' -B '${subproject_dir}' -G '${CMAKE_GENERATOR}' -DGRASPLING_SOURCE_DIR='${CMAKE_SOURCE_DIR}'")
set_tests_properties(subproject_consumer PROPERTIES PASS_REGULAR_EXPRESSION "parent's settings are untouched")

# The consumer test: a tiny outside project finds the installed package with find_package.
add_test(NAME install_consumer
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -DBUILD_DIR=${CMAKE_BINARY_DIR}
          -DGENERATOR=${CMAKE_GENERATOR} -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run.cmake)
set_tests_properties(install_consumer PROPERTIES LABELS slow)
