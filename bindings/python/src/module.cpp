// The graspling._graspling extension module: one expose_<area> function per core folder.
#include "common.hpp"

#include "graspling/backends.hpp"
#include "graspling/common/errors.hpp"
#include "graspling/experiment/experiment.hpp"

PYBIND11_MODULE(_graspling, m) {
  m.doc() = "graspling: infant-like reach-to-grasp learning from touch, on Bullet and ODE";
  // Errors: user and config errors arrive as Python exceptions of these types.
  auto base = py::register_exception<graspling::Error>(m, "Error", PyExc_RuntimeError);
  py::register_exception<graspling::ConfigError>(m, "ConfigError", PyExc_ValueError);
  py::register_exception<graspling::StaleIdError>(m, "StaleIdError", base.ptr());
  py::register_exception<graspling::BackendError>(m, "BackendError", PyExc_LookupError);
  py::register_exception<graspling::UnsupportedError>(m, "UnsupportedError", base.ptr());
  py::register_exception<graspling::ConcurrentUseError>(m, "ConcurrentUseError", base.ptr());
  py::register_exception<graspling::FormatError>(m, "FormatError", PyExc_ValueError);
  py::register_exception<graspling::experiment::OutputError>(m, "OutputError", base.ptr());
  py::register_exception<graspling::experiment::PhaseError>(m, "PhaseError", base.ptr());

  graspling::python::expose_physics(m);
  graspling::python::expose_body(m);
  graspling::python::expose_control(m);
  graspling::python::expose_scene(m);
  graspling::python::expose_vision(m);
  graspling::python::expose_learn(m);
  graspling::python::expose_touch(m);
  graspling::python::expose_experiment(m);

  m.def("available_backends", &graspling::available_backends,
        "Names of the physics backends this build has (built in, or plugins on "
        "GRASPLING_PLUGIN_PATH).");
  m.def("default_backend", &graspling::default_backend,
        "The backend used when none is named: the build's GRASPLING_DEFAULT_BACKEND ('bullet') "
        "when built in, else the first.");
  m.def(
      "backend_description",
      [](const std::string& name) { return graspling::default_registry().info(name).description; },
      py::arg("name"), "Engine, version and precision of a backend.");
}
