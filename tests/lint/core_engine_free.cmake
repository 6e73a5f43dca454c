# Fails if a source or header of the core (core/) includes a physics engine's header, or names
# a backend in its code (a string literal "bullet" or "ode" outside comments). The core is
# engine-neutral: it talks to an engine only through physics::World's do_* hooks, which the
# backends (backends/<name>/) implement, and what a backend runs best with is declared by the
# backend (physics::BackendDefaults). Debian installs Bullet's and ODE's headers under
# /usr/include, where any file could find them, so the build alone cannot catch this.
# Invoked by ctest (lint.core_engine_free) with -DDIR=<core>.
file(GLOB_RECURSE sources ${DIR}/*.cpp ${DIR}/*.hpp ${DIR}/*.h ${DIR}/*.in)
# An engine's header (an #include is never after a line comment), or a backend's name as a
# string literal in code.
include(${CMAKE_CURRENT_LIST_DIR}/scan.cmake)
lint_scan(found
  "#[ \t]*include[ \t]*[<\"](bullet/|Bullet[A-Za-z]*/|LinearMath/|btBullet[A-Za-z]*Common|ode/)|\"(bullet|ode)\""
  ${sources})
list(LENGTH sources count)
if(count EQUAL 0)
  message(FATAL_ERROR "no sources under ${DIR}")
endif()
if(found)
  message(FATAL_ERROR "the core includes an engine header or names a backend (it may only "
                      "reach an engine through physics::World's hooks and a backend's declared "
                      "defaults, in backends/):${found}")
endif()
message(STATUS "${count} files of ${DIR}: no engine header included, no backend named")
