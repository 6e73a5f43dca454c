# Engine backends. Each engine's sources are compiled once into an object library that
# goes both into a linkable library (graspling::bullet, graspling::ode) and into a run-time
# plugin module (graspling_<name>_plugin) that BackendRegistry::load_plugins finds.
find_package(PkgConfig)

set(GRASPLING_WITH_BULLET_FOUND OFF PARENT_SCOPE)
set(GRASPLING_WITH_ODE_FOUND OFF PARENT_SCOPE)
set(GRASPLING_BUILTIN_DEFINES "")
set(GRASPLING_BUILTIN_LIBS "")

function(graspling_add_backend name pkg)
  string(TOUPPER ${name} upper)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${name}/src/*.cpp)
  list(FILTER sources EXCLUDE REGEX "plugin\\.cpp$")
  add_library(graspling_${name}_objects OBJECT ${sources})
  target_include_directories(graspling_${name}_objects PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/${name}/include>
    PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/${name}/src)
  target_link_libraries(graspling_${name}_objects PUBLIC graspling::core PRIVATE PkgConfig::GRASPLING_${upper})

  add_library(graspling_${name} $<TARGET_OBJECTS:graspling_${name}_objects>)
  add_library(graspling::${name} ALIAS graspling_${name})
  set_target_properties(graspling_${name} PROPERTIES EXPORT_NAME ${name})
  target_include_directories(graspling_${name} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/${name}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(graspling_${name} PUBLIC graspling::core PRIVATE PkgConfig::GRASPLING_${upper})

  add_library(graspling_${name}_plugin MODULE ${CMAKE_CURRENT_SOURCE_DIR}/${name}/src/plugin.cpp
              $<TARGET_OBJECTS:graspling_${name}_objects>)
  target_include_directories(graspling_${name}_plugin PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/${name}/include)
  target_link_libraries(graspling_${name}_plugin PRIVATE graspling::core PkgConfig::GRASPLING_${upper})
  set_target_properties(graspling_${name}_plugin PROPERTIES PREFIX "lib"
    LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/plugins)

  if(NOT SKBUILD)
    install(TARGETS graspling_${name} EXPORT grasplingTargets
            ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
    install(TARGETS graspling_${name}_plugin LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/graspling/plugins)
  endif()
endfunction()

if(GRASPLING_WITH_BULLET)
  if(PkgConfig_FOUND)
    # Double precision, deliberately: the pad cubes are millimetre-sized and a resting
    # cylinder rolls off its support in single precision (docs/engine_notes.md #3).
    pkg_check_modules(GRASPLING_BULLET IMPORTED_TARGET GLOBAL bullet-float64)
  endif()
  if(GRASPLING_BULLET_FOUND)
    graspling_add_backend(bullet bullet-float64)
    set(GRASPLING_WITH_BULLET_FOUND ON PARENT_SCOPE)
    list(APPEND GRASPLING_BUILTIN_DEFINES GRASPLING_HAVE_BULLET=1)
    list(APPEND GRASPLING_BUILTIN_LIBS graspling_bullet)
    message(STATUS "graspling: Bullet backend ON (bullet-float64 ${GRASPLING_BULLET_VERSION}, double precision)")
  else()
    message(STATUS "graspling: Bullet backend OFF: pkg-config module bullet-float64 not found (apt-get install libbullet-dev)")
  endif()
else()
  message(STATUS "graspling: Bullet backend OFF: GRASPLING_WITH_BULLET=OFF")
endif()

if(GRASPLING_WITH_ODE)
  if(PkgConfig_FOUND)
    pkg_check_modules(GRASPLING_ODE IMPORTED_TARGET GLOBAL ode)
  endif()
  if(GRASPLING_ODE_FOUND)
    graspling_add_backend(ode ode)
    set(GRASPLING_WITH_ODE_FOUND ON PARENT_SCOPE)
    list(APPEND GRASPLING_BUILTIN_DEFINES GRASPLING_HAVE_ODE=1)
    list(APPEND GRASPLING_BUILTIN_LIBS graspling_ode)
    message(STATUS "graspling: ODE backend ON (ode ${GRASPLING_ODE_VERSION}, double precision)")
  else()
    message(STATUS "graspling: ODE backend OFF: pkg-config module ode not found (apt-get install libode-dev)")
  endif()
else()
  message(STATUS "graspling: ODE backend OFF: GRASPLING_WITH_ODE=OFF")
endif()

# graspling::graspling — the core plus every backend this build has, and default_registry().
add_library(graspling_all src/builtin.cpp)
add_library(graspling::graspling ALIAS graspling_all)
set_target_properties(graspling_all PROPERTIES EXPORT_NAME graspling OUTPUT_NAME graspling)
target_include_directories(graspling_all PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_definitions(graspling_all PRIVATE ${GRASPLING_BUILTIN_DEFINES})
target_link_libraries(graspling_all PUBLIC graspling::core ${GRASPLING_BUILTIN_LIBS})
if(NOT SKBUILD)
  install(TARGETS graspling_all EXPORT grasplingTargets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
endif()
