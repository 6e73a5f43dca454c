cmake_minimum_required(VERSION 3.22)
project(graspling VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Infant-like reach-to-grasp learning from touch, on swappable physics engines")

set(GRASPLING_TOP_LEVEL OFF)
if(CMAKE_CURRENT_SOURCE_DIR STREQUAL CMAKE_SOURCE_DIR)
  set(GRASPLING_TOP_LEVEL ON)
endif()

# Everything below is set for graspling's own directories only (plain variables, and cache
# entries under GRASPLING_ names): a project that adds graspling with add_subdirectory or
# FetchContent keeps its own standard, build type, library kind and flags, and an installed
# graspling passes on only its targets' usage requirements (C++20, Eigen, the include dirs).
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
# Shared by default: a backend plugin loaded at run time must see the same graspling_core
# as the program that loads it (one World vtable, one registry).
option(GRASPLING_SHARED_LIBS "Build graspling's libraries as shared libraries" ON)
set(BUILD_SHARED_LIBS ${GRASPLING_SHARED_LIBS})
set(CMAKE_CXX_VISIBILITY_PRESET default)
if(NOT CMAKE_INSTALL_RPATH)
  set(CMAKE_INSTALL_RPATH "$ORIGIN:$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
endif()
if(GRASPLING_TOP_LEVEL AND NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  # Asserts stay on in RelWithDebInfo: they check programmer errors, which a user build must
  # still catch (user and config errors are exceptions instead).
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()
string(REPLACE "-DNDEBUG" "" CMAKE_CXX_FLAGS_RELWITHDEBINFO "${CMAKE_CXX_FLAGS_RELWITHDEBINFO}")
if(GRASPLING_TOP_LEVEL)
  # compile_commands.json for clang-tidy (scripts/clang-tidy.sh) and editors.
  set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
endif()

# The C++ library, both backends and the test suites under AddressSanitizer (with
# LeakSanitizer) and UndefinedBehaviorSanitizer (scripts/sanitize.sh builds build/asan with it
# and runs ctest; docs/testing.md). GCC or clang. Benchmarks and examples are off by default
# in such a build (they are not tests); the Python module can be, for an interpreter with the
# sanitizer runtimes preloaded (scripts/sanitize.sh --python).
option(GRASPLING_SANITIZE "Build with -fsanitize=address,undefined (scripts/sanitize.sh)" OFF)
# ThreadSanitizer, a build of its own (it cannot share a process with ASan): the experiment's
# thread pools and speculative trials (scripts/sanitize.sh --thread).
option(GRASPLING_SANITIZE_THREAD "Build with -fsanitize=thread (scripts/sanitize.sh --thread)" OFF)
set(GRASPLING_BUILD_EXTRAS_DEFAULT ${GRASPLING_TOP_LEVEL})
if(GRASPLING_SANITIZE OR GRASPLING_SANITIZE_THREAD)
  set(GRASPLING_BUILD_EXTRAS_DEFAULT OFF)
endif()

# Each backend folder declares its own GRASPLING_WITH_<NAME> option (backends/CMakeLists.txt).
option(GRASPLING_BUILD_PYTHON "Build the Python extension module" OFF)
option(GRASPLING_BUILD_TESTS "Build the tests" ${GRASPLING_TOP_LEVEL})
option(GRASPLING_BUILD_BENCHMARKS "Build the benchmarks" ${GRASPLING_BUILD_EXTRAS_DEFAULT})
option(GRASPLING_BUILD_EXAMPLES "Build the examples" ${GRASPLING_BUILD_EXTRAS_DEFAULT})
# The libFuzzer targets of fuzz/ (scripts/fuzz.sh builds and runs them). Clang only; it
# instruments everything built here for the fuzzer and ASan + UBSan.
option(GRASPLING_FUZZ "Build the fuzz targets in fuzz/ (clang; -fsanitize=fuzzer,address,undefined)" OFF)

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)

# Compile and link options for graspling's own targets, set on each target (PRIVATE) once all
# are defined (graspling_apply_build_options, at the end of this file): never on a directory,
# so nothing reaches a project that adds graspling, and never passed on to users.
set(GRASPLING_COMPILE_OPTIONS -Wall -Wextra -Wno-unused-parameter)
set(GRASPLING_LINK_OPTIONS "")
set(GRASPLING_COMPILE_DEFINITIONS "")
if(GRASPLING_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "GRASPLING_FUZZ needs clang (libFuzzer), not ${CMAKE_CXX_COMPILER_ID}: "
                        "configure with -DCMAKE_CXX_COMPILER=clang++ (scripts/fuzz.sh does)")
  endif()
  # Coverage for the fuzzer in every graspling library; any undefined behaviour is fatal.
  # -O1 and line tables only, as OSS-Fuzz builds: less build time than -O2 -g, and the
  # sanitizers' reports still name file and line (-O0 builds a third faster, but the
  # config fuzzer's sampler calibrations are then too slow for a short run). Asserts stay on
  # (see above): they are findings too.
  list(APPEND GRASPLING_COMPILE_OPTIONS -fsanitize=fuzzer-no-link,address,undefined
       -fno-sanitize-recover=all -fno-omit-frame-pointer -O1 -gline-tables-only)
  list(APPEND GRASPLING_LINK_OPTIONS -fsanitize=address,undefined)
  list(APPEND GRASPLING_COMPILE_DEFINITIONS GRASPLING_FUZZ_BUILD=1)
endif()
if(GRASPLING_SANITIZE)
  if(GRASPLING_FUZZ)
    message(FATAL_ERROR "GRASPLING_SANITIZE and GRASPLING_FUZZ are separate builds: pick one "
                        "(scripts/sanitize.sh, scripts/fuzz.sh)")
  endif()
  if(GRASPLING_BUILD_PYTHON)
    # The interpreter is not instrumented: the extension loads only with the sanitizer
    # runtimes preloaded (LD_PRELOAD; scripts/sanitize.sh --python does it).
    message(STATUS "graspling: the sanitized Python extension needs libasan and libubsan "
                   "preloaded into the interpreter (scripts/sanitize.sh --python)")
  endif()
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    message(FATAL_ERROR "GRASPLING_SANITIZE needs GCC or clang, not ${CMAKE_CXX_COMPILER_ID}")
  endif()
  # Every graspling object, the backend plugins and the test executables; recoverable (the
  # sanitizers' *_OPTIONS decide what halts: scripts/sanitize.sh makes every report fatal).
  # Asserts stay on in RelWithDebInfo (see above). The engines' own libraries (Debian's
  # libbullet, libode) are not instrumented: ASan sees their heap but not their accesses.
  list(APPEND GRASPLING_COMPILE_OPTIONS -fsanitize=address,undefined -fno-omit-frame-pointer)
  list(APPEND GRASPLING_LINK_OPTIONS -fsanitize=address,undefined)
endif()

if(GRASPLING_SANITIZE_THREAD)
  if(GRASPLING_SANITIZE OR GRASPLING_FUZZ)
    message(FATAL_ERROR "GRASPLING_SANITIZE_THREAD is a build of its own: not with "
                        "GRASPLING_SANITIZE or GRASPLING_FUZZ")
  endif()
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    message(FATAL_ERROR "GRASPLING_SANITIZE_THREAD needs GCC or clang, not ${CMAKE_CXX_COMPILER_ID}")
  endif()
  # The engines' own libraries are not instrumented: TSan sees the threads' synchronisation
  # (pthread, the standard library's atomics and locks) and graspling's own accesses.
  list(APPEND GRASPLING_COMPILE_OPTIONS -fsanitize=thread -fno-omit-frame-pointer)
  list(APPEND GRASPLING_LINK_OPTIONS -fsanitize=thread)
endif()

add_subdirectory(core)
if(GRASPLING_BUILD_TESTS)
  # The tests' own backend folders (tests/backend_folders/<name>/, built as plugins only): a
  # backend added as one folder, which the contract suite then runs on.
  file(GLOB test_backend_lists CONFIGURE_DEPENDS
       ${CMAKE_CURRENT_SOURCE_DIR}/tests/backend_folders/*/CMakeLists.txt)
  foreach(list_file ${test_backend_lists})
    get_filename_component(folder ${list_file} DIRECTORY)
    list(APPEND GRASPLING_EXTRA_BACKEND_DIRS ${folder})
  endforeach()
endif()
add_subdirectory(backends)

if(GRASPLING_BUILD_PYTHON)
  add_subdirectory(bindings/python)
endif()

if(GRASPLING_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(GRASPLING_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
if(GRASPLING_FUZZ)
  add_subdirectory(fuzz)
endif()
if(GRASPLING_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()

# The options above on every target built here: libraries, plugins, the Python module, tests,
# benchmarks, fuzzers, examples; not on a target whose GRASPLING_NO_BUILD_OPTIONS is true (the
# fuzz build's uninstrumented mesh reader).
function(graspling_apply_build_options dir)
  get_property(targets DIRECTORY ${dir} PROPERTY BUILDSYSTEM_TARGETS)
  foreach(t ${targets})
    get_target_property(type ${t} TYPE)
    get_target_property(skip ${t} GRASPLING_NO_BUILD_OPTIONS)
    if(skip)
      continue()
    endif()
    if(type MATCHES "^(STATIC_LIBRARY|SHARED_LIBRARY|MODULE_LIBRARY|OBJECT_LIBRARY|EXECUTABLE)$")
      target_compile_options(${t} PRIVATE ${GRASPLING_COMPILE_OPTIONS})
      target_compile_definitions(${t} PRIVATE ${GRASPLING_COMPILE_DEFINITIONS})
      if(NOT type STREQUAL "OBJECT_LIBRARY")
        target_link_options(${t} PRIVATE ${GRASPLING_LINK_OPTIONS})
      endif()
    endif()
  endforeach()
  get_property(subdirs DIRECTORY ${dir} PROPERTY SUBDIRECTORIES)
  foreach(d ${subdirs})
    graspling_apply_build_options(${d})
  endforeach()
endfunction()
graspling_apply_build_options(${CMAKE_CURRENT_SOURCE_DIR})

# --- install and package config ------------------------------------------------------------
if(NOT SKBUILD)
  install(DIRECTORY backends/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  install(EXPORT grasplingTargets NAMESPACE graspling::
          DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/graspling)
  get_property(GRASPLING_BACKENDS GLOBAL PROPERTY GRASPLING_BACKENDS)
  get_property(engines GLOBAL PROPERTY GRASPLING_BACKEND_PKG_CONFIG)
  set(GRASPLING_BACKEND_FIND_ENGINES "")
  foreach(e ${engines})
    string(REPLACE "|" ";" e "${e}")
    list(GET e 0 upper)
    list(GET e 1 module)
    string(APPEND GRASPLING_BACKEND_FIND_ENGINES
           "pkg_check_modules(GRASPLING_${upper} REQUIRED IMPORTED_TARGET ${module})\n")
  endforeach()
  configure_package_config_file(cmake/grasplingConfig.cmake.in
    ${CMAKE_CURRENT_BINARY_DIR}/grasplingConfig.cmake
    INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/graspling)
  write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/grasplingConfigVersion.cmake
    COMPATIBILITY SameMinorVersion)
  install(FILES ${CMAKE_CURRENT_BINARY_DIR}/grasplingConfig.cmake
                ${CMAKE_CURRENT_BINARY_DIR}/grasplingConfigVersion.cmake
          DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/graspling)
endif()
