#pragma once
// Shared by the expose_<area>.cpp files: pybind11 with NumPy/Eigen support and the
// conversions of graspling's geometry types.

#include <pybind11/eigen.h>
#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/operators.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "graspling/physics/math.hpp"

namespace py = pybind11;

namespace graspling::python {

/// A quaternion as a NumPy array (w, x, y, z).
inline Eigen::Vector4d quat_to_array(const physics::Quat& q) {
  return {q.w(), q.x(), q.y(), q.z()};
}
inline physics::Quat quat_from_array(const Eigen::Vector4d& a) {
  return physics::Quat(a[0], a[1], a[2], a[3]).normalized();
}

/// A NumPy view of a std::vector<double> owned by `owner`, shaped (rows, cols) or (rows,).
inline py::array_t<double> view(std::vector<double>& v, py::handle owner, std::size_t cols = 0) {
  if (cols == 0) return py::array_t<double>({v.size()}, {sizeof(double)}, v.data(), owner);
  return py::array_t<double>({v.size() / cols, cols}, {cols * sizeof(double), sizeof(double)},
                             v.data(), owner);
}

void expose_physics(py::module_& m);
void expose_body(py::module_& m);
void expose_control(py::module_& m);
void expose_scene(py::module_& m);
void expose_vision(py::module_& m);
void expose_learn(py::module_& m);
void expose_touch(py::module_& m);
void expose_experiment(py::module_& m);

}  // namespace graspling::python
