// The graspling._graspling extension module: one submodule per core folder (physics, body,
// control, scene, vision, learn, touch, experiment), filled by its expose_<area> function; the
// library's exceptions and its version at the top. The Python package's graspling.<area>
// modules re-export the submodules' names.
#include "common.hpp"

#include "graspling/backends.hpp"
#include "graspling/common/errors.hpp"
#include "graspling/experiment/experiment.hpp"
#include "graspling/scene/mesh.hpp"

namespace {
// A submodule that `import graspling._graspling.<name>` and `from ... import` also find.
py::module_ submodule(py::module_& m, const char* name, const char* doc) {
  py::module_ s = m.def_submodule(name, doc);
  py::module_::import("sys").attr("modules")[py::str(std::string("graspling._graspling.") + name)] =
      s;
  return s;
}
}  // namespace

PYBIND11_MODULE(_graspling, m) {
  m.doc() = "graspling: infant-like reach-to-grasp learning from touch, on Bullet and ODE";
  // Errors: user and config errors arrive as Python exceptions of these types.
  auto base = py::register_exception<graspling::Error>(m, "Error", PyExc_RuntimeError);
  auto config = py::register_exception<graspling::ConfigError>(m, "ConfigError", PyExc_ValueError);
  py::register_exception<graspling::scene::MeshError>(m, "MeshError", config.ptr());
  py::register_exception<graspling::StaleIdError>(m, "StaleIdError", base.ptr());
  py::register_exception<graspling::BackendError>(m, "BackendError", PyExc_LookupError);
  py::register_exception<graspling::UnsupportedError>(m, "UnsupportedError", base.ptr());
  py::register_exception<graspling::ConcurrentUseError>(m, "ConcurrentUseError", base.ptr());
  py::register_exception<graspling::FormatError>(m, "FormatError", PyExc_ValueError);
  py::register_exception<graspling::experiment::OutputError>(m, "OutputError", base.ptr());
  py::register_exception<graspling::experiment::PhaseError>(m, "PhaseError", base.ptr());
  m.attr("VERSION") = graspling::experiment::version();

  py::module_ physics =
      submodule(m, "physics", "The engine-neutral world: bodies, joints, springs, contacts.");
  graspling::python::expose_physics(physics);
  physics.def("available_backends", &graspling::available_backends,
              "Names of the physics backends this build has (built in, or plugins on "
              "GRASPLING_PLUGIN_PATH).");
  physics.def("default_backend", &graspling::default_backend,
              "The backend used when none is named: the build's GRASPLING_DEFAULT_BACKEND "
              "('bullet') when built in, else the first.");
  physics.def(
      "backend_description",
      [](const std::string& name) { return graspling::default_registry().info(name).description; },
      py::arg("name"), "Engine, version and precision of a backend.");
  py::module_ body = submodule(m, "body", "The 5-DOF hand/arm: its description, model and build.");
  graspling::python::expose_body(body);
  py::module_ control = submodule(m, "control", "The joint-space PID and its gain tuning.");
  graspling::python::expose_control(control);
  py::module_ scene =
      submodule(m, "scene", "Targets (cylinder or mesh), the presenter and the target sampler.");
  graspling::python::expose_scene(scene);
  py::module_ vision = submodule(m, "vision", "The retina: the target's location as seen.");
  graspling::python::expose_vision(vision);
  py::module_ learn =
      submodule(m, "learn", "Networks, buffers, annealing schedules and population codes.");
  graspling::python::expose_learn(learn);
  py::module_ touch = submodule(
      m, "touch", "Soft pads, the touch channels, the grasp reflex, rewards and the grasp test.");
  graspling::python::expose_touch(touch);
  py::module_ experiment = submodule(
      m, "experiment", "Trials, episodes, Stage 1 and 2, the experiment and its studies.");
  graspling::python::expose_experiment(experiment);
}
