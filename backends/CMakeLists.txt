# Engine backends, one folder each: backends/<name>/ with a CMakeLists.txt that calls
# graspling_backend() (below), its sources in src/ (src/plugin.cpp the run-time entry point)
# and its public header include/graspling/<name>/register.hpp. Every folder here that has a
# CMakeLists.txt is a backend; nothing outside its folder names it (docs/backends.md, "Adding a
# backend"). Each engine's sources are compiled once into an object library that goes both
# into a linkable library (graspling::<name>) and into a run-time plugin module
# (graspling_<name>_plugin) that BackendRegistry::load_plugins finds.
find_package(PkgConfig)

# The backends this build has, for tests/, bindings/, the package config and builtin.cpp.
set_property(GLOBAL PROPERTY GRASPLING_BACKENDS "")           # built in: default_registry()
set_property(GLOBAL PROPERTY GRASPLING_PLUGIN_BACKENDS "")    # plugin only (a test's)
set_property(GLOBAL PROPERTY GRASPLING_BACKEND_PKG_CONFIG "")  # pkg-config modules to find
set_property(GLOBAL PROPERTY GRASPLING_BACKEND_REGISTER "")   # header|function per built-in

# graspling_backend(<name> PKG_CONFIG <module> REGISTER <function> [EXTENDS <backend>]
#                   [PLUGIN_ONLY] [TESTS <catch2 tags>] [REASON <text>])
# in backends/<name>/CMakeLists.txt. <module> is the engine's pkg-config module (the backend
# is left out, with a message, when it is not found); <function> registers the backend with
# a BackendRegistry (declared in include/graspling/<name>/register.hpp). EXTENDS builds on
# another backend's sources (a second registration of the same engine). PLUGIN_ONLY keeps it
# out of default_registry(): it is loaded from the plugin folder only. TESTS picks the
# [backend] tests ctest runs on it (default "[backend]": all of them).
function(graspling_backend name)
  cmake_parse_arguments(PARSE_ARGV 1 B "PLUGIN_ONLY" "PKG_CONFIG;REGISTER;EXTENDS;TESTS;REASON" "")
  string(TOUPPER ${name} upper)
  option(GRASPLING_WITH_${upper} "Build the ${name} backend" ON)
  if(NOT GRASPLING_WITH_${upper})
    message(STATUS "graspling: ${name} backend OFF: GRASPLING_WITH_${upper}=OFF")
    return()
  endif()
  if(B_EXTENDS AND NOT TARGET graspling_${B_EXTENDS}_objects)
    message(STATUS "graspling: ${name} backend OFF: it extends ${B_EXTENDS}, which is off")
    return()
  endif()
  if(PkgConfig_FOUND AND NOT TARGET PkgConfig::GRASPLING_${upper})
    pkg_check_modules(GRASPLING_${upper} IMPORTED_TARGET GLOBAL ${B_PKG_CONFIG})
  endif()
  if(NOT TARGET PkgConfig::GRASPLING_${upper})
    message(STATUS "graspling: ${name} backend OFF: pkg-config module ${B_PKG_CONFIG} not found")
    return()
  endif()
  set(dir ${CMAKE_CURRENT_SOURCE_DIR})
  set(engine PkgConfig::GRASPLING_${upper})

  file(GLOB sources CONFIGURE_DEPENDS ${dir}/src/*.cpp)
  list(FILTER sources EXCLUDE REGEX "plugin\\.cpp$")
  add_library(graspling_${name}_objects OBJECT ${sources})
  target_include_directories(graspling_${name}_objects PUBLIC $<BUILD_INTERFACE:${dir}/include>
                             PRIVATE ${dir}/src)
  target_link_libraries(graspling_${name}_objects PUBLIC graspling::core PRIVATE ${engine})
  set(objects $<TARGET_OBJECTS:graspling_${name}_objects>)
  if(B_EXTENDS)
    get_target_property(base_src graspling_${B_EXTENDS}_objects GRASPLING_SOURCE_DIR)
    target_include_directories(graspling_${name}_objects PRIVATE ${base_src})
    list(APPEND objects $<TARGET_OBJECTS:graspling_${B_EXTENDS}_objects>)
  endif()
  set_target_properties(graspling_${name}_objects PROPERTIES GRASPLING_SOURCE_DIR ${dir}/src)

  add_library(graspling_${name}_plugin MODULE ${dir}/src/plugin.cpp ${objects})
  target_include_directories(graspling_${name}_plugin PRIVATE ${dir}/include)
  target_link_libraries(graspling_${name}_plugin PRIVATE graspling::core ${engine})
  set_target_properties(graspling_${name}_plugin PROPERTIES PREFIX "lib"
    LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/plugins)
  if(NOT B_TESTS)
    set(B_TESTS "[backend]")
  endif()
  set_property(GLOBAL PROPERTY GRASPLING_BACKEND_TESTS_${name} "${B_TESTS}")
  if(B_PLUGIN_ONLY)
    set_property(GLOBAL APPEND PROPERTY GRASPLING_PLUGIN_BACKENDS ${name})
    message(STATUS "graspling: ${name} backend ON as a plugin only (${B_PKG_CONFIG}): ${B_REASON}")
    return()
  endif()

  add_library(graspling_${name} ${objects})
  add_library(graspling::${name} ALIAS graspling_${name})
  set_target_properties(graspling_${name} PROPERTIES EXPORT_NAME ${name})
  target_include_directories(graspling_${name} PUBLIC
    $<BUILD_INTERFACE:${dir}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(graspling_${name} PUBLIC graspling::core PRIVATE ${engine})
  if(NOT SKBUILD)
    install(TARGETS graspling_${name} EXPORT grasplingTargets
            ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
    install(TARGETS graspling_${name}_plugin
            LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/graspling/plugins)
    install(DIRECTORY ${dir}/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  endif()
  set_property(GLOBAL APPEND PROPERTY GRASPLING_BACKENDS ${name})
  set_property(GLOBAL APPEND PROPERTY GRASPLING_BACKEND_PKG_CONFIG "${upper}|${B_PKG_CONFIG}")
  set_property(GLOBAL APPEND PROPERTY GRASPLING_BACKEND_REGISTER
               "${name}|graspling/${name}/register.hpp|${B_REGISTER}")
  message(STATUS "graspling: ${name} backend ON (${B_PKG_CONFIG} ${GRASPLING_${upper}_VERSION})")
endfunction()

# Every backend folder, in name order; a folder's EXTENDS must name one before it.
file(GLOB backend_lists RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/*/CMakeLists.txt)
list(SORT backend_lists)
foreach(list_file ${backend_lists})
  get_filename_component(folder ${list_file} DIRECTORY)
  add_subdirectory(${folder})
endforeach()
# Folders of backends outside this one (tests/CMakeLists.txt's test backend), the same way.
foreach(extra ${GRASPLING_EXTRA_BACKEND_DIRS})
  get_filename_component(folder ${extra} NAME)
  add_subdirectory(${extra} ${CMAKE_CURRENT_BINARY_DIR}/extra/${folder})
endforeach()

# builtin.cpp's registrations, generated from the backends found.
get_property(registrations GLOBAL PROPERTY GRASPLING_BACKEND_REGISTER)
set(includes "")
set(calls "")
foreach(r ${registrations})
  string(REPLACE "|" ";" r "${r}")
  list(GET r 0 name)
  list(GET r 1 header)
  list(GET r 2 function)
  string(APPEND includes "#include \"${header}\"\n")
  string(APPEND calls "  if (!registry.has(\"${name}\")) ${function}(registry);\n")
endforeach()
# The default backend, default_backend(): the one named here when this build has it, else
# the first built-in one in name order.
set(GRASPLING_DEFAULT_BACKEND "bullet" CACHE STRING
    "The backend default_backend() returns when this build has it")
get_property(builtin GLOBAL PROPERTY GRASPLING_BACKENDS)
set(default_backend "")
if(GRASPLING_DEFAULT_BACKEND IN_LIST builtin)
  set(default_backend ${GRASPLING_DEFAULT_BACKEND})
elseif(builtin)
  list(GET builtin 0 default_backend)
  message(STATUS "graspling: default backend ${default_backend} "
                 "(GRASPLING_DEFAULT_BACKEND '${GRASPLING_DEFAULT_BACKEND}' is not built in)")
endif()
file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/generated/builtin_backends.inc
     CONTENT "// Generated by backends/CMakeLists.txt: the backends built into graspling.\n${includes}\nnamespace graspling::detail {\ninline void register_each_builtin(physics::BackendRegistry& registry) {\n${calls}}\n/// GRASPLING_DEFAULT_BACKEND if built in, else the first built-in backend (\"\": none).\ninline constexpr const char* kDefaultBackend = \"${default_backend}\";\n}  // namespace graspling::detail\n"
     @ONLY)

# graspling::graspling — the core plus every built-in backend, and default_registry().
get_property(GRASPLING_BACKENDS GLOBAL PROPERTY GRASPLING_BACKENDS)
set(builtin_libs "")
foreach(b ${GRASPLING_BACKENDS})
  list(APPEND builtin_libs graspling_${b})
endforeach()
add_library(graspling_all src/builtin.cpp)
add_library(graspling::graspling ALIAS graspling_all)
set_target_properties(graspling_all PROPERTIES EXPORT_NAME graspling OUTPUT_NAME graspling)
target_include_directories(graspling_all PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(graspling_all PUBLIC graspling::core ${builtin_libs})
if(NOT SKBUILD)
  install(TARGETS graspling_all EXPORT grasplingTargets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
endif()
