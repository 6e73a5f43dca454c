# The Python extension module graspling._graspling, one expose_<area>.cpp per core folder.
find_package(Python 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
# Prefer the pybind11 of the Python we build for (PyPI's, NumPy-2 aware) over an older
# system copy: Debian 12's pybind11 2.10 crashes converting arrays under NumPy 2.
execute_process(COMMAND ${Python_EXECUTABLE} -m pybind11 --cmakedir
                OUTPUT_VARIABLE GRASPLING_PYBIND11_DIR OUTPUT_STRIP_TRAILING_WHITESPACE
                RESULT_VARIABLE rc ERROR_QUIET)
if(rc EQUAL 0 AND EXISTS "${GRASPLING_PYBIND11_DIR}")
  find_package(pybind11 2.11 CONFIG REQUIRED PATHS "${GRASPLING_PYBIND11_DIR}" NO_DEFAULT_PATH)
else()
  find_package(pybind11 2.11 CONFIG REQUIRED)
endif()
message(STATUS "graspling: pybind11 ${pybind11_VERSION} from ${pybind11_DIR}")
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
pybind11_add_module(_graspling MODULE ${sources})
target_link_libraries(_graspling PRIVATE graspling::graspling)
target_include_directories(_graspling PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
set_target_properties(_graspling PROPERTIES INSTALL_RPATH "$ORIGIN")
if(SKBUILD)
  # The wheel carries the module and graspling's shared libraries side by side.
  set(libs graspling_core graspling_all)
  get_property(backends GLOBAL PROPERTY GRASPLING_BACKENDS)  # backends/CMakeLists.txt
  foreach(b ${backends})
    list(APPEND libs graspling_${b})
  endforeach()
  install(TARGETS _graspling ${libs} LIBRARY DESTINATION graspling)
  foreach(l ${libs})
    set_target_properties(${l} PROPERTIES INSTALL_RPATH "$ORIGIN")
  endforeach()
endif()
