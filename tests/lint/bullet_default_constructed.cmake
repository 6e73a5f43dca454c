# Fails if a source of the Bullet backend uses a default-constructed Bullet math value such as
# btVector3(). Bullet's btVector3, btQuaternion, btMatrix3x3 and btTransform have empty
# default constructors, so T() looks like a zero but is uninitialised: the Bullet backend once
# built fixed and kinematic bodies with btVector3() as their inertia, which gave them a
# garbage inverse inertia and silently broke every joint to them whenever the stack held
# something else than zeros there (the sanitizer build, docs/testing.md). Write the value
# out: btVector3(0, 0, 0), btQuaternion::getIdentity(), btTransform::getIdentity().
# Invoked by ctest (lint.bullet_default_constructed) with -DDIR=<backends/bullet>.
file(GLOB_RECURSE sources ${DIR}/*.cpp ${DIR}/*.hpp ${DIR}/*.h)
include(${CMAKE_CURRENT_LIST_DIR}/scan.cmake)
lint_scan(found "bt(Vector3|Vector4|Quaternion|Matrix3x3|Transform)[ \t]*\\([ \t]*\\)" ${sources})
list(LENGTH sources count)
if(count EQUAL 0)
  message(FATAL_ERROR "no sources under ${DIR}")
endif()
if(found)
  message(FATAL_ERROR "default-constructed Bullet values are uninitialised, not zero:${found}")
endif()
message(STATUS "${count} files of ${DIR}: no default-constructed Bullet value")
