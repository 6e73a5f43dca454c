# Fails if a source or header of the core (core/) includes a physics engine's header. The core
# is engine-neutral: it talks to an engine only through physics::World's do_* hooks, which the
# backends (backends/<name>/) implement. Debian installs Bullet's and ODE's headers under
# /usr/include, where any file could find them, so the build alone cannot catch this.
# Invoked by ctest (lint.core_engine_free) with -DDIR=<core>.
file(GLOB_RECURSE sources ${DIR}/*.cpp ${DIR}/*.hpp ${DIR}/*.h ${DIR}/*.in)
set(engine_header
    "#[ \t]*include[ \t]*[<\"](bullet/|Bullet[A-Za-z]*/|LinearMath/|btBulletDynamicsCommon|btBulletCollisionCommon|ode/)")
set(found "")
foreach(f ${sources})
  file(STRINGS ${f} lines)
  set(n 0)
  foreach(line IN LISTS lines)
    math(EXPR n "${n} + 1")
    if(line MATCHES "${engine_header}")
      string(APPEND found "\n  ${f}:${n}: ${line}")
    endif()
  endforeach()
endforeach()
list(LENGTH sources count)
if(count EQUAL 0)
  message(FATAL_ERROR "no sources under ${DIR}")
endif()
if(found)
  message(FATAL_ERROR "the core includes an engine header (it may only reach an engine "
                      "through physics::World's hooks, in backends/):${found}")
endif()
message(STATUS "${count} files of ${DIR}: no engine header included")
